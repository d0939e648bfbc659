#include "bagnold/homogenization/stress.h"

namespace bagnold::homogenization {

namespace {
dem::Vec3 fluctuation(const dem::ParticleStore& p, const dem::LeesEdwardsBox& box, std::size_t i) {
  dem::Vec3 v = p.velocity[i];
  v.x -= box.mean_velocity_x(p.position[i].y);
  return v;
}
}  // namespace

Tensor3 kinetic_stress(const dem::ParticleStore& p, const dem::LeesEdwardsBox& box) {
  Tensor3 s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const dem::Vec3 v = fluctuation(p, box, i);
    s.add_outer(p.mass[i] * v, v);
  }
  s *= 1.0 / box.volume();
  return s;
}

double granular_temperature(const dem::ParticleStore& p, const dem::LeesEdwardsBox& box) {
  double twice_kinetic = 0.0, total_mass = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    twice_kinetic += p.mass[i] * dem::norm2(fluctuation(p, box, i));
    total_mass += p.mass[i];
  }
  return twice_kinetic / (3.0 * total_mass);
}

Tensor3 collisional_stress(const Tensor3& virial, double volume) {
  Tensor3 s = virial;
  s *= 1.0 / volume;
  return s;
}

}  // namespace bagnold::homogenization
