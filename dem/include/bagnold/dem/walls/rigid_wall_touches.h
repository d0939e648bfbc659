#pragma once
// Where a rigid body (a posed shape of shapes/shapes.h) touches each kind of wall: the narrow phase
// of the rigid-body wall contacts (walls/rigid_wall_contacts.h), built on the half-space kernel
// (shapes/half_space_contacts.h). Each wall calls touching(feature, contact) for every contact,
// with the body as i and the wall as j (the normal from the wall into the body), `feature` naming
// the contact for its spring history.
//
//  * Plane: a half-space; the kernel's contacts, exact. Feature k: the body point k of the kernel.
//  * Rectangle and mesh triangle: two-sided sheets. Over the face the sheet acts as the half-space
//    beyond its plane on the body's side: the kernel's contacts
//    with that half-space, kept where the contact point lies over the face (its projection inside
//    the closed rectangle or triangle); the side is the one whose contacts over the face are
//    shallower (touching_side), not the centre's, which may lie beyond a free edge.
//    Exact for a body whose contact points lie over the face. The face contacts are capped at the
//    least separation of the free edges of their plane (a rectangle's four, a mesh's edges that no
//    other triangle shares: sheet_contact_capped), so that a body point that reached behind the
//    plane around an edge touches no deeper than the edge does.
//    A mesh's triangles are taken together: where several triangles' planes coincide (a flat
//    mesh), a body point over their shared edge or vertex is kept once, so a flat mesh gives the
//    plane's contacts and a body slides across its edges without a bump or a snag; in a
//    concave crease a body point may touch both faces, each with its own plane (as two plane
//    walls). Feature t * slots + k for body point k on triangle t, so that a contact moving onto
//    a neighbouring triangle may inherit its springs (wall_contact_history.h).
//  * Edges: where a rectangle or a mesh ends (a free edge) and along a mesh's convex creases (the
//    neighbouring face turns away from the body), the edge pokes into a body that hangs over it:
//    shapes/rod_edge_contacts.h, exact where the body touches it at one point (edge_contact of
//    shapes/edge_contact.h), a rod lying along it carried at both ends as on a plane; the face
//    contacts hand over to them continuously as the body's deepest points cross the edge. Edge
//    slot j of edge e (j < E = edge_contact_slots) is feature slots + e E + j (of the rectangle; of
//    triangle t on a mesh: t * stride + slots + e E + j, and body point k on triangle t is
//    t * stride + k, stride = slots + 3 E + 3: mesh_feature_stride).
//  * Corners: past the ends of the edges, a rectangle's corner and a mesh's convex vertex poke
//    into the body: vertex_contact (shapes/vertex_contact.h), exact, the edges handing over to it
//    where the body's support point passes an edge's end. A mesh vertex is taken once, from the
//    lowest-numbered triangle that has it (feature t * stride + slots + 3 E + corner), on the
//    side of its pseudo-normal (the angle-weighted mean of its faces' normals, the spheres'
//    convention: mesh_wall.h) that the body's centre is on; a rectangle's corner c is feature
//    slots + 4 E + c.
// Cone walls: rigid_cone_touches.h.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "bagnold/dem/shapes/half_space_contacts.h"
#include "bagnold/dem/shapes/rod_edge_contacts.h"
#include "bagnold/dem/shapes/segment_closest_points.h"
#include "bagnold/dem/shapes/vertex_contact.h"
#include "bagnold/dem/walls/mesh_wall.h"
#include "bagnold/dem/walls/plane_wall.h"
#include "bagnold/dem/walls/rectangle_wall.h"
#include "bagnold/dem/walls/sheet_touching_side.h"

namespace bagnold::dem {

template <class Posed, class F>
void rigid_touches(const PlaneWall& w, const Posed& body, F&& touching) {
  shapes::for_each_half_space_contact(body, shapes::HalfSpace{w.point, w.normal}, touching);
}

// The half-space beyond a sheet's plane (through `point`, unit normal n; over(x): x projects onto
// the face) from which the body touches it (sheet_touching_side.h; edge_side(): the side at the
// face's edge nearest to its centre, shapes::side_across_edge).
template <class Posed, class Over, class EdgeSide>
shapes::HalfSpace touching_side(const Posed& body, const Vec3& point, const Vec3& n, Over&& over,
                                EdgeSide&& edge_side) {
  const double side = sheet_touching_side(
      body.centre, dot(body.centre - point, n) >= 0.0 ? 1.0 : -1.0, over,
      [&](double s, auto&& f) { shapes::for_each_half_space_contact(body, shapes::HalfSpace{point, s * n}, f); },
      edge_side);
  return {point, side * n};
}

// Distance from x to the segment [a, b].
inline double distance_to_segment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 e = b - a;
  const double t = std::clamp(dot(x - a, e) / norm2(e), 0.0, 1.0);
  return norm(x - (a + t * e));
}

