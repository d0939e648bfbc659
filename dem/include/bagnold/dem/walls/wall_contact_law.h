#pragma once
// The contact law's force for one wall contact, spheres' (wall_contacts.h) and rigid bodies'
// (rigid_wall_contacts.h) alike: the caller sets the geometry (normal, overlap, r_eff, m_eff), and
// the relative motion is the contact point's velocity vc relative to the wall's surface there and
// the body's spin relative to the wall's. A contact without history (a law that keeps none) runs
// on zeroed scratch.
#include "bagnold/dem/contact/geometry.h"

namespace bagnold::dem {

template <class Law>
contact::ContactForce evaluate_wall_contact(const Law& law, contact::ContactGeometry g, const Vec3& vc,
                                            const Vec3& spin, double dt, double* history) {
  g.normal_velocity = dot(vc, g.normal);
  g.tangential_velocity = vc - g.normal_velocity * g.normal;
  g.relative_angular_velocity = spin;
  g.dt = dt;
  double scratch[Law::history_size > 0 ? Law::history_size : 1] = {};
  return law.evaluate(g, history ? history : scratch);
}

// The particles' law as walls apply it: the same, with the wall friction coefficient (laws with
// no tangential part are the same law).
template <class Law>
Law with_wall_friction(Law law, double friction) {
  if constexpr (requires { law.tangential.friction; }) law.tangential.friction = friction;
  return law;
}

}  // namespace bagnold::dem
