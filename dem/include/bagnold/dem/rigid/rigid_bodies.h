#pragma once
// Rigid bodies of one shape: the centre-of-mass columns of a ParticleStore plus orientation and
// angular momentum.
//
// `bodies` holds the centre of mass (position), its velocity, the force and torque, the mass, and
// the WORLD-frame angular velocity (derived from L each half step, read by the pair loop); its
// `radius` column is the bounding radius, so the neighbour list built on it is the broad phase on
// bounding spheres. Its `inertia` column (a sphere's scalar moment) stays empty: rotation is carried
// by the body-frame principal moments and the world-frame angular momentum here.
//
// Sizes. The bodies share one shape kind and aspect ratio; their sizes may differ by a geometric
// scale factor s_k (`scale`): body k is the shape with every length times s_k, so its mass is
// s_k^3 and its principal moments s_k^5 those of the unit body (`inertia`), and its bounding radius
// s_k that of the shape. A store of one size leaves `scale` empty, and every reader of it takes the
// unit body's properties unchanged (bit for bit, at no cost in the pair loop, which is compiled for
// either case: rigid_contact_force_loop.h).
#include <vector>

#include "bagnold/dem/particles.h"
#include "bagnold/dem/quaternion.h"
#include "bagnold/dem/rigid_body_rotation.h"

namespace bagnold::dem {

struct RigidBodyStore {
  ParticleStore bodies;
  std::vector<Quaternion> orientation;  // body -> world
  std::vector<Vec3> angular_momentum;   // world frame, kg m^2/s
  PrincipalInertia inertia;             // of the unit body (scale 1), body frame
  std::vector<double> scale;            // s_k per body, or empty: every body of scale 1

  std::size_t size() const { return bodies.size(); }
  bool sized() const { return !scale.empty(); }
  double scale_of(std::size_t k) const { return scale.empty() ? 1.0 : scale[k]; }
  // The shape of body k: `shape` (the unit body's) scaled by s_k.
  template <class Shape>
  Shape shape_of(const Shape& shape, std::size_t k) const {
    return scale.empty() ? shape : shape.scaled(scale[k]);
  }
  // The principal moments of body k: s_k^5 those of the unit body.
  PrincipalInertia inertia_of(std::size_t k) const {
    if (scale.empty()) return inertia;
    const double s = scale[k], s5 = s * s * s * s * s;
    return {s5 * inertia.moments};
  }

  // Appends a body at rest (`mass` and `bounding_radius` its own, of scale `body_scale`). A store
  // of one size stays unsized while every body added has scale 1.
  void add_body(const Vec3& centre, const Quaternion& q, double mass, double bounding_radius, double body_scale = 1.0);

  // Sets the angular velocity (world frame) of body k, updating its angular momentum.
  void set_angular_velocity(std::size_t k, const Vec3& omega);

  // Puts body order[k] at position k (ParticleStore::reorder, with the orientation, the angular
  // momentum and the scale following their bodies).
  void reorder(const std::vector<std::uint32_t>& order);

  // Keeps the bodies k with keep(k), in order (an outflow's removal, ParticleStore's columns apart).
  template <class Keep>
  void keep_rigid_columns(Keep&& keep) {
    std::size_t kept = 0;
    for (std::size_t k = 0; k < orientation.size(); ++k)
      if (keep(k)) {
        orientation[kept] = orientation[k];
        angular_momentum[kept] = angular_momentum[k];
        if (sized()) scale[kept] = scale[k];
        ++kept;
      }
    orientation.resize(kept);
    angular_momentum.resize(kept);
    if (sized()) scale.resize(kept);
  }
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
