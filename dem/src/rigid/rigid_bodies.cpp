#include "bagnold/dem/rigid/rigid_bodies.h"

#include <utility>

namespace bagnold::dem {

void RigidBodyStore::add_body(const Vec3& centre, const Quaternion& q, double mass, double bounding_radius,
                              double body_scale) {
  const bool sized_store = sized() || body_scale != 1.0;
  if (sized_store && scale.empty()) scale.assign(size(), 1.0);  // the bodies so far, of scale 1
  ParticleStore& p = bodies;
  p.tag.push_back(p.position.size());
  p.position.push_back(centre);
  p.velocity.push_back({});
  p.angular_velocity.push_back({});
  p.force.push_back({});
  p.torque.push_back({});
  p.radius.push_back(bounding_radius);
  p.mass.push_back(mass);
  p.type.push_back(0);
  orientation.push_back(normalized(q));
  angular_momentum.push_back({});
  if (sized_store) scale.push_back(body_scale);
}

// L = I omega = R diag(I_k) R^T omega.
void RigidBodyStore::set_angular_velocity(std::size_t k, const Vec3& omega) {
  const Vec3 b = rotate_inverse(orientation[k], omega);
  const Vec3 I = inertia_of(k).moments;
  angular_momentum[k] = rotate(orientation[k], {I.x * b.x, I.y * b.y, I.z * b.z});
  bodies.angular_velocity[k] = omega;
}

void RigidBodyStore::reorder(const std::vector<std::uint32_t>& order) {
  bodies.reorder(order);
  std::vector<Quaternion> q(order.size());
  std::vector<Vec3> l(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    q[k] = orientation[order[k]];
    l[k] = angular_momentum[order[k]];
  }
  orientation = std::move(q);
  angular_momentum = std::move(l);
  if (sized()) {
    std::vector<double> sc(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) sc[k] = scale[order[k]];
    scale = std::move(sc);
  }
}

double kinetic_energy(const RigidBodyStore& s) {
  double e = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k)
    e += 0.5 * s.bodies.mass[k] * norm2(s.bodies.velocity[k]) +
         rotational_kinetic_energy(s.orientation[k], s.angular_momentum[k], s.inertia_of(k));
  return e;
}

}  // namespace bagnold::dem
