#pragma once
// Velocity-Verlet for rigid bodies: translation as for spheres, rotation by the NO_SQUISH splitting
// (rigid_body_rotation.h), which needs the torque at the new orientation exactly as translation needs
// the force at the new position:
//   first half:  v += F dt/(2m);  L += T dt/2;  q <- free rotation of q under L over dt;  x += v dt
//   second half: v += F dt/(2m);  L += T dt/2               (F, T at the new x, q)
// After each half the world angular velocity omega = R I^-1 R^T L is refreshed for the pair loop.
// The Lees-Edwards wrap shifts x and v only: the sliding images move by translation, so q and L of
// a body that crosses the y faces are unchanged.
#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/dem/neighbor_list.h"
#include "bagnold/dem/rigid/rigid_bodies.h"

namespace bagnold::dem {

void rigid_body_verlet_first_half(RigidBodyStore& s, const LeesEdwardsBox& box, NeighborList& list, double dt,
                                  int threads);

void rigid_body_verlet_second_half(RigidBodyStore& s, double dt, int threads);

}  // namespace bagnold::dem
