#pragma once
// The contact of two rigid bodies as the contact law sees it, shared by the pair loop
// (rigid_contact_force_loop.h, through pair_contacts.h) and by samplers that re-evaluate contacts
// on sampling steps.
//
// From the ShapeContact (normal n from j to i, contact point c) the law's ContactGeometry is built as
// for spheres, with the rigid-body kinematics of the contact point:
//   lever arms b_i = c - x_i, b_j = c - x_j (x_j: the nearest image of j's centre),
//   relative velocity v_c = (v_i + w_i x b_i) - (v_j + w_j x b_j) + the Lees-Edwards image shift,
//   torques b_i x F on i and -b_j x F on j (plus any rolling torque).
// Effective mass: the mass that resists relative motion of the two contact points along n,
//   1/m* = 1/m_i + 1/m_j + (b_i x n).I_i^-1 (b_i x n) + (b_j x n).I_j^-1 (b_j x n),
// so that the normal motion of the contact is the one-degree-of-freedom impact the damping was
// calibrated on and an eccentric impact has the same restitution coefficient as a central one
// (for spheres the lever terms vanish and m* = m_i m_j / (m_i + m_j)).
// Effective radius: Hertz's R* = 1/sqrt(det K) is infinite for conformal contacts (parallel sides,
// a face on a face or on a side), where the force of a line or area contact is not Hertzian. We cap
// R* at the cross-section radius r of the bodies, the value of two sides crossing at right angles:
// the stiffness is then continuous as a crossing angle closes to parallel, bounded (so the time
// step chosen from R* = r resolves every contact) and of the right order for the width of a real
// line contact. Bodies of different sizes take the cap of the smaller (the caller's r_eff_cap). See
// RigidBodySimulation for the time step.
#include <algorithm>
#include <optional>

#include "bagnold/dem/contact/geometry.h"
#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/rigid/rigid_bodies.h"

namespace bagnold::dem {

// One body of a pair as the narrow phase sees it, posed at the centre the pair sees (j: the nearest
// image). Its velocities, mass and orientation are read from the store only for a pair that touches
// (rigid_pair_contact): most pairs the bounding spheres pass on are apart, and loading all of a
// neighbour's columns for each of them was most of what such a pair cost.
template <class Shape>
struct PosedBody {
  Vec3 centre;
  typename Shape::Posed posed;
  std::uint32_t index;
};

template <class Shape>
PosedBody<Shape> posed_body(const RigidBodyStore& s, const Shape& shape, std::uint32_t k, const Vec3& centre) {
  return {centre, s.shape_of(shape, k).posed(centre, s.orientation[k]), k};
}

struct RigidPairContact {
  contact::ContactGeometry geometry;
  Vec3 point;             // contact point, m
  Vec3 lever_i, lever_j;  // b_i = c - x_i, b_j = c - x_j, m
};

// The contact of i with j (posed at the nearest image `mim` of j's centre), bodies of the store `s`,
// for the touching narrow-phase contact `sc` of their shapes.
template <class Shape>
RigidPairContact rigid_pair_contact(const shapes::ShapeContact& sc, const PosedBody<Shape>& i,
                                    const PosedBody<Shape>& j, const MinimumImage& mim, const RigidBodyStore& s,
                                    double r_eff_cap, double dt) {
  const ParticleStore& p = s.bodies;
  RigidPairContact c;
  c.point = sc.point;
  c.lever_i = sc.point - i.centre;
  c.lever_j = sc.point - j.centre;
  const Vec3 ni = cross(c.lever_i, sc.normal), nj = cross(c.lever_j, sc.normal);
  contact::ContactGeometry& g = c.geometry;
  g.normal = sc.normal;
  g.overlap = sc.overlap;
  g.r_eff = std::min(sc.r_eff, r_eff_cap);
  g.m_eff = 1.0 / (1.0 / p.mass[i.index] + 1.0 / p.mass[j.index] +
                   inverse_inertia_quadratic_form(s.orientation[i.index], s.inertia_of(i.index), ni) +
                   inverse_inertia_quadratic_form(s.orientation[j.index], s.inertia_of(j.index), nj));
  const Vec3 &w_i = p.angular_velocity[i.index], &w_j = p.angular_velocity[j.index];
  Vec3 vc = (p.velocity[i.index] + cross(w_i, c.lever_i)) - (p.velocity[j.index] + cross(w_j, c.lever_j));
  vc.x += mim.velocity_shift;
  g.normal_velocity = dot(vc, g.normal);
  g.tangential_velocity = vc - g.normal_velocity * g.normal;
  g.relative_angular_velocity = w_i - w_j;
  g.dt = dt;
  return c;
}

}  // namespace bagnold::dem
