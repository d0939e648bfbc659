#include "bagnold/dem/particles.h"

#include <numbers>

namespace bagnold::dem {

void ParticleStore::add_sphere(const Vec3& x, double r, double density, std::uint32_t type_id) {
  const double m = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  tag.push_back(position.size());
  position.push_back(x);
  velocity.push_back({});
  angular_velocity.push_back({});
  force.push_back({});
  torque.push_back({});
  radius.push_back(r);
  mass.push_back(m);
  inertia.push_back(0.4 * m * r * r);
  type.push_back(type_id);
}

}  // namespace bagnold::dem