// A face contact of a sheet capped at `cap`, the least separation of the body from the sheet along
// the normals of its edges (edge_contact.h's delta; over a free edge's normal cone the sheet's
// support is the edge's, so delta(u) is the exact separation of the body from the whole sheet
// along u): no contact is deeper than the body's penetration of the sheet, which is at most that
// cap. A body point behind the plane over the face got there through the face, or around an edge,
// as a rod standing beside the edge of an opening whose lower rim reaches under the face: its depth
// behind the plane is no overlap of the sheet, which the rod touches only by the edge's least
// separation, and uncapped it would switch on at that depth as the rim point's projection crosses
// the edge. Capped, it appears at the edge's overlap and changes continuously with the pose (delta
// is continuous); the point moves to the middle of the capped overlap. A body lying on the face
// has its least separation at theta = 0, delta(n) = its depth: the cap changes nothing, nor where
// the face hands over to the edge (the two are equal there). Nothing where the cap is no overlap.
inline std::optional<shapes::ShapeContact> sheet_contact_capped(shapes::ShapeContact c, double cap) {
  if (!(c.overlap > cap)) return c;
  if (!(cap > 0.0)) return {};
  c.point = c.point - (0.5 * (c.overlap - cap)) * c.normal;
  c.overlap = cap;
  return c;
}

// The cap (sheet_contact_capped) that the free edge through v0, with unit in-plane normal `out`
// pointing out of the face, puts on a face contact c of the half-space of normal n: the edge's
// least separation `delta` (found once, NaN until then), or infinity where it cannot bind. Its
// delta(theta) = max over body points x of (v0 - x) . u(theta) is at least that of any one point:
// of the contact's body point (depth d behind the plane, w inside the edge line), cos d + sin w
// >= min(d, w) over theta in [0, pi/2]; of the centre (height z above the plane, w_c inside),
// |cos| z + sin w_c >= min(z, w_c) over [pi/2, pi]. Where both bounds reach d the cap cannot bind
// and its search (a hundred support evaluations) is skipped: a body lying on the face well inside
// its edges.
template <class Posed>
double free_edge_cap(const Posed& body, const shapes::ShapeContact& c, const Vec3& n, const Vec3& v0, const Vec3& out,
                     double& delta) {
  const Vec3 x = c.point - (0.5 * c.overlap) * n;
  const double w = dot(v0 - x, out), w_c = dot(v0 - body.centre, out), z = dot(body.centre - v0, n);
  if (w >= c.overlap && std::min(z, w_c) >= c.overlap) return std::numeric_limits<double>::infinity();
  if (std::isnan(delta)) delta = shapes::least_edge_separation(body, v0, n, out, std::numbers::pi).delta;
  return delta;
}

