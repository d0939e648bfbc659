#pragma once
// Rigid bodies of one shape: the centre-of-mass columns of a ParticleStore plus orientation and
// angular momentum.
//
// `bodies` holds the centre of mass (position), its velocity, the force and torque, the mass, and
// the WORLD-frame angular velocity (derived from L each half step, read by the pair loop); its
// `radius` column is the bounding radius, so the neighbour list built on it is the broad phase on
// bounding spheres. Its `inertia` column (a sphere's scalar moment) stays empty: rotation is carried
// by the body-frame principal moments and the world-frame angular momentum here.
#include <vector>

#include "bagnold/dem/particles.h"
#include "bagnold/dem/quaternion.h"
#include "bagnold/dem/rigid_body_rotation.h"

namespace bagnold::dem {

struct RigidBodyStore {
  ParticleStore bodies;
  std::vector<Quaternion> orientation;  // body -> world
  std::vector<Vec3> angular_momentum;   // world frame, kg m^2/s
  PrincipalInertia inertia;             // of every body, body frame

  std::size_t size() const { return bodies.size(); }

  // Appends a body at rest.
  void add_body(const Vec3& centre, const Quaternion& q, double mass, double bounding_radius);

  // Sets the angular velocity (world frame) of body k, updating its angular momentum.
  void set_angular_velocity(std::size_t k, const Vec3& omega);

  // Puts body order[k] at position k (ParticleStore::reorder, with the orientation and the angular
  // momentum following their bodies).
  void reorder(const std::vector<std::uint32_t>& order);
};

// I^-1 v in the world frame for a body of orientation q: R diag(1/I_k) R^T v.
inline Vec3 inverse_inertia_times(const Quaternion& q, const PrincipalInertia& inertia, const Vec3& v) {
  const Vec3 b = rotate_inverse(q, v);
  return rotate(q, {b.x / inertia.moments.x, b.y / inertia.moments.y, b.z / inertia.moments.z});
}

// v.I^-1 v in the world frame, what an effective mass needs: for a symmetric top (I1 = I2, axis a)
// |v|^2 / I1 + (1/I3 - 1/I1) (v.a)^2, without the two rotations.
inline double inverse_inertia_quadratic_form(const Quaternion& q, const PrincipalInertia& inertia, const Vec3& v) {
  if (is_symmetric_top(inertia)) {
    const double i1 = 1.0 / inertia.moments.x, va = dot(v, symmetry_axis(q));
    return i1 * norm2(v) + (1.0 / inertia.moments.z - i1) * va * va;
  }
  return dot(v, inverse_inertia_times(q, inertia, v));
}

// Total translational plus rotational kinetic energy, J.
double kinetic_energy(const RigidBodyStore& s);

}  // namespace bagnold::dem
