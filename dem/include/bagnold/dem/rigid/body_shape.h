#pragma once
// The shape of a rigid non-spherical body in its own frame (symmetry axis e_z), with what the
// simulation needs from it: mass properties, the bounding sphere for the broad phase, the posed
// shape for the narrow phase, and the narrow phase itself with the per-pair state it keeps.
//
// Size convention: the aspect ratio is L/d with d the diameter of the circular cross-section and L
// the total length (for a spherocylinder including both caps, so AR >= 1 and AR = 1 is a sphere; for
// a cylinder AR < 1 is a disk). Sizes are given as the equivalent diameter d_eq of the sphere of
// equal volume, so that stresses normalised by rho d_eq^2 gamma^2 compare across shapes.
// scaled(s) is the same shape with every length times s (a body of a size spread, rigid_bodies.h):
// the same kind and aspect ratio, d_eq times s.
#include <algorithm>

#include "bagnold/dem/quaternion.h"
#include "bagnold/dem/rigid_body_rotation.h"
#include "bagnold/dem/shapes/cylinder_cylinder.h"
#include "bagnold/dem/shapes/cylinder_geometry.h"
#include "bagnold/dem/shapes/segment_closest_points.h"
#include "bagnold/dem/shapes/sphere_chain_sphere_chain.h"
#include "bagnold/dem/shapes/spherocylinder_spherocylinder.h"
#include "bagnold/dem/shapes/superquadric_superquadric.h"

namespace bagnold::dem {

// World-frame symmetry axis of a body with orientation q (the rotation matrix's third column:
// a third of the arithmetic of rotate(q, e_z)).
constexpr Vec3 body_axis(const Quaternion& q) { return symmetry_axis(q); }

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
  SpherocylinderBody scaled(double s) const { return {s * half_length, s * radius}; }

  Posed posed(const Vec3& centre, const Quaternion& q) const { return {centre, body_axis(q), half_length, radius}; }
  static shapes::ShapeContact contact(const Posed& i, const Posed& j, double* /*state*/) {
    return shapes::spherocylinder_spherocylinder_contact(i, j);
  }
  static void reverse_state(double* /*state*/) {}
  // The test of contact() that most pairs fail, inline (pair_contacts.h): axis segments further
  // apart than r_i + r_j.
  static bool proven_apart(const Posed& i, const Posed& j, const double* /*state*/) {
    const shapes::SegmentParameters st =
        shapes::segment_closest_points(i.centre, i.axis, i.half_length, j.centre, j.axis, j.half_length);
    return !(i.radius + j.radius - norm((i.centre + st.s * i.axis) - (j.centre + st.t * j.axis)) > 0.0);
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
  CylinderBody scaled(double s) const { return {s * half_length, s * radius}; }

  Posed posed(const Vec3& centre, const Quaternion& q) const { return {centre, body_axis(q), half_length, radius}; }
  static shapes::ShapeContact contact(const Posed& i, const Posed& j, double* state) {
    return shapes::track_cylinder_contact(i, j, state);
  }
  // The pair seen as (j, i): G(m) = h_i(-m) + h_j(m) becomes G'(m) = G(-m), so the stored direction
  // changes sign, and a minimiser on one body's side circle is on the other's.
  static void reverse_state(double* state) {
    for (int k = 0; k < 3; ++k) state[k] = -state[k];
    using shapes::CylinderStratum;
    if (const auto s = CylinderStratum(int(state[3])); s == CylinderStratum::side_circle_i)
      state[3] = double(CylinderStratum::side_circle_j);
    else if (s == CylinderStratum::side_circle_j)
      state[3] = double(CylinderStratum::side_circle_i);
  }
  // Step 1 of track_cylinder_contact, inline (pair_contacts.h): the stored direction m still
  // separates the pair, G(m) < 0.
  static bool proven_apart(const Posed& i, const Posed& j, const double* state) {
    const Vec3 m{state[0], state[1], state[2]};
    return norm2(m) > 0.0 && shapes::cylinder_support(i, -m) + shapes::cylinder_support(j, m) < 0.0;
  }
  static bool intersect(const Posed& i, const Posed& j) { return shapes::cylinders_intersect(i, j); }
};

// A glued-sphere rod: `count` equal spheres of diameter d glued along the axis, the end spheres
// touching the ends of a cylinder of length L = AR d (centres on |z| <= (L - d)/2, neighbours
// overlapping or touching: count >= AR; count = 1 is a sphere, AR = 1). Sized, like the other
// shapes, by the equivalent diameter of the union's volume (sphere_chain_mass.h), so that its
// stresses compare with those of the true cylinder of the same AR and d_eq.
// Contacts are sphere-sphere sub-contacts (sphere_chain_sphere_chain.h), each with its own history
// of the contact law, kept per pair in sub_contact_slots() slots (rigid/pair_contacts.h).
struct GluedSphereRodBody {
  static constexpr const char* name = "glued-sphere rod";
  static constexpr int max_count = 32;
  using Posed = shapes::SphereChain;