// `reach`: the body's bounding radius (farther edges are passed over).
template <class Posed, class F>
void rigid_touches(const RectangleWall& w, const Posed& body, double reach, F&& touching) {
  const Vec3 &a = w.half_edge_a, &b = w.half_edge_b;
  const Vec3 axb = cross(a, b), n = (1.0 / norm(axb)) * axb;
  const double aa = norm2(a), bb = norm2(b);
  const auto over_face = [&](const Vec3& x) {
    const Vec3 d = x - w.centre;
    return std::abs(dot(d, a)) <= aa && std::abs(dot(d, b)) <= bb;
  };
  const Vec3 corner[4] = {w.centre - a - b, w.centre + a - b, w.centre + a + b, w.centre - a + b};
  const Vec3 out[4] = {(-1.0 / std::sqrt(bb)) * b, (1.0 / std::sqrt(aa)) * a, (1.0 / std::sqrt(bb)) * b,
                       (-1.0 / std::sqrt(aa)) * a};
  // The edge nearest to the centre's projection: the one it lies farthest beyond.
  const auto nearest_edge_side = [&] {
    int nearest = 0;
    double beyond = -std::numeric_limits<double>::infinity();
    for (int e = 0; e < 4; ++e)
      if (const double o = dot(body.centre - corner[e], out[e]); o > beyond) beyond = o, nearest = e;
    return shapes::side_across_edge(body, corner[nearest], n, out[nearest]);
  };
  const shapes::HalfSpace h = touching_side(body, w.centre, n, over_face, nearest_edge_side);
  // The face's contacts, capped at the edges' least separation (free_edge_cap).
  bool near[4];
  double edge_cap[4];
  for (int e = 0; e < 4; ++e) {
    near[e] = distance_to_segment(body.centre, corner[e], corner[(e + 1) % 4]) < reach;
    edge_cap[e] = std::numeric_limits<double>::quiet_NaN();
  }
  shapes::for_each_half_space_contact(body, h, [&](int k, const shapes::ShapeContact& c) {
    if (!over_face(c.point)) return;
    double cap = std::numeric_limits<double>::infinity();
    for (int e = 0; e < 4; ++e)
      if (near[e]) cap = std::min(cap, free_edge_cap(body, c, h.normal, corner[e], out[e], edge_cap[e]));
    if (const auto capped = sheet_contact_capped(c, cap)) touching(k, *capped);
  });
  const int slots = shapes::half_space_contact_slots(body), edge_slots = shapes::edge_contact_slots(body);
  for (int e = 0; e < 4; ++e) {
    if (!near[e]) continue;
    const Vec3 &v0 = corner[e], &v1 = corner[(e + 1) % 4];
    shapes::for_each_edge_contact(body, v0, v1, h.normal, out[e], std::numbers::pi,
                                  [&](int j, const shapes::ShapeContact& c) { touching(slots + e * edge_slots + j, c); });
  }
  for (int k = 0; k < 4; ++k) {
    const Vec3& v = corner[k];
    if (norm(body.centre - v) >= reach) continue;
    const Vec3 edges[2] = {corner[(k + 1) % 4] - v, corner[(k + 3) % 4] - v};
    if (const auto c = shapes::vertex_contact(body, v, edges, 2, h.normal)) touching(slots + 4 * edge_slots + k, *c);
  }
}

// The features of a mesh's contacts: those of triangle t are t * stride + [0, stride), for a body
// of `slots` half-space points and `edge_slots` contacts per edge.
constexpr std::uint32_t mesh_feature_stride(int slots, int edge_slots) { return std::uint32_t(slots + 3 * edge_slots + 3); }

