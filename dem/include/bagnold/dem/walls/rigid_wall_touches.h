#pragma once
// Where a rigid body (a posed shape of shapes/shapes.h) touches each kind of wall: the narrow phase
// of the rigid-body wall contacts (walls/rigid_wall_contacts.h), built on the half-space kernel
// (shapes/half_space_contacts.h). Each wall calls touching(feature, contact) for every contact,
// with the body as i and the wall as j (the normal from the wall into the body), `feature` naming
// the contact for its spring history.
//
//  * Plane: a half-space; the kernel's contacts, exact. Feature k: the body point k of the kernel.
//  * Rectangle and mesh triangle: two-sided sheets. The body is on the side of its centre, and over
//    the face the sheet acts as the half-space below its plane on that side: the kernel's contacts
//    with that half-space, kept where the contact point lies over the face (its projection inside
//    the closed rectangle or triangle). Exact for a body whose contact points lie over the face.
//    A mesh's triangles are taken together: where several triangles' planes coincide (a flat
//    mesh), a body point over their shared edge or vertex is kept once, so a flat mesh gives the
//    plane's contacts and a body slides across its edges without a bump or a snag; in a
//    concave crease a body point may touch both faces, each with its own plane (as two plane
//    walls). Feature t * slots + k for body point k on triangle t, so that a contact moving onto
//    a neighbouring triangle may inherit its springs (wall_contact_history.h).
// What the sheets do not give: contacts of a body point beyond a free edge or a convex crease
// (the rim of a rectangle or of a mesh's boundary, the ridge between two faces turning away from
// the body). A body whose points hang over such an edge is held only by those over the faces.
// Cone walls do not touch rigid bodies (the caller refuses them).
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "bagnold/dem/shapes/half_space_contacts.h"
#include "bagnold/dem/walls/mesh_wall.h"
#include "bagnold/dem/walls/plane_wall.h"
#include "bagnold/dem/walls/rectangle_wall.h"

namespace bagnold::dem {

template <class Posed, class F>
void rigid_touches(const PlaneWall& w, const Posed& body, F&& touching) {
  shapes::for_each_half_space_contact(body, shapes::HalfSpace{w.point, w.normal}, touching);
}

// The half-space of a sheet through `point` with unit normal n seen from the body centre c.
inline shapes::HalfSpace sheet_half_space(const Vec3& point, const Vec3& n, const Vec3& c) {
  return {point, dot(c - point, n) >= 0.0 ? n : -n};
}

template <class Posed, class F>
void rigid_touches(const RectangleWall& w, const Posed& body, F&& touching) {
  const Vec3 axb = cross(w.half_edge_a, w.half_edge_b);
  const shapes::HalfSpace h = sheet_half_space(w.centre, (1.0 / norm(axb)) * axb, body.centre);
  const double aa = norm2(w.half_edge_a), bb = norm2(w.half_edge_b);
  shapes::for_each_half_space_contact(body, h, [&](int k, const shapes::ShapeContact& c) {
    const Vec3 d = c.point - w.centre;
    if (std::abs(dot(d, w.half_edge_a)) <= aa && std::abs(dot(d, w.half_edge_b)) <= bb) touching(k, c);
  });
}

// A mesh, in its frame at t = 0 (the caller carries the body there and the contacts back, as for
// spheres: PlacedMesh). `reach` bounds the distance from the body's centre to any of its points
// (its bounding radius): farther triangles are passed over.
template <class Posed, class F>
void rigid_touches(const MeshWall& mesh, const Posed& body, double reach, F&& touching) {
  const TriangleMesh& m = mesh.mesh();
  const int slots = shapes::half_space_contact_slots(body);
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
    throw std::runtime_error("a rigid body touches more than 64 mesh faces: the mesh is finer than the body");
  };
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
    const shapes::HalfSpace h = sheet_half_space(planes[plane].point, planes[plane].normal, body.centre);
    shapes::for_each_half_space_contact(body, h, [&](int k, const shapes::ShapeContact& contact) {
      // Over the closed triangle: the contact point on the inner side of each edge (by -1e-12 of the
      // edge's length times the reach: a point on an edge shared by two triangles is then inside
      // both despite round-off, and kept once below).
      const Vec3& x = contact.point;
      const auto outside = [&](const Vec3& from, const Vec3& to) {
        return dot(cross(to - from, x - from), np) < -1e-12 * norm(to - from) * reach;
      };
      if (outside(a, b) || outside(b, c) || outside(c, a)) return;
      for (int j = 0; j < n_kept; ++j)
        if (kept[j].k == k && kept[j].plane == plane) return;
      if (n_kept == 64) too_many();
      kept[n_kept++] = {k, plane};
      touching(t * std::uint32_t(slots) + std::uint32_t(k), contact);
    });
  });
}

}  // namespace bagnold::dem
