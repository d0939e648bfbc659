// The warm-started cylinder narrow phase against the global search along random trajectories of
// approaching, touching and separating rods and disks, and its cost per pair against a sphere pair.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "bagnold/dem/quaternion.h"
#include "bagnold/dem/random.h"
#include "bagnold/dem/shapes/cylinder_cylinder.h"
#include "bagnold/dem/shapes/spherocylinder_spherocylinder.h"

namespace bagnold::dem::shapes {
namespace {

Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

struct Trajectory {
  Cylinder i, j;
  Vec3 velocity;        // of j per step
  Vec3 spin_i, spin_j;  // rotation vectors per step
};

Vec3 random_direction(Random& rng) {
  while (true) {
    const Vec3 v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    if (norm2(v) > 1e-4 && norm2(v) <= 1.0) return unit(v);
  }
}

// Rods and disks of aspect ratio 0.25 to 6, j starting a small gap from i and moving through it:
// per step j moves by `approach` (default 2e-4) of the size towards i and both turn by up to `spin`
// (default 2e-3) rad, so within 200
// steps the pair approaches, overlaps by up to ~2% of the size and (for some) turns through
// several contact types.
Trajectory random_trajectory(Random& rng, double gap = 0.01, double approach = 2e-4, double spin = 2e-3) {
  const auto cylinder = [&](const Vec3& centre) {
    const double d = 1.0, ar = std::exp(std::log(0.25) + rng.uniform() * std::log(24.0));
    return Cylinder{centre, random_direction(rng), 0.5 * ar * d * std::cbrt(2.0 / (3.0 * ar)),
                    0.5 * d * std::cbrt(2.0 / (3.0 * ar))};
  };
  Trajectory t{cylinder({0, 0, 0}), cylinder(2.0 * random_direction(rng)), {}, {}, {}};
  const ShapeContact start = cylinder_cylinder_contact(t.i, t.j);
  // Put j at a gap of 1% of the size along the normal, moving towards i.
  const double size = t.i.half_length + t.i.radius + t.j.half_length + t.j.radius;
  t.j.centre += (-start.overlap - gap * size) * start.normal;
  t.velocity = (approach * size) * unit(start.normal + 0.3 * random_direction(rng));
  t.spin_i = spin * rng.uniform() * random_direction(rng);
  t.spin_j = spin * rng.uniform() * random_direction(rng);
  return t;
}

Vec3 turned(const Vec3& axis, const Vec3& spin) {
  return unit(rotate(quaternion_from_axis_angle(unit(spin), norm(spin)), axis));
}

TEST(CylinderContactTracking, WarmStartAgreesWithTheGlobalSearchAlongTrajectories) {
  Random rng(11);
  int steps = 0, touching = 0, separated_by_test = 0, overlap_mismatch = 0, normal_mismatch = 0;
  double worst_overlap = 0.0, worst_normal = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    Trajectory t = random_trajectory(rng);
    const double size = t.i.half_length + t.i.radius + t.j.half_length + t.j.radius;
    double state[cylinder_tracking_state_size] = {};
    for (int step = 0; step < 200; ++step) {
      t.j.centre += t.velocity;
      t.i.axis = turned(t.i.axis, t.spin_i);
      t.j.axis = turned(t.j.axis, t.spin_j);
      const ShapeContact warm = track_cylinder_contact(t.i, t.j, state);
      const ShapeContact cold = cylinder_cylinder_contact(t.i, t.j);
      ++steps;
      EXPECT_EQ(warm.touching, cold.touching);
      if (!cold.touching) {
        separated_by_test += warm.overlap != cold.overlap;
        continue;
      }
      ++touching;
      const double overlap_error = std::abs(warm.overlap - cold.overlap) / size;
      const double normal_error = norm(warm.normal - cold.normal);
      worst_overlap = std::max(worst_overlap, overlap_error);
      worst_normal = std::max(worst_normal, normal_error);
      overlap_mismatch += overlap_error > 1e-10;
      normal_mismatch += normal_error > 1e-6;
    }
  }
  RecordProperty("steps", steps);
  RecordProperty("touching_steps", touching);
  RecordProperty("separated_by_the_axis_test", separated_by_test);
  RecordProperty("worst_relative_overlap_difference", std::to_string(worst_overlap));
  RecordProperty("worst_normal_difference", std::to_string(worst_normal));
  RecordProperty("overlap_mismatches", overlap_mismatch);
  EXPECT_GT(touching, steps / 4);
  EXPECT_EQ(overlap_mismatch, 0);
  EXPECT_EQ(normal_mismatch, 0);
}

// Cost per pair on the poses of trajectories at DEM-like overlaps and motions (start 0.1% of the size
// apart, approach 2e-5 of the size and turn by up to 2e-5 rad per step, so overlaps stay below 0.1%
// of the size),
// against the geometry of a sphere pair as the sphere pair loop computes it (distance, normal,
// overlap) for spheres at the same centres. The times are recorded; the test asserts only that the
// tracked search is much cheaper than the global search.
TEST(NarrowPhaseCost, PerPairAgainstSpheres) {
  Random rng(5);
  std::vector<std::vector<std::pair<Cylinder, Cylinder>>> paths;
  for (int trial = 0; trial < 40; ++trial) {
    Trajectory t = random_trajectory(rng, 1e-3, 2e-5, 2e-5);
    std::vector<std::pair<Cylinder, Cylinder>> path;
    for (int step = 0; step < 100; ++step) {
      t.j.centre += t.velocity;
      t.i.axis = turned(t.i.axis, t.spin_i);
      t.j.axis = turned(t.j.axis, t.spin_j);
      path.push_back({t.i, t.j});
    }
    paths.push_back(path);
  }
  double sink = 0.0;
  const auto nanoseconds_per_pair = [&](int repeats, auto&& pair_cost) {
    const auto start = std::chrono::steady_clock::now();
    std::size_t pairs = 0;
    for (int r = 0; r < repeats; ++r)
      for (const auto& path : paths) pairs += pair_cost(path);
    return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count() / double(pairs);
  };
  const double sphere = nanoseconds_per_pair(200, [&](const auto& path) {
    for (const auto& [i, j] : path) {
      const Vec3 d = i.centre - j.centre;
      const double rsum = i.radius + j.radius, r2 = norm2(d);
      if (r2 < rsum * rsum) {
        const double r = std::sqrt(r2);
        sink += rsum - r + ((1.0 / r) * d).x;
      }
    }
    return path.size();
  });
  const double spherocylinder = nanoseconds_per_pair(20, [&](const auto& path) {
    for (const auto& [i, j] : path)
      sink += spherocylinder_spherocylinder_contact({i.centre, i.axis, i.half_length, i.radius},
                                                    {j.centre, j.axis, j.half_length, j.radius}).overlap;
    return path.size();
  });
  // Each path's tracking state after its first pose, so that the timed calls are the steady
  // tracking of a pair (its one global search, at the first pose, is timed as `global`).
  std::vector<std::array<double, cylinder_tracking_state_size>> started(paths.size());
  for (std::size_t k = 0; k < paths.size(); ++k)
    track_cylinder_contact(paths[k].front().first, paths[k].front().second, started[k].data());
  const double warm = nanoseconds_per_pair(20, [&](const auto& path) {
    std::array<double, cylinder_tracking_state_size> state = started[std::size_t(&path - paths.data())];
    for (std::size_t k = 1; k < path.size(); ++k) sink += track_cylinder_contact(path[k].first, path[k].second, state.data()).overlap;
    return path.size() - 1;
  });
  const double global = nanoseconds_per_pair(1, [&](const auto& path) {
    for (std::size_t k = 0; k < path.size(); k += 10) sink += cylinder_cylinder_contact(path[k].first, path[k].second).overlap;
    return (path.size() + 9) / 10;
  });
  RecordProperty("sphere_ns_per_pair", std::to_string(sphere));
  RecordProperty("spherocylinder_ns_per_pair", std::to_string(spherocylinder));
  RecordProperty("cylinder_tracked_ns_per_pair", std::to_string(warm));
  RecordProperty("cylinder_global_ns_per_pair", std::to_string(global));
  RecordProperty("spherocylinder_over_sphere", std::to_string(spherocylinder / sphere));
  RecordProperty("cylinder_tracked_over_sphere", std::to_string(warm / sphere));
  EXPECT_TRUE(std::isfinite(sink));
  EXPECT_LT(warm, 0.05 * global);
}

}  // namespace
}  // namespace bagnold::dem::shapes