// A mesh, in its frame at t = 0 (the caller carries the body there and the contacts back, as for
// spheres: PlacedMesh). `reach` bounds the distance from the body's centre to any of its points
// (its bounding radius): farther triangles are passed over.
template <class Posed, class F>
void rigid_touches(const MeshWall& mesh, const Posed& body, double reach, F&& touching) {
  const TriangleMesh& m = mesh.mesh();
  const int slots = shapes::half_space_contact_slots(body), edge_slots = shapes::edge_contact_slots(body);
  const std::uint32_t stride = mesh_feature_stride(slots, edge_slots);
  // Coplanar triangles (unit normals parallel within 1e-12, offsets equal within 1e-12 of the reach)
  // share one plane, the first of them met: its half-space gives the contacts of all, so that a
  // body point over their shared edge is the same point for each (computed from each triangle's own
  // normal, it would move with the normals' round-off, and for a blocky superquadric, whose support
  // point moves as that round-off to the power 1/(n-1), by 1e-9 of its size: it could then fall
  // outside both triangles, or inside both twice). Each body point is kept once per plane.
  struct Plane {
    Vec3 normal, point;
  };
  struct Kept {
    int k, plane;
  };
  Plane planes[64];
  Kept kept[64];
  int n_planes = 0, n_kept = 0;
  const auto too_many = [] {
    throw std::runtime_error(
        "a rigid body reaches more than 64 mesh faces, face planes or free edges: the mesh is finer than the body");
  };
  // Whether triangle o has the edge (i0, i1).
  const auto has_edge = [&m](std::uint32_t o, std::uint32_t i0, std::uint32_t i1) {
    const auto& v = m.triangles[o];
    return (v[0] == i0 || v[1] == i0 || v[2] == i0) && (v[0] == i1 || v[1] == i1 || v[2] == i1);
  };
  // The free edges within reach (no other triangle has both their vertices) cap the face contacts
  // of their face's plane as a rectangle's edges do (free_edge_cap): a body point over a face that
  // reached behind its plane around a free edge touches no deeper than that edge does.
  struct FreeEdge {
    Vec3 v0, out, normal;  // a vertex, the unit normal out of its face across it, its face's unit normal
    double delta[2];       // its least separation from the body seen from either side (along +-normal)
  };
  FreeEdge free_edges[64];
  int n_free = 0;
  mesh.for_each_triangle_near(body.centre, [&](std::uint32_t t) {
    const auto& tri = m.triangles[t];
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t i0 = tri[e], i1 = tri[(e + 1) % 3];
      const Vec3 &v0 = m.vertices[i0], &v1 = m.vertices[i1], &third = m.vertices[tri[(e + 2) % 3]];
      if (distance_to_segment(body.centre, v0, v1) >= reach) continue;
      bool shared = false;
      for (auto u = mesh.neighbours_begin(t); u != mesh.neighbours_end(t); ++u) shared = shared || has_edge(*u, i0, i1);
      if (shared) continue;
      // (v1 - v0) x ((v1 - v0) x (third - v0)) points away from the third vertex, out of the face.
      const Vec3 nf = cross(v1 - v0, third - v0), normal = (1.0 / norm(nf)) * nf, across = cross(v1 - v0, normal);
      if (n_free == 64) too_many();
      const double unknown = std::numeric_limits<double>::quiet_NaN();
      free_edges[n_free++] = {v0, (1.0 / norm(across)) * across, normal, {unknown, unknown}};
    }
  });
  mesh.for_each_triangle_near(body.centre, [&](std::uint32_t t) {
    const auto& tri = m.triangles[t];
    const Vec3 &a = m.vertices[tri[0]], &b = m.vertices[tri[1]], &c = m.vertices[tri[2]];
    if (norm2(closest_point_on_triangle(body.centre, a, b, c).point - body.centre) >= reach * reach) return;
    const Vec3 nabc = cross(b - a, c - a);
    const Vec3 np = (1.0 / norm(nabc)) * nabc;
    int plane = 0;
    while (plane < n_planes && !(std::abs(dot(planes[plane].normal, np)) > 1.0 - 1e-12 &&
                                 std::abs(dot(planes[plane].normal, a - planes[plane].point)) <= 1e-12 * reach))
      ++plane;
    if (plane == n_planes) {
      if (n_planes == 64) too_many();
      planes[n_planes++] = {np, a};
    }
    // Over the closed triangle: the contact point on the inner side of each edge (by -1e-12 of the
    // edge's length times the reach: a point on an edge shared by two triangles is then inside
    // both despite round-off, and kept once below).
    const auto over_triangle = [&](const Vec3& x) {
      const auto outside = [&](const Vec3& from, const Vec3& to) {
        return dot(cross(to - from, x - from), np) < -1e-12 * norm(to - from) * reach;
      };
      return !(outside(a, b) || outside(b, c) || outside(c, a));
    };
    const Vec3 corner[3] = {a, b, c};
    // The in-plane unit normal out of the face across edge e.
    const auto out_of_face = [&](int e, const Vec3& n) {
      const Vec3 &v0 = corner[e], along = corner[(e + 1) % 3] - v0;
      const Vec3 out = cross(along, n);
      return (dot(out, corner[(e + 2) % 3] - v0) > 0.0 ? -1.0 : 1.0) / norm(out) * out;
    };
    const auto nearest_edge_side = [&] {  // the edge the centre lies farthest beyond, as for rectangles
      const Vec3& n = planes[plane].normal;
      int nearest = 0;
      double beyond = -std::numeric_limits<double>::infinity();
      for (int e = 0; e < 3; ++e)
        if (const double o = dot(body.centre - corner[e], out_of_face(e, n)); o > beyond) beyond = o, nearest = e;
      return shapes::side_across_edge(body, corner[nearest], n, out_of_face(nearest, n));
    };
    const shapes::HalfSpace h =
        touching_side(body, planes[plane].point, planes[plane].normal, over_triangle, nearest_edge_side);
    shapes::for_each_half_space_contact(body, h, [&](int k, const shapes::ShapeContact& contact) {
      if (!over_triangle(contact.point)) return;
      for (int j = 0; j < n_kept; ++j)
        if (kept[j].k == k && kept[j].plane == plane) return;
      if (n_kept == 64) too_many();
      kept[n_kept++] = {k, plane};
      double cap = std::numeric_limits<double>::infinity();
      for (int j = 0; j < n_free; ++j) {
        FreeEdge& edge = free_edges[j];
        const double along = dot(edge.normal, h.normal);
        if (std::abs(along) > 1.0 - 1e-12 && std::abs(dot(h.normal, edge.v0 - h.point)) <= 1e-12 * reach)
          cap = std::min(cap, free_edge_cap(body, contact, h.normal, edge.v0, edge.out, edge.delta[along > 0.0 ? 0 : 1]));
      }
      if (const auto capped = sheet_contact_capped(contact, cap)) touching(t * stride + std::uint32_t(k), *capped);
    });
    // The edges of t that the body reaches: free ones, and convex creases once (from their
    // lower-numbered triangle), whose cone turns from this face's normal to the neighbour's.
    for (int e = 0; e < 3; ++e) {
      const Vec3 &v0 = corner[e], &v1 = corner[(e + 1) % 3];
      if (distance_to_segment(body.centre, v0, v1) >= reach) continue;
      const std::uint32_t i0 = tri[e], i1 = tri[(e + 1) % 3];
      const Vec3 out = out_of_face(e, h.normal);
      double theta_max = std::numbers::pi;
      bool crease_elsewhere = false;
      for (auto u = mesh.neighbours_begin(t); u != mesh.neighbours_end(t); ++u) {
        if (!has_edge(*u, i0, i1)) continue;
        const auto& o = m.triangles[*u];
        const Vec3& w3 = m.vertices[o[0] != i0 && o[0] != i1 ? o[0] : (o[1] != i0 && o[1] != i1 ? o[1] : o[2])];
        // Convex seen from the body: the neighbour's third corner lies below this face's plane.
        // Its face normal, turned to the body's side of its plane, closes the cone.
        const Vec3 no = cross(m.vertices[o[1]] - m.vertices[o[0]], m.vertices[o[2]] - m.vertices[o[0]]);
        Vec3 n2 = (1.0 / norm(no)) * no;
        if (dot(body.centre - v0, n2) < 0.0) n2 = -n2;
        const double turn = std::atan2(dot(n2, out), dot(n2, h.normal));
        if (!(dot(w3 - v0, h.normal) < -1e-9 * norm(w3 - v0)) || *u < t || !(turn > 1e-9)) crease_elsewhere = true;
        theta_max = std::min(theta_max, turn);
      }
      if (crease_elsewhere) continue;  // flat, concave, or taken from the neighbour
      shapes::for_each_edge_contact(body, v0, v1, h.normal, out, theta_max, [&](int j, const shapes::ShapeContact& c) {
        touching(t * stride + std::uint32_t(slots + e * edge_slots + j), c);
      });
    }
    // The corners of t that the body reaches and that no lower-numbered triangle has.
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t i = tri[e];
      const Vec3& v = m.vertices[i];
      if (norm(body.centre - v) >= reach) continue;
      Vec3 edges[2 * 64];
      int n_edges = 0;
      Vec3 pseudo{};
      bool lowest = true;
      const auto add_triangle = [&](const std::array<std::uint32_t, 3>& o) {
        const int at = o[0] == i ? 0 : (o[1] == i ? 1 : 2);
        const Vec3 e1 = m.vertices[o[(at + 1) % 3]] - v, e2 = m.vertices[o[(at + 2) % 3]] - v;
        if (n_edges == 2 * 64) too_many();
        edges[n_edges++] = e1, edges[n_edges++] = e2;
        const Vec3 nf = cross(m.vertices[o[1]] - m.vertices[o[0]], m.vertices[o[2]] - m.vertices[o[0]]);
        const double angle = std::acos(std::clamp(dot(e1, e2) / (norm(e1) * norm(e2)), -1.0, 1.0));
        pseudo += (angle / norm(nf)) * nf;
      };
      add_triangle(tri);
      for (auto u = mesh.neighbours_begin(t); u != mesh.neighbours_end(t) && lowest; ++u) {
        const auto& o = m.triangles[*u];
        if (o[0] != i && o[1] != i && o[2] != i) continue;
        if (*u < t) lowest = false;
        else add_triangle(o);
      }
      if (!lowest || !(norm(pseudo) > 0.0)) continue;
      pseudo = (dot(body.centre - v, pseudo) >= 0.0 ? 1.0 : -1.0) / norm(pseudo) * pseudo;
      if (const auto contact = shapes::vertex_contact(body, v, edges, n_edges, pseudo))
        touching(t * stride + std::uint32_t(slots + 3 * edge_slots + e), *contact);
    }
  });
}

}  // namespace bagnold::dem
