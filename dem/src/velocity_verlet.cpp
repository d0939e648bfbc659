#include "bagnold/dem/velocity_verlet.h"

#include <algorithm>

namespace bagnold::dem {

void velocity_verlet_first_half(ParticleStore& p, const LeesEdwardsBox& box, NeighborList& list, double dt,
                                int threads) {
  const std::size_t n = p.size();
  std::vector<Vec3>& u = list.nonaffine_displacement();
  const double half = 0.5 * dt;
  double max_u2 = 0.0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : max_u2)
  for (std::size_t i = 0; i < n; ++i) {
    const double inv_m = 1.0 / p.mass[i], inv_i = 1.0 / p.inertia[i];
    Vec3& v = p.velocity[i];
    v += (half * inv_m) * p.force[i];
    p.angular_velocity[i] += (half * inv_i) * p.torque[i];
    const Vec3 dx = dt * v;
    u[i] += dx;
    u[i].x -= box.mean_velocity_x(p.position[i].y) * dt;
    max_u2 = std::max(max_u2, norm2(u[i]));
    p.position[i] += dx;
    box.wrap(p.position[i], v);
  }
  list.set_max_displacement_squared(max_u2);
}

void velocity_verlet_second_half(ParticleStore& p, double dt, int threads) {
  const std::size_t n = p.size();
  const double half = 0.5 * dt;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i) {
    p.velocity[i] += (half / p.mass[i]) * p.force[i];
    p.angular_velocity[i] += (half / p.inertia[i]) * p.torque[i];
  }
}

}  // namespace bagnold::dem
