#include "bagnold/dem/rigid/rigid_body_verlet.h"

#include <algorithm>

#include "bagnold/dem/velocity_verlet.h"

namespace bagnold::dem {

void rigid_body_verlet_first_half(RigidBodyStore& s, const LeesEdwardsBox& box, NeighborList& list, double dt,
                                  int threads) {
  ParticleStore& p = s.bodies;
  const std::size_t n = p.size();
  std::vector<Vec3>& u = list.nonaffine_displacement();
  const double half = 0.5 * dt;
  double max_u2 = 0.0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : max_u2)
  for (std::size_t i = 0; i < n; ++i) {
    Vec3& v = p.velocity[i];
    v += (half / p.mass[i]) * p.force[i];
    s.angular_momentum[i] += half * p.torque[i];
    const PrincipalInertia inertia = s.inertia_of(i);
    rotate_freely(s.orientation[i], s.angular_momentum[i], inertia, dt);
    p.angular_velocity[i] = world_angular_velocity(s.orientation[i], s.angular_momentum[i], inertia);
    max_u2 = std::max(max_u2, drift_and_wrap(p.position[i], v, u[i], box, dt));
  }
  list.set_max_displacement_squared(max_u2);
}

void rigid_body_verlet_second_half(RigidBodyStore& s, double dt, int threads) {
  ParticleStore& p = s.bodies;
  const std::size_t n = p.size();
  const double half = 0.5 * dt;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    p.velocity[i] += (half / p.mass[i]) * p.force[i];
    s.angular_momentum[i] += half * p.torque[i];
    p.angular_velocity[i] = world_angular_velocity(s.orientation[i], s.angular_momentum[i], s.inertia_of(i));
  }
}

}  // namespace bagnold::dem
