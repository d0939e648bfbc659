#include "bagnold/dem/walls/mesh_wall.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "bagnold/dem/walls/degenerate_triangle.h"

namespace bagnold::dem {

MeshWall::MeshWall(TriangleMesh mesh, double reach) {
  if (mesh.triangles.empty()) throw std::invalid_argument("a mesh wall needs at least one triangle");
  if (!(reach > 0.0)) throw std::invalid_argument("a mesh wall's reach must be positive");
  auto d = std::make_shared<Data>();
  d->reach = reach;
  const std::size_t nt = mesh.triangles.size();
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
  Vec3 hi = -lo;
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    if (is_degenerate(a, b, c))
      throw std::invalid_argument("mesh triangle " + std::to_string(t + 1) + " is degenerate (zero area)");
    for (const Vec3* v : {&a, &b, &c}) {
      lo = {std::min(lo.x, v->x), std::min(lo.y, v->y), std::min(lo.z, v->z)};
      hi = {std::max(hi.x, v->x), std::max(hi.y, v->y), std::max(hi.z, v->z)};
    }
  }

  // Triangles around each vertex, then around each triangle (sharing a vertex).
  std::vector<std::vector<std::uint32_t>> at_vertex(mesh.vertices.size());
  for (std::size_t t = 0; t < nt; ++t)
    for (std::uint32_t v : mesh.triangles[t]) at_vertex[v].push_back(std::uint32_t(t));
  d->adjacent_begin.assign(nt + 1, 0);
  for (std::size_t t = 0; t < nt; ++t) {
    std::vector<std::uint32_t> around;
    for (std::uint32_t v : mesh.triangles[t]) around.insert(around.end(), at_vertex[v].begin(), at_vertex[v].end());
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    for (std::uint32_t u : around)
      if (u != t) d->adjacent.push_back(u);
    d->adjacent_begin[t + 1] = std::uint32_t(d->adjacent.size());
  }

  // Grid over the mesh's box grown by the reach; cells about two reaches wide, at most ~2e6 of them.
  // The cube root is the cell of 2e6 cubes filling the box; a flat box (one span below a cell) holds
  // more cells than that, so the cell grows until the count of cells, in floating point against
  // overflow, is within the bound.
  const Vec3 grow{reach, reach, reach};
  d->origin = lo - grow;
  const Vec3 span = (hi + grow) - d->origin;
  constexpr double max_cells = 2e6;
  d->cell = std::max(2.0 * reach, std::cbrt(span.x * span.y * span.z / max_cells));
  const auto cell_count = [&](double cell) {
    return std::max(1.0, std::ceil(span.x / cell)) * std::max(1.0, std::ceil(span.y / cell)) *
           std::max(1.0, std::ceil(span.z / cell));
  };
  while (cell_count(d->cell) > max_cells) d->cell *= 1.25;
  d->nx = std::max(1, int(std::ceil(span.x / d->cell)));
  d->ny = std::max(1, int(std::ceil(span.y / d->cell)));
  d->nz = std::max(1, int(std::ceil(span.z / d->cell)));
  const auto cell_of = [&](double v, double o, int n) {
    return std::clamp(int(std::floor((v - o) / d->cell)), 0, n - 1);
  };
  const std::size_t cells = std::size_t(d->nx) * d->ny * d->nz;
  std::vector<std::vector<std::uint32_t>> bins(cells);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    const Vec3 tlo{std::min({a.x, b.x, c.x}) - reach, std::min({a.y, b.y, c.y}) - reach,
                   std::min({a.z, b.z, c.z}) - reach};
    const Vec3 thi{std::max({a.x, b.x, c.x}) + reach, std::max({a.y, b.y, c.y}) + reach,
                   std::max({a.z, b.z, c.z}) + reach};
    for (int iy = cell_of(tlo.y, d->origin.y, d->ny); iy <= cell_of(thi.y, d->origin.y, d->ny); ++iy)
      for (int iz = cell_of(tlo.z, d->origin.z, d->nz); iz <= cell_of(thi.z, d->origin.z, d->nz); ++iz)
        for (int ix = cell_of(tlo.x, d->origin.x, d->nx); ix <= cell_of(thi.x, d->origin.x, d->nx); ++ix)
          bins[(std::size_t(iy) * d->nz + iz) * d->nx + ix].push_back(std::uint32_t(t));
  }
  d->cell_begin.assign(cells + 1, 0);
  for (std::size_t c = 0; c < cells; ++c) d->cell_begin[c + 1] = d->cell_begin[c] + std::uint32_t(bins[c].size());
  d->cell_triangles.reserve(d->cell_begin.back());
  for (const auto& b : bins) d->cell_triangles.insert(d->cell_triangles.end(), b.begin(), b.end());
  d->mesh = std::move(mesh);
  data_ = std::move(d);
}

