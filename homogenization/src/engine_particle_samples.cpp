#include "bagnold/homogenization/engine_particle_samples.h"

#include "bagnold/homogenization/collect_in_index_order.h"

namespace bagnold::homogenization {

namespace {
// The centre-of-mass motion and the mass of particle k.
ParticleSample centre_of_mass(const dem::ParticleStore& p, std::size_t k) {
  ParticleSample s;
  s.position = p.position[k];
  s.velocity = p.velocity[k];
  s.angular_velocity = p.angular_velocity[k];
  s.mass = p.mass[k];
  return s;
}

// `length` end to end along the axis, caps included, of the unit body: each body's are times its
// scale (RigidBodyStore::scale), its moments times the scale^5.
std::vector<ParticleSample> body_samples(const dem::RigidBodyStore& s, ShapeKind shape, double diameter, double length,
                                         int threads) {
  const auto fill = [&](std::size_t first, std::size_t last, std::vector<ParticleSample>& out) {
    for (std::size_t k = first; k < last; ++k) {
      ParticleSample b = centre_of_mass(s.bodies, k);
      b.axis = dem::body_axis(s.orientation[k]);
      const dem::PrincipalInertia inertia = s.inertia_of(k);
      b.axial_inertia = inertia.moments.z;
      b.transverse_inertia = inertia.moments.x;
      b.shape = shape;
      b.diameter = s.scale_of(k) * diameter;
      b.length = s.scale_of(k) * length;
      out.push_back(b);
    }
  };
  return collect_in_index_order<ParticleSample>(s.size(), threads, fill, 1);
}
}  // namespace

std::vector<ParticleSample> particle_samples(const dem::ParticleStore& p, int threads) {
  const auto fill = [&](std::size_t first, std::size_t last, std::vector<ParticleSample>& out) {
    for (std::size_t k = first; k < last; ++k) {
      ParticleSample s = centre_of_mass(p, k);
      s.axial_inertia = s.transverse_inertia = p.inertia[k];
      s.shape = ShapeKind::sphere;
      s.length = s.diameter = 2.0 * p.radius[k];
      out.push_back(s);
    }
  };
  return collect_in_index_order<ParticleSample>(p.size(), threads, fill, 1);
}

std::vector<ParticleSample> particle_samples(const dem::RigidBodyStore& s, const dem::SpherocylinderBody& shape, int threads) {
  return body_samples(s, ShapeKind::spherocylinder, 2.0 * shape.radius, 2.0 * (shape.half_length + shape.radius), threads);
}

std::vector<ParticleSample> particle_samples(const dem::RigidBodyStore& s, const dem::CylinderBody& shape, int threads) {
  return body_samples(s, ShapeKind::cylinder, 2.0 * shape.radius, 2.0 * shape.half_length, threads);
}

std::vector<ParticleSample> particle_samples(const dem::RigidBodyStore& s, const dem::GluedSphereRodBody& shape, int threads) {
  return body_samples(s, ShapeKind::spherocylinder, 2.0 * shape.radius, 2.0 * (shape.half_length + shape.radius), threads);
}

std::vector<ParticleSample> particle_samples(const dem::RigidBodyStore& s, const dem::SuperquadricBody& shape, int threads) {
  return body_samples(s, ShapeKind::cylinder, 2.0 * shape.radius, 2.0 * shape.half_length, threads);
}

}  // namespace bagnold::homogenization
