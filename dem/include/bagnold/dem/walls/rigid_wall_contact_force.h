#pragma once
// The force of one contact of a rigid body with a wall, or with anything else of infinite mass and
// inertia (a rough base's fixed sphere): what a rigid pair contact is (rigid/rigid_pair_contact.h)
// with the other body moving with the wall (walls/rigid_wall_contacts.h):
//   lever arm b = c - x, c the contact point, x the centre of mass;
//   relative velocity v_c = v + w x b - v_wall(c), relative spin w - w_wall;
//   1/m* = 1/m + (b x n) . I^-1 (b x n),   R* = min(R*_contact, r_cap);
//   force F on the body, torque b x F (+ the rolling torque).
#include <algorithm>

#include "bagnold/dem/contact/geometry.h"
#include "bagnold/dem/rigid/rigid_bodies.h"
#include "bagnold/dem/shapes/shape_contact.h"
#include "bagnold/dem/walls/wall_contact_law.h"

namespace bagnold::dem {

// Adds the force and torque of contact c to body i of s and returns them; `wall_velocity` is the
// wall's surface velocity at the contact point, `wall_spin` its angular velocity.
template <class Law>
contact::ContactForce add_rigid_wall_contact(RigidBodyStore& s, std::size_t i, const shapes::ShapeContact& c,
                                             double r_cap, const Law& law, const Vec3& wall_velocity,
                                             const Vec3& wall_spin, double dt, double* history) {
  ParticleStore& p = s.bodies;
  const Vec3 b = c.point - p.position[i];
  contact::ContactGeometry g;
  g.normal = c.normal;
  g.overlap = c.overlap;
  g.r_eff = std::min(c.r_eff, r_cap);
  g.m_eff = 1.0 / (1.0 / p.mass[i] + inverse_inertia_quadratic_form(s.orientation[i], s.inertia_of(i), cross(b, c.normal)));
  const Vec3 vc = p.velocity[i] + cross(p.angular_velocity[i], b) - wall_velocity;
  const contact::ContactForce f = evaluate_wall_contact(law, g, vc, p.angular_velocity[i] - wall_spin, dt, history);
  p.force[i] += f.force;
  p.torque[i] += cross(b, f.force) + f.rolling_torque;
  return f;
}

}  // namespace bagnold::dem
