#include "bagnold/dem/particles.h"

#include <algorithm>
#include <numbers>
#include <utility>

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

namespace {

// A column the particles do not use (a rigid body's scalar inertia) stays empty.
template <class T>
void permute(std::vector<T>& a, const std::vector<std::uint32_t>& order) {
  if (a.empty()) return;
  std::vector<T> b(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) b[k] = a[order[k]];
  a = std::move(b);
}

}  // namespace

void ParticleStore::reorder(const std::vector<std::uint32_t>& order) {
  permute(position, order);
  permute(velocity, order);
  permute(angular_velocity, order);
  permute(force, order);
  permute(torque, order);
  permute(radius, order);
  permute(mass, order);
  permute(inertia, order);
  permute(type, order);
  permute(tag, order);
}

double sphere_volume_in_tag_order(const std::vector<double>& radius, const std::vector<std::uint64_t>& tag) {
  std::vector<std::pair<std::uint64_t, double>> by_tag;
  by_tag.reserve(radius.size());
  for (std::size_t k = 0; k < radius.size(); ++k) by_tag.emplace_back(tag.at(k), radius[k]);
  std::sort(by_tag.begin(), by_tag.end());
  double v = 0.0;
  for (const auto& [t, r] : by_tag) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return v;
}

}  // namespace bagnold::dem