void MeshWall::touches(const Vec3& x, double r, std::vector<MeshTouch>& out) const {
  const Data& d = *data_;
  if (r > d.reach) throw std::invalid_argument("a sphere larger than the mesh wall's reach asked for its contacts");
  std::size_t c;
  if (!cell_index(x, c)) return;

  struct Candidate {
    double dist2;
    std::uint32_t triangle;
    TrianglePoint q;
  };
  Candidate found[32];  // a sphere touches a handful of triangles; more than 32 within r is a mesh finer than the sphere
  int n = 0;
  for (std::uint32_t k = d.cell_begin[c]; k < d.cell_begin[c + 1]; ++k) {
    const std::uint32_t t = d.cell_triangles[k];
    const auto& tri = d.mesh.triangles[t];
    const TrianglePoint q =
        closest_point_on_triangle(x, d.mesh.vertices[tri[0]], d.mesh.vertices[tri[1]], d.mesh.vertices[tri[2]]);
    const double dist2 = norm2(x - q.point);
    if (dist2 >= r * r) continue;
    if (n == 32) throw std::runtime_error("a sphere touches more than 32 mesh triangles: the mesh is finer than the spheres");
    found[n++] = {dist2, t, q};
  }
  std::sort(found, found + n, [](const Candidate& a, const Candidate& b) {  // nearest first: deterministic
    return a.dist2 < b.dist2 || (a.dist2 == b.dist2 && a.triangle < b.triangle);
  });

  // An edge or vertex point is a contact only if it is a local minimum of the distance over the
  // surface: no triangle around the feature leads from it towards the centre. eps absorbs the
  // round-off of a centre straight over a flat edge (both sides then keep the point; the same-point
  // test below keeps it once).
  const auto leads_closer = [&](const Vec3& from, const Vec3& direction) {
    const Vec3 gap = x - from;
    return dot(gap, direction) > 1e-9 * norm(gap) * norm(direction);
  };
  const auto has = [&](std::uint32_t u, std::uint32_t v) {  // triangle u has corner v
    const auto& o = d.mesh.triangles[u];
    return o[0] == v || o[1] == v || o[2] == v;
  };
  const auto local_minimum = [&](std::uint32_t t, const TrianglePoint& q) {
    const auto& tri = d.mesh.triangles[t];
    if (q.feature.kind == TriangleFeature::Kind::edge) {
      const std::uint32_t a = tri[q.feature.index], b = tri[(q.feature.index + 1) % 3];
      const Vec3 e = d.mesh.vertices[b] - d.mesh.vertices[a];
      for (auto u = neighbours_begin(t); u != neighbours_end(t); ++u) {
        if (!has(*u, a) || !has(*u, b)) continue;
        const auto& o = d.mesh.triangles[*u];
        const std::uint32_t c = o[0] != a && o[0] != b ? o[0] : (o[1] != a && o[1] != b ? o[1] : o[2]);
        const Vec3 w = d.mesh.vertices[c] - d.mesh.vertices[a];
        if (leads_closer(q.point, w - (dot(w, e) / norm2(e)) * e)) return false;  // into the neighbour, across the edge
      }
    } else if (q.feature.kind == TriangleFeature::Kind::vertex) {
      const std::uint32_t v = tri[q.feature.index];
      for (auto u = neighbours_begin(t); u != neighbours_end(t); ++u) {
        if (!has(*u, v)) continue;
        for (std::uint32_t w : d.mesh.triangles[*u])
          if (w != v && leads_closer(q.point, d.mesh.vertices[w] - d.mesh.vertices[v])) return false;  // along an edge
      }
    }
    return true;
  };

  // A centre exactly on the surface (distance 0: put there by a packing or an insertion) has no
  // direction x - q. It takes the mesh's angle-weighted pseudo-normal at q (Baerentzen & Aanaes,
  // IEEE TVCG 11:243, 2005): the sum of the unit normals of the triangles around the feature, each
  // weighted by its angle at q, which is pi for every triangle along an edge and its corner angle at
  // a vertex. It follows the mesh's winding (STL's counter-clockwise seen from outside), does not
  // depend on how the surface is cut into triangles or numbered, and is the face normal wherever the
  // mesh is flat. Where the windings around a feature cancel (a badly wound mesh) the triangle's
  // own face normal is taken.
  const auto face_normal = [&](std::uint32_t t) {
    const auto& tri = d.mesh.triangles[t];
    const Vec3& a = d.mesh.vertices[tri[0]];
    const Vec3 n = cross(d.mesh.vertices[tri[1]] - a, d.mesh.vertices[tri[2]] - a);
    return (1.0 / norm(n)) * n;
  };
  const auto surface_normal = [&](std::uint32_t t, const TriangleFeature& f) {
    const Vec3 own = face_normal(t);
    if (f.kind == TriangleFeature::Kind::face) return own;
    const auto& tri = d.mesh.triangles[t];
    const std::uint32_t a = tri[f.index], b = f.kind == TriangleFeature::Kind::edge ? tri[(f.index + 1) % 3] : a;
    const auto angle = [&](std::uint32_t u) {  // of triangle u at the point: pi on an edge
      if (f.kind == TriangleFeature::Kind::edge) return std::numbers::pi;
      const auto& o = d.mesh.triangles[u];
      const int k = o[0] == a ? 0 : (o[1] == a ? 1 : 2);
      const Vec3 e1 = d.mesh.vertices[o[(k + 1) % 3]] - d.mesh.vertices[a];
      const Vec3 e2 = d.mesh.vertices[o[(k + 2) % 3]] - d.mesh.vertices[a];
      return std::atan2(norm(cross(e1, e2)), dot(e1, e2));
    };
    double weights = angle(t);
    Vec3 sum = weights * own;
    for (auto u = neighbours_begin(t); u != neighbours_end(t); ++u)
      if (has(*u, a) && has(*u, b)) {
        const double w = angle(*u);
        sum += w * face_normal(*u);
        weights += w;
      }
    const double length = norm(sum);
    return length > 1e-6 * weights ? (1.0 / length) * sum : own;
  };

  const std::size_t first = out.size();
  Vec3 kept_points[32];
  const double same_point2 = 1e-20 * r * r;  // within round-off of a kept contact's point
  for (int k = 0; k < n; ++k) {
    const Candidate& cand = found[k];
    bool keep = local_minimum(cand.triangle, cand.q);
    for (std::size_t j = first; j < out.size() && keep; ++j)
      if (norm2(kept_points[j - first] - cand.q.point) <= same_point2) keep = false;
    if (!keep) continue;
    const double dist = std::sqrt(cand.dist2);
    const Vec3 normal = dist > 0.0 ? (1.0 / dist) * (x - cand.q.point) : surface_normal(cand.triangle, cand.q.feature);
    kept_points[out.size() - first] = cand.q.point;
    out.push_back({{true, normal, r - dist}, cand.triangle});
  }
}

}  // namespace bagnold::dem
