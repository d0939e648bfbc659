#pragma once
// Two-sphere collision set-up shared by the contact-law invariant tests: two spheres in a large
// periodic box (no shear) approach each other; the run ends when they have separated.
#include <cmath>
#include <variant>

#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/sphere_simulation.h"

namespace bagnold::test {

using namespace bagnold::dem;

struct Collision {
  Vec3 v1, v2;        // velocities after the collision
  Vec3 w1, w2;        // angular velocities after the collision
  double contact_time;  // s
  double max_overlap;   // m
};

// Sphere 1 moves with `velocity`, sphere 2 is at rest, both of radius r. They start a hair's breadth
// apart along x, so the contact normal starts as e_x; a y component of `velocity` makes the impact
// oblique. (The normal then turns by about v_t t_c / 2r during the contact; tests keep that small.)
template <class Law>
Collision collide(const Law& law, double r, double density, const Vec3& velocity, double dt) {
  ParticleStore p;
  const double L = 40.0 * r;
  const double gap = 1e-6 * r;
  p.add_sphere({0.5 * L - r - 0.5 * gap, 0.5 * L, 0.5 * L}, r, density);
  p.add_sphere({0.5 * L + r + 0.5 * gap, 0.5 * L, 0.5 * L}, r, density);
  p.velocity[0] = velocity;
  SphereSimulation<Law> sim(std::move(p), LeesEdwardsBox({L, L, L}, 0.0), law, dt, 0.2 * r, 1);
  Collision c{};
  bool touched = false;
  for (long step = 0; step < 100'000'000; ++step) {
    sim.step(true);
    const auto& q = sim.particles();
    const double overlap = 2.0 * r - norm(q.position[1] - q.position[0]);
    if (overlap > 0.0) {
      touched = true;
      c.contact_time += dt;
      c.max_overlap = std::max(c.max_overlap, overlap);
    } else if (touched) {
      break;
    }
  }
  const auto& q = sim.particles();
  c.v1 = q.velocity[0];
  c.v2 = q.velocity[1];
  c.w1 = q.angular_velocity[0];
  c.w2 = q.angular_velocity[1];
  return c;
}

}  // namespace bagnold::test
