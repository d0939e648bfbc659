// Conservation laws of the integrated dynamics: energy for elastic frictionless spheres, linear and
// angular momentum for dissipative frictional ones, and determinism.
#include <gtest/gtest.h>

#include <cmath>

#include "../support/gas.h"
#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/sphere_simulation.h"
#include "bagnold/dem/time_step.h"

namespace {

using namespace bagnold::dem;
using namespace bagnold::dem::contact;

constexpr double d = 1e-3;

Material glass(double e, double mu, double mu_r = 0.0) {
  Material m;
  m.restitution = e;
  m.friction = mu;
  m.rolling_friction = mu_r;
  return m;
}

double time_step(const Material& m, double v) {
  const double mass = m.density * M_PI / 6 * d * d * d;
  return 0.02 * hertz_contact_time(0.5 * mass, 0.25 * d, effective_modulus(m), v);
}

// Kinetic energy plus the Hertz elastic energy (8/15) E* sqrt(R*) delta^(5/2) of every contact.
template <class Law>
double total_energy(const SphereSimulation<Law>& sim, double e_star) {
  const auto& p = sim.particles();
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * p.mass[i] * norm2(p.velocity[i]) + 0.5 * p.inertia[i] * norm2(p.angular_velocity[i]);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double overlap = p.radius[i] + p.radius[j] - norm(sim.box().minimum_image(p.position[i], p.position[j]).dx);
      if (overlap > 0)
        e += 8.0 / 15.0 * e_star * std::sqrt(p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j])) *
             std::pow(overlap, 2.5);
    }
  return e;
}

// Velocity-Verlet is symplectic: for e = 1, mu = 0 the energy error stays bounded (O(dt^2) during
// contacts) instead of drifting. 1e5 steps of a dense elastic gas, about 50 steps per contact.
TEST(Conservation, ElasticFrictionlessGasConservesEnergy) {
  const Material m = glass(1.0, 0.0);
  const double v = 1.0;
  auto gas = bagnold::test::random_gas(200, 0.3, d, v, 3);
  const PresetLaw law = make_contact_law(NormalModel::hertz, m, 0);
  const auto& l = std::get<Frictionless<HertzNormal>>(law);
  SphereSimulation sim(std::move(gas.particles), LeesEdwardsBox(gas.box_lengths, 0.0), l, time_step(m, 2 * v), 0.2 * d, 1);
  const double e0 = total_energy(sim, effective_modulus(m));
  double worst = 0.0;
  for (int block = 0; block < 100; ++block) {
    for (int s = 0; s < 1000; ++s) sim.step();
    worst = std::max(worst, std::abs(total_energy(sim, effective_modulus(m)) / e0 - 1.0));
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(sim.neighbors().builds(), 10u);  // the gas moved: many rebuilds with history hand-over
}

// Pair forces and torques cancel exactly (Newton's third law, lever arms adding up to the centre
// distance), so momentum is conserved to round-off even with friction, damping and rolling resistance.
TEST(Conservation, DissipativeGasConservesLinearMomentum) {
  const Material m = glass(0.7, 0.5, 0.1);
  auto gas = bagnold::test::random_gas(300, 0.3, d, 1.0, 5);
  const auto l = std::get<FrictionalRolling<HertzNormal>>(make_contact_law(NormalModel::hertz, m, 0));
  SphereSimulation sim(std::move(gas.particles), LeesEdwardsBox(gas.box_lengths, 0.0), l, time_step(m, 2.0), 0.2 * d, 2);
  const auto momentum = [&] {
    Vec3 P{};
    double scale = 0.0;
    for (std::size_t i = 0; i < sim.particles().size(); ++i) {
      P += sim.particles().mass[i] * sim.particles().velocity[i];
      scale += sim.particles().mass[i] * norm(sim.particles().velocity[i]);
    }
    return std::pair{P, scale};
  };
  const auto [p0, s0] = momentum();
  for (int s = 0; s < 20000; ++s) sim.step();
  const auto [p1, s1] = momentum();
  EXPECT_LT(norm(p1 - p0), 1e-12 * s0);
  EXPECT_LT(s1, 0.8 * s0);  // and the gas did cool, so contacts happened
}

// Angular momentum about the origin, sum of x cross m v + I omega, for an isolated cluster (no periodic
// crossing). Discrete-time error of velocity-Verlet only: O(dt^2) per collision, not a drift.
TEST(Conservation, IsolatedClusterConservesAngularMomentum) {
  const Material m = glass(0.7, 0.5, 0.1);
  auto gas = bagnold::test::random_gas(100, 0.3, d, 1.0, 7);
  // Put the cluster in the middle of a box four times larger, so no particle reaches a face.
  const Vec3 L = 4.0 * gas.box_lengths;
  for (auto& x : gas.particles.position) x += 1.5 * gas.box_lengths;
  const auto l = std::get<FrictionalRolling<HertzNormal>>(make_contact_law(NormalModel::hertz, m, 0));
  SphereSimulation sim(std::move(gas.particles), LeesEdwardsBox(L, 0.0), l, time_step(m, 2.0), 0.2 * d, 1);
  const auto angular = [&] {
    Vec3 J{};
    double scale = 0.0;
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 c = p.position[i] - 0.5 * L;
      J += cross(c, p.mass[i] * p.velocity[i]) + p.inertia[i] * p.angular_velocity[i];
      scale += norm(c) * p.mass[i] * norm(p.velocity[i]);
    }
    return std::pair{J, scale};
  };
  const auto [j0, s0] = angular();
  for (int s = 0; s < 5000; ++s) sim.step();
  const auto [j1, s1] = angular();
  EXPECT_LT(norm(j1 - j0), 1e-6 * s0);
}