  double half_length;  // of the segment of sphere centres, m
  double radius;       // of each sphere, m
  int count;

  // Throws std::invalid_argument unless d_eq > 0, AR >= 1, 1 <= count <= max_count, count >= AR
  // (neighbours touch) and count = 1 exactly when AR = 1.
  static GluedSphereRodBody from_equivalent_diameter(double equivalent_diameter, double aspect_ratio, int count);

  double volume() const;
  PrincipalInertia principal_inertia(double density) const;
  double bounding_radius() const { return half_length + radius; }
  double smallest_dimension() const { return 2.0 * radius; }
  GluedSphereRodBody scaled(double s) const { return {s * half_length, s * radius, count}; }
  // Sub-contacts of one pair that keep their history: two rods side by side touch through about one
  // sphere pair per sphere, up to two where the contact sits between two spheres.
  int sub_contact_slots() const { return 2 * count + 2; }
  // The key of sphere pair (a, b), a * count + b, for the pair seen as (j, i): b * count + a.
  int reversed_key(int key) const { return (key % count) * count + key / count; }

  Posed posed(const Vec3& centre, const Quaternion& q) const { return {centre, body_axis(q), half_length, radius, count}; }
  // Calls touching(key, contact) for each sub-contact; key in [0, count^2) names the sphere pair.
  template <class F>
  static void for_each_sub_contact(const Posed& i, const Posed& j, F&& touching) {
    shapes::for_each_sphere_contact(i, j, [&](int a, int b, const shapes::ShapeContact& c) { touching(a * j.count + b, c); });
  }
  static bool intersect(const Posed& i, const Posed& j) {
    bool any = false;
    shapes::for_each_sphere_contact(i, j, [&](int, int, const shapes::ShapeContact&) { any = true; });
    return any;
  }
};

// Axisymmetric superquadric (|x|^n + |y|^n) / r^n + |z / h|^n <= 1: cross-section half-width r,
// half-length h along the axis, blockiness n (an ellipsoid of revolution at n = 2, a cylinder-like
// box with rounded edges as n grows). AR = L/d = h/r (< 1: a disk-like body). The narrow phase is
// the midway-point Newton iteration, warm-started from the pair's state; a contact it cannot
// resolve gives no force and is counted (superquadric_superquadric.h, ContactSums).
struct SuperquadricBody {
  static constexpr const char* name = "superquadric";
  static constexpr int history_size = shapes::superquadric_state_size;
  static constexpr double max_blockiness = 10.0;  // the narrow phase is tested up to here
  using Posed = shapes::Superquadric;

  double half_length;  // h, along the body axis, m
  double radius;       // r, of the cross-section, m
  double blockiness;   // n

  // Throws std::invalid_argument unless d_eq > 0, AR > 0 and 2 <= n <= max_blockiness.
  static SuperquadricBody from_equivalent_diameter(double equivalent_diameter, double aspect_ratio, double blockiness);

  Vec3 half_axes() const { return {radius, radius, half_length}; }
  double volume() const;
  PrincipalInertia principal_inertia(double density) const;
  double bounding_radius() const;
  double smallest_dimension() const { return 2.0 * std::min(radius, half_length); }
  SuperquadricBody scaled(double s) const { return {s * half_length, s * radius, blockiness}; }

  Posed posed(const Vec3& centre, const Quaternion& q) const { return {centre, q, half_axes(), blockiness}; }
  static shapes::ShapeContact contact(const Posed& i, const Posed& j, double* state) {
    return shapes::superquadric_superquadric_contact(i, j, state);
  }
  // The stored midway point is in i's body frame, and the pair seen as (j, i) needs it in j's: that
  // takes both poses, which a renumbering does not have. The state is only a warm start, so the
  // reversed pair starts cold (lambda = 0: no previous point) and the solve finds the same point.
  static void reverse_state(double* state) { std::fill_n(state, shapes::superquadric_state_size, 0.0); }
  // Unresolved poses count as overlapping, so that a packing never accepts one.
  static bool intersect(const Posed& i, const Posed& j) {
    double state[shapes::superquadric_state_size] = {};
    const shapes::ShapeContact c = contact(i, j, state);
    return c.touching || !c.converged;
  }
};

}  // namespace bagnold::dem
