#pragma once
// A wall made of a triangle mesh (read from STL: walls/stl_reader.h), each triangle a two-sided
// sheet like a rectangle wall. A sphere near the mesh is near several triangles at once, and where
// triangles meet (a shared edge or vertex) their nearest points coincide: summing every triangle's
// contact would push twice at a shared edge of a flat mesh and give a sphere rolling across it a
// bump. Contacts are therefore counted by the closest feature:
//  1. every triangle within reach gives its nearest point q and the feature q lies on (face, edge
//     or vertex, triangle_mesh.h); those closer than r are candidates;
//  2. a face point is a contact; an edge or vertex point only if it is a local minimum of the
//     distance over the whole surface, i.e. no triangle sharing that edge or vertex leads from q
//     towards the centre (across the edge: the neighbour's inward perpendicular d, (x - q) . d <= 0;
//     at a vertex: every edge e leaving it, (x - q) . e <= 0). Otherwise the sphere's nearest
//     point lies on that neighbour, which reports it itself;
//  3. a point reached through two triangles (a centre straight over a shared edge or vertex) is
//     kept once.
// This is the closest-feature rule that Unreal's Chaos engine documents for its mesh contacts
// (FContactTriangleCollector prunes edge and vertex contacts by the features of the face
// contacts), put as a local-minimum test so that it does not depend on the order of the triangles.
// A flat mesh then gives exactly the plane's single contact everywhere, a convex edge or vertex one
// contact with the normal turning round it, and a concave crease one contact per face, as two
// planes would. A centre exactly on the surface takes the mesh's pseudo-normal there (the face
// normal, or the angle-weighted mean of the normals around an edge or vertex). Each kept contact is named by its triangle; a contact that moves onto a triangle
// sharing a vertex with the one it was on keeps its history (wall_contacts.h).
//
// Triangles are binned in a uniform grid whose cells list every triangle within `reach` (the
// largest sphere radius that will ask) of the cell, so a sphere looks at one cell.
#include <cstdint>
#include <memory>
#include <vector>

#include "bagnold/dem/walls/triangle_mesh.h"
#include "bagnold/dem/walls/wall_motion.h"
#include "bagnold/dem/walls/wall_touch.h"

namespace bagnold::dem {

struct MeshTouch {
  WallTouch touch;
  std::uint32_t triangle;  // names the contact for its history
};

class MeshWall {
 public:
  // Throws std::invalid_argument for an empty mesh, a degenerate (zero-area) triangle or reach <= 0.
  MeshWall(TriangleMesh mesh, double reach);

  // Appends the contacts of the sphere (centre x, radius r <= reach) to out.
  void touches(const Vec3& x, double r, std::vector<MeshTouch>& out) const;

  // Triangles sharing at least one vertex with triangle t (t excluded).
  const std::uint32_t* neighbours_begin(std::uint32_t t) const { return &data_->adjacent[data_->adjacent_begin[t]]; }
  const std::uint32_t* neighbours_end(std::uint32_t t) const { return &data_->adjacent[data_->adjacent_begin[t + 1]]; }

  // Calls f(t) for every triangle t binned in the grid cell of x, in ascending order: all those
  // within reach() of x, and some farther (rigid bodies' candidates: walls/rigid_wall_contacts.h).
  template <class F>
  void for_each_triangle_near(const Vec3& x, F&& f) const {
    std::size_t c;
    if (!cell_index(x, c)) return;
    for (std::uint32_t k = data_->cell_begin[c]; k < data_->cell_begin[c + 1]; ++k) f(data_->cell_triangles[k]);
  }

  const TriangleMesh& mesh() const { return data_->mesh; }
  double reach() const { return data_->reach; }

 private:
  struct Data {
    TriangleMesh mesh;
    double reach = 0.0;
    std::vector<std::uint32_t> adjacent_begin, adjacent;   // CSR
    Vec3 origin;                                           // grid corner, m
    double cell = 0.0;                                     // cell width, m
    int nx = 0, ny = 0, nz = 0;
    std::vector<std::uint32_t> cell_begin, cell_triangles;  // CSR
  };
  std::shared_ptr<const Data> data_;  // shared: walls are copied by value

  // The grid cell of x; false outside the grid. Written so that a NaN (a centre at NaN, or 0 * inf
  // for a grid of one infinite cell) is outside too: converting it to an index would be undefined.
  bool cell_index(const Vec3& x, std::size_t& c) const {
    const Data& d = *data_;
    const Vec3 u = (1.0 / d.cell) * (x - d.origin);
    if (!(u.x >= 0 && u.y >= 0 && u.z >= 0 && u.x < d.nx && u.y < d.ny && u.z < d.nz)) return false;
    c = (std::size_t(u.y) * d.nz + std::size_t(u.z)) * d.nx + std::size_t(u.x);
    return true;
  }
};

// A mesh at time t of its motion: the sphere centre is carried back to the mesh's position at t = 0,
// x0 = p0 + R(-t) (x - p(t)), and the normals found there are turned forward by R(t).
struct PlacedMesh {
  const MeshWall* mesh;
  WallMotion motion;
  double t;

  void touches(const Vec3& x, double r, std::vector<MeshTouch>& out) const {
    const Vec3 x0 = motion.pivot + motion.rotate(x - motion.pivot_at(t), -t);
    const std::size_t first = out.size();
    mesh->touches(x0, r, out);
    for (std::size_t k = first; k < out.size(); ++k) out[k].touch.normal = motion.rotate(out[k].touch.normal, t);
  }
};

}  // namespace bagnold::dem