// A dense frictional gas in a sheared box: the determinism tests' system.
SphereSimulation<Frictional<HertzNormal>> sheared_gas(int threads, unsigned seed) {
  const Material m = glass(0.8, 0.5);
  auto gas = bagnold::test::random_gas(400, 0.4, d, 1.0, seed);
  const auto l = std::get<Frictional<HertzNormal>>(make_contact_law(NormalModel::hertz, m, 0));
  return SphereSimulation(std::move(gas.particles), LeesEdwardsBox(gas.box_lengths, 1000.0), l, time_step(m, 2.0),
                          0.2 * d, threads);
}

// The same inputs give bitwise the same trajectory; another thread count only reorders additions.
TEST(Determinism, SameSeedSameResultAndThreadCountWithinRoundOff) {
  const auto run = [&](int threads) {
    auto sim = sheared_gas(threads, 11);
    for (int s = 0; s < 300; ++s) sim.step();
    // Compared by tag: round-off can put two particles near a cell boundary in the other order.
    const ParticleStore& p = sim.particles();
    std::vector<Vec3> by_tag(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) by_tag[p.tag[i]] = p.velocity[i];
    return by_tag;
  };
  const auto a = run(1), b = run(1), c = run(2);
  double diff_same = 0.0, diff_threads = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff_same = std::max(diff_same, norm(a[i] - b[i]));
    diff_threads = std::max(diff_threads, norm(a[i] - c[i]));
    scale = std::max(scale, norm(a[i]));
  }
  EXPECT_EQ(diff_same, 0.0);
  EXPECT_LT(diff_threads, 1e-10 * scale);
}

// Without external forces the second half-kick runs inside the pair loop (SphereSimulation::
// compute_forces_and_kick); with one, after it. Both must be the same arithmetic: a do-nothing external
// force switches to the separate kick, and the trajectories must agree bit for bit, on 1 and 2 threads.
TEST(Determinism, KickInsidePairLoopEqualsSeparateKick) {
  for (int threads : {1, 2}) {
    const auto run = [&](bool external) {
      auto sim = sheared_gas(threads, 5);
      if (external) sim.add_external_force([](ParticleStore&, double) {});
      for (int s = 0; s < 300; ++s) sim.step(s % 50 == 0);
      return sim.particles();
    };
    const ParticleStore fused = run(false), separate = run(true);
    ASSERT_EQ(fused.size(), separate.size());
    for (std::size_t i = 0; i < fused.size(); ++i) {
      ASSERT_EQ(fused.tag[i], separate.tag[i]);
      EXPECT_EQ(fused.position[i].x, separate.position[i].x);
      EXPECT_EQ(fused.velocity[i].x, separate.velocity[i].x);
      EXPECT_EQ(fused.velocity[i].y, separate.velocity[i].y);
      EXPECT_EQ(fused.angular_velocity[i].z, separate.angular_velocity[i].z);
    }
  }
}

// SphereSimulation::advance(n) runs the second half-kick of one step and the first half-kick and
// drift of the next in one pass: the same operations in the same order as n calls of step(), so the
// trajectories must agree bit for bit, neighbour rebuilds inside the fused runs included, on 1 and
// 2 threads. Runs of 1 (no fusion), 2 and 37 steps alternate with observed steps.
TEST(Determinism, AdvanceEqualsSteps) {
  for (int threads : {1, 2}) {
    const auto run = [&](bool fused) {
      auto sim = sheared_gas(threads, 5);
      for (int chunk = 0; chunk < 32; ++chunk) {
        const std::uint64_t n = chunk < 2 ? std::uint64_t(chunk + 1) : 37;
        if (fused)
          sim.advance(n);
        else
          for (std::uint64_t k = 0; k < n; ++k) sim.step();
        sim.step(true);
      }
      return sim;
    };
    const auto fused = run(true), stepped = run(false);
    EXPECT_EQ(fused.steps(), stepped.steps());
    EXPECT_GT(fused.neighbors().builds(), 5u);  // rebuilds happened inside the fused runs
    EXPECT_EQ(fused.neighbors().builds(), stepped.neighbors().builds());
    EXPECT_EQ(fused.box().offset(), stepped.box().offset());
    EXPECT_EQ(fused.box().strain(), stepped.box().strain());
    const ParticleStore &a = fused.particles(), &b = stepped.particles();
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.tag[i], b.tag[i]);
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(a.position[i][c], b.position[i][c]);
        EXPECT_EQ(a.velocity[i][c], b.velocity[i][c]);
        EXPECT_EQ(a.angular_velocity[i][c], b.angular_velocity[i][c]);
        EXPECT_EQ(a.force[i][c], b.force[i][c]);
      }
    }
    EXPECT_EQ(fused.contact_sums().virial.a[0][1], stepped.contact_sums().virial.a[0][1]);
  }
}

}  // namespace
