#pragma once
// The shape of a rigid non-spherical body in its own frame (symmetry axis e_z), with what the
// simulation needs from it: mass properties, the bounding sphere for the broad phase, the posed
// shape for the narrow phase, and the narrow phase itself with the per-pair state it keeps.
//
// Size convention: the aspect ratio is L/d with d the diameter of the circular cross-section and L
// the total length (for a spherocylinder including both caps, so AR >= 1 and AR = 1 is a sphere; for
// a cylinder AR < 1 is a disk). Sizes are given as the equivalent diameter d_eq of the sphere of
// equal volume, so that stresses normalised by rho d_eq^2 gamma^2 compare across shapes.
#include "bagnold/dem/quaternion.h"
#include "bagnold/dem/rigid_body_rotation.h"
#include "bagnold/dem/shapes/cylinder_cylinder.h"
#include "bagnold/dem/shapes/spherocylinder_spherocylinder.h"

namespace bagnold::dem {

// Spherocylinder: the points within `radius` of the axis segment |z| <= half_length.
struct SpherocylinderBody {
  static constexpr const char* name = "spherocylinder";
  static constexpr int history_size = 0;  // the exact narrow phase keeps no state
  using Posed = shapes::Spherocylinder;

  double half_length;  // of the axis segment, m
  double radius;       // m

  // Throws std::invalid_argument unless d_eq > 0 and AR >= 1.
  static SpherocylinderBody from_equivalent_diameter(double equivalent_diameter, double aspect_ratio);

  double volume() const;
  PrincipalInertia principal_inertia(double density) const;
  double bounding_radius() const { return half_length + radius; }
  double smallest_dimension() const { return 2.0 * radius; }

  Posed posed(const Vec3& centre, const Vec3& axis) const { return {centre, axis, half_length, radius}; }
  static shapes::ShapeContact contact(const Posed& i, const Posed& j, double* /*state*/) {
    return shapes::spherocylinder_spherocylinder_contact(i, j);
  }
  static bool intersect(const Posed& i, const Posed& j) {
    return shapes::spherocylinder_spherocylinder_contact(i, j).touching;
  }
};

// Flat-ended circular cylinder |z| <= half_length, x^2 + y^2 <= radius^2: a rod or a disk.
struct CylinderBody {
  static constexpr const char* name = "cylinder";
  // The narrow phase is warm-started from the previous step's minimising direction and its stratum,
  // kept per pair in the contact history (cylinder_cylinder.h, track_cylinder_contact).
  static constexpr int history_size = shapes::cylinder_tracking_state_size;
  using Posed = shapes::Cylinder;

  double half_length;
  double radius;

  // Throws std::invalid_argument unless d_eq > 0 and AR > 0.
  static CylinderBody from_equivalent_diameter(double equivalent_diameter, double aspect_ratio);

  double volume() const;
  PrincipalInertia principal_inertia(double density) const;
  double bounding_radius() const;
  double smallest_dimension() const { return std::min(2.0 * radius, 2.0 * half_length); }

  Posed posed(const Vec3& centre, const Vec3& axis) const { return {centre, axis, half_length, radius}; }
  static shapes::ShapeContact contact(const Posed& i, const Posed& j, double* state) {
    return shapes::track_cylinder_contact(i, j, state);
  }
  static bool intersect(const Posed& i, const Posed& j) { return shapes::cylinders_intersect(i, j); }
};

// World-frame symmetry axis of a body with orientation q.
constexpr Vec3 body_axis(const Quaternion& q) { return rotate(q, Vec3{0, 0, 1}); }

}  // namespace bagnold::dem
