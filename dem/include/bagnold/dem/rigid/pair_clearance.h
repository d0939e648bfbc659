#pragma once
// A lower bound of the distance between two bodies that the narrow phase has just found apart, from
// what it proved them apart by: the separation margins of the pair loop (separation_margins.h) skip
// the pair until its bodies may have moved that far. Every bound here is certified (to round-off):
// too large a clearance would let a touching pair go unseen, too small only costs a visit.
//
// Two kinds of bound serve:
//   * the bounding capsules' gap, |p_i - p_j| - r_i - r_j for the closest points p of the two axis
//     segments (bounding_capsule.h): every body lies inside its capsule. Each body is given as its
//     own (scaled, for a size spread) shape. Exact for spherocylinders
//     (glued rods take the exact gap of their nearest spheres instead);
//   * a separating plane of unit normal m: the bodies' extents along m, [m.x] over each body, are
//     disjoint, and the gap between them, -(h_i(-m) + h_j(m)) with h the support functions, is at
//     most the distance of any point of i from any point of j (weak duality: |x - y| >= m.(x - y)).
//     The cylinder's tracked direction (cylinder_cylinder.h) is such an m where it separates, and at
//     an apart pair's minimiser the gap is the distance itself; the superquadric's is the tangent
//     plane at its midway point (superquadric_superquadric.h), or the best of the separating axes
//     of its bounding boxes (oriented_boxes.h).
// The larger of the bounds a shape has is taken. A value <= 0 proves nothing.
#include <algorithm>
#include <cmath>
#include <limits>

#include "bagnold/dem/rigid/bounding_capsule.h"
#include "bagnold/dem/shapes/oriented_boxes.h"

namespace bagnold::dem {

inline double capsule_gap(const BoundingCapsule& ci, const Vec3& centre_i, const Vec3& axis_i,
                          const BoundingCapsule& cj, const Vec3& centre_j, const Vec3& axis_j) {
  const shapes::SegmentParameters st =
      shapes::segment_closest_points(centre_i, axis_i, ci.half_length, centre_j, axis_j, cj.half_length);
  return norm((centre_i + st.s * axis_i) - (centre_j + st.t * axis_j)) - ci.radius - cj.radius;
}

inline double pair_clearance(const SpherocylinderBody& bi, const SpherocylinderBody& bj,
                             const shapes::Spherocylinder& i, const shapes::Spherocylinder& j, const double* /*state*/) {
  return capsule_gap(bounding_capsule(bi), i.centre, i.axis, bounding_capsule(bj), j.centre, j.axis);
}

// The exact gap of two glued rods: each sphere of i against the sphere of j whose centre is nearest
// to it, the one nearest along j's axis (the centres are evenly spaced on it).
inline double pair_clearance(const GluedSphereRodBody&, const GluedSphereRodBody&, const shapes::SphereChain& i,
                             const shapes::SphereChain& j, const double* /*slots*/) {
  const double spacing = j.spacing();
  double nearest2 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < i.count; ++a) {
    const Vec3 x = i.sphere_centre(a);
    const int b = j.count > 1 ? std::clamp(int(std::lround((dot(x - j.centre, j.axis) + j.half_length) / spacing)), 0,
                                           j.count - 1)
                              : 0;
    nearest2 = std::min(nearest2, norm2(x - j.sphere_centre(b)));
  }
  return std::sqrt(nearest2) - i.radius - j.radius;
}

// The tracked direction (state[0..2], the narrow phase's state after the law's history) is a unit
// vector, or zero for a pair not yet seen; a disk's capsule is its bounding sphere.
inline double pair_clearance(const CylinderBody& bi, const CylinderBody& bj, const shapes::Cylinder& i,
                             const shapes::Cylinder& j, const double* state) {
  const Vec3 m{state[0], state[1], state[2]};
  const double plane = norm2(m) > 0.0
                           ? -(shapes::cylinder_support(i, -m) + shapes::cylinder_support(j, m)) / norm(m)
                           : 0.0;
  return std::max(plane, capsule_gap(bounding_capsule(bi), i.centre, i.axis, bounding_capsule(bj), j.centre, j.axis));
}

// A pair proven apart by its bounding boxes before any midway point was sought has no plane: the
// boxes' clearance (oriented_boxes.h) is what proved it.
inline double pair_clearance(const SuperquadricBody&, const SuperquadricBody&, const shapes::Superquadric& i,
                             const shapes::Superquadric& j, const double* state) {
  return std::max(shapes::superquadric_plane_clearance(i, j, state),
                  shapes::oriented_boxes_clearance(i.centre, i.orientation, i.half_axes, j.centre, j.orientation,
                                                   j.half_axes));
}

}  // namespace bagnold::dem
