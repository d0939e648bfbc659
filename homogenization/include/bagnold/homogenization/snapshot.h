#pragma once
// What a scene hands to the homogenization library: one record per particle and one per pairwise
// interaction, filled from the engine's state or from a saved snapshot. Plain data in SI units; no
// engine types beyond Vec3, so any scene (shear cell, chute, hopper, fibres) can fill them.
//
// Frame: x is the flow direction, y the gradient direction, z the vorticity direction.
#include <Eigen/Dense>

#include <cstddef>

#include "bagnold/dem/vec3.h"

namespace bagnold::homogenization {

using dem::Vec3;

enum class ShapeKind { sphere, spherocylinder, cylinder };

struct ParticleSample {
  Vec3 position;          // centre of mass, m
  Vec3 velocity;          // of the centre of mass, m/s
  Vec3 angular_velocity;  // rad/s, world frame
  Vec3 axis{0, 0, 1};     // unit symmetry axis: the rod axis, or the normal of a disk
  double mass = 0.0;      // kg
  // Principal moments of inertia of an axisymmetric body about its axis and about a transverse
  // axis through the centre of mass, kg m^2.
  double axial_inertia = 0.0;
  double transverse_inertia = 0.0;
  ShapeKind shape = ShapeKind::sphere;
  // Extent along the axis, m: the cylinder's length; end to end, caps included, for a
  // spherocylinder; the diameter for a sphere.
  double length = 0.0;
  double diameter = 0.0;  // of the cross-section (of the caps for a spherocylinder), m
};

// A contact carries a repulsive (or cohesive) force through touching surfaces; a bond is a
// permanent link of a bonded-particle fibre; cohesion is an attraction between bodies that do
// not touch (a liquid bridge). Each kind has its own stress contribution.
enum class InteractionKind { contact, bond, cohesion };

struct ContactSample {
  std::size_t i = 0, j = 0;  // particle indices into the snapshot's particle list
  Vec3 point;                // contact point, m
  Vec3 normal;               // unit, pointing from j to i
  Vec3 force;                // total force on i from j (normal + tangential), N; j feels -force
  Vec3 branch_i;             // contact point minus the centre of mass of i, m
  Vec3 branch_j;             // contact point minus the centre of mass of j, m
  Vec3 branch;               // x_i - x_j between centres through the nearest (sheared) image, m
  InteractionKind kind = InteractionKind::contact;
};

// The imposed mean flow the kinetic quantities are fluctuations about: simple shear
// u = shear_rate (y - y_at_rest) e_x, which turns bodies at the mean spin -shear_rate/2 e_z (half
// the vorticity). shear_rate = 0 describes a scene at rest.
struct SimpleShearFlow {
  double shear_rate = 0.0;  // 1/s
  double y_at_rest = 0.0;   // m
  Vec3 velocity(const Vec3& position) const { return {shear_rate * (position.y - y_at_rest), 0.0, 0.0}; }
  Vec3 spin() const { return {0.0, 0.0, -0.5 * shear_rate}; }
};

inline Eigen::Vector3d to_eigen(const Vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace bagnold::homogenization
