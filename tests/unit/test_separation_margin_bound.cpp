// The bound of the separation margins (rigid/separation_margins.h): after any sequence of turns and
// translations, every point of a body lies within |centre displacement| + T of the body as it was,
// T = rho * (sum of the turn chords of body_turn.h), rho the bounding radius: for every shape, with
// steps from small to half a turn, and spins about the axis (which move no point of a body of
// revolution but do move the corners of a blocky superquadric). Bodies of revolution are checked
// by the exact distance from each point to the body as it was; the superquadric by the motion of
// each of its points, the stronger statement its whole-turn chord makes. The bound is also tight
// to within a factor of about two, so the check is not vacuous. And a pair's clearance
// (pair_clearance.h) is never more than the exact distance of the two bodies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "bagnold/dem/random.h"
#include "bagnold/dem/random_orientation.h"
#include "bagnold/dem/rigid/body_turn.h"
#include "bagnold/dem/rigid/pair_clearance.h"
#include "bagnold/dem/shapes/cylinder_cylinder.h"
#include "bagnold/dem/shapes/edge_contact.h"
#include "bagnold/dem/shapes/half_space_contacts.h"

namespace {

using namespace bagnold::dem;

constexpr double d_eq = 1e-3;

Vec3 random_unit(Random& rng) {
  const double z = rng.uniform(-1.0, 1.0), phi = rng.uniform(0.0, 2.0 * std::numbers::pi);
  return {std::sqrt(1.0 - z * z) * std::cos(phi), std::sqrt(1.0 - z * z) * std::sin(phi), z};
}

// Distance from x to the body (0 inside), exact for the bodies of revolution.
double distance_to_segment(const Vec3& x, const Vec3& centre, const Vec3& axis, double half_length) {
  const double s = std::clamp(dot(x - centre, axis), -half_length, half_length);
  return norm(x - (centre + s * axis));
}
double distance_to(const shapes::Spherocylinder& b, const Vec3& x) {
  return std::max(0.0, distance_to_segment(x, b.centre, b.axis, b.half_length) - b.radius);
}
double distance_to(const shapes::Cylinder& b, const Vec3& x) {
  const Vec3 d = x - b.centre;
  const double along = dot(d, b.axis), across = norm(d - along * b.axis);
  return std::hypot(std::max(0.0, std::abs(along) - b.half_length), std::max(0.0, across - b.radius));
}
double distance_to(const shapes::SphereChain& b, const Vec3& x) {
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < b.count; ++k) best = std::min(best, norm(x - b.sphere_centre(k)) - b.radius);
  return std::max(0.0, best);
}

// One step of the random motion: a turn of up to `largest` rad about a random axis (every fifth a
// pure spin about the body axis), and a translation of up to the bounding radius.
struct Pose {
  Vec3 centre;
  Quaternion q;
};
Pose moved(const Pose& p, Random& rng, double largest, double rho, int step) {
  const Vec3 axis = step % 5 == 4 ? body_axis(p.q) : random_unit(rng);
  const Quaternion turn = quaternion_from_axis_angle(axis, rng.uniform(-largest, largest));
  return {p.centre + rng.uniform(0.0, rho) * random_unit(rng), normalized(turn * p.q)};
}

// 40 random paths of 30 steps from random starting orientations at `centre`: check(start, pose,
// T) after each step, T = rho * (sum of the turn chords so far).
template <class Shape, class Check>
void for_each_moved_pose(const Shape& shape, Random& rng, double largest, const Vec3& centre, Check&& check) {
  const double rho = shape.bounding_radius();
  for (int path = 0; path < 40; ++path) {
    const Pose start{centre, random_orientation(rng)};
    Pose p = start;
    double turned = 0.0;
    for (int step = 0; step < 30; ++step) {
      const Pose next = moved(p, rng, largest, rho, step);
      turned += rho * turn_chord(shape, p.q, next.q);
      p = next;
      check(start, p, turned);
    }
  }
}

// Every support point of the body now, moved back by the centre's displacement, lies within T of
// the body at the start (to round-off); returns the largest distance / T seen.
template <class Shape>
double worst_ratio_of_revolution(const Shape& shape, std::uint64_t seed, double largest) {
  Random rng(seed);
  const double rho = shape.bounding_radius();
  double worst = 0.0;
  for_each_moved_pose(shape, rng, largest, {1e-3, -2e-3, 4e-3}, [&](const Pose& start, const Pose& p, double turned) {
    const auto body0 = shape.posed(start.centre, start.q), body = shape.posed(p.centre, p.q);
    for (int k = 0; k < 50; ++k) {
      const Vec3 x = shapes::support(body, random_unit(rng)).point - (p.centre - start.centre);
      const double d = distance_to(body0, x);
      EXPECT_LE(d, turned + 1e-12 * rho);
      if (turned > 0.0) worst = std::max(worst, d / turned);
    }
  });
  return worst;
}

TEST(SeparationMarginBound, NoPointOfABodyOfRevolutionMovesFartherThanTheBound) {
  for (double largest : {0.01, 0.3, 0.5 * std::numbers::pi}) {
    const std::string at = " (turns up to " + std::to_string(largest) + " rad)";
    const double sc = worst_ratio_of_revolution(SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0), 1, largest);
    const double rod = worst_ratio_of_revolution(CylinderBody::from_equivalent_diameter(d_eq, 2.0), 2, largest);
    const double disk = worst_ratio_of_revolution(CylinderBody::from_equivalent_diameter(d_eq, 0.5), 3, largest);
    const double glued = worst_ratio_of_revolution(GluedSphereRodBody::from_equivalent_diameter(d_eq, 3.0, 4), 4, largest);
    // Tight on the first step of a path, where the turn is all there is.
    EXPECT_GT(sc, 0.5) << "spherocylinder" << at;
    EXPECT_GT(rod, 0.5) << "cylinder" << at;
    EXPECT_GT(disk, 0.5) << "disk" << at;
    EXPECT_GT(glued, 0.5) << "glued rod" << at;
  }
}

// A superquadric point r (body frame) is at c + R r: each point's own motion, less the centre's,
// is within T.
TEST(SeparationMarginBound, NoPointOfASuperquadricMovesFartherThanTheBound) {
  for (double n : {2.0, 4.0, 10.0})
    for (double largest : {0.01, 0.3, 0.5 * std::numbers::pi}) {
      const auto shape = SuperquadricBody::from_equivalent_diameter(d_eq, n == 4.0 ? 0.5 : 2.0, n);
      const std::string what = "n " + std::to_string(n) + ", turns up to " + std::to_string(largest) + " rad";
      const double rho = shape.bounding_radius();
      Random rng(std::uint64_t(10 * n + largest));
      double worst = 0.0;
      for_each_moved_pose(shape, rng, largest, {0, 0, 0}, [&](const Pose& start, const Pose& p, double turned) {
        for (int k = 0; k < 50; ++k) {
          const Vec3 r = shapes::superquadric_support_point(shape.half_axes(), n, random_unit(rng));
          const double d = norm(rotate(p.q, r) - rotate(start.q, r));
          EXPECT_LE(d, turned + 1e-12 * rho) << what;
          if (turned > 0.0) worst = std::max(worst, d / turned);
        }
      });
      EXPECT_GT(worst, 0.5) << what << ": the bound is tight";
    }
}

// The clearance a pair is skipped on is at most its distance: spherocylinders and glued rods
// against the exact distance of their segments and spheres, cylinders against the global search
// (apart pairs: minus the distance), superquadrics against the nearest of 400 x 400 surface points
// (above the distance), each with the state its narrow phase leaves (and a superquadric pair
// with no midway point yet, on its bounding boxes alone). The glued rods' clearance is their
// exact gap.
TEST(SeparationMarginBound, ClearanceIsAtMostTheDistance) {
  Random rng(21);
  const auto sc = SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0);
  const auto rod = CylinderBody::from_equivalent_diameter(d_eq, 2.0);
  const auto glued = GluedSphereRodBody::from_equivalent_diameter(d_eq, 3.0, 4);
  const auto blocky = SuperquadricBody::from_equivalent_diameter(d_eq, 2.0, 4.0);
  int apart = 0, positive = 0, boxes_positive = 0;
  for (int k = 0; k < 2000; ++k) {
    const Quaternion qi = random_orientation(rng), qj = random_orientation(rng);
    const Vec3 ci{0, 0, 0}, cj = (2.0 * rng.uniform(0.5, 1.5) * d_eq) * random_unit(rng);
    {
      const auto i = sc.posed(ci, qi), j = sc.posed(cj, qj);
      const shapes::ShapeContact exact = SpherocylinderBody::contact(i, j, nullptr);
      if (!exact.touching) EXPECT_LE(pair_clearance(sc, sc, i, j, nullptr), -exact.overlap + 1e-15 * d_eq);
    }
    {
      const auto i = glued.posed(ci, qi), j = glued.posed(cj, qj);
      double nearest = std::numeric_limits<double>::infinity();
      for (int a = 0; a < i.count; ++a)
        for (int b = 0; b < j.count; ++b)
          nearest = std::min(nearest, norm(i.sphere_centre(a) - j.sphere_centre(b)) - 2.0 * glued.radius);
      EXPECT_NEAR(pair_clearance(glued, glued, i, j, nullptr), nearest, 1e-15 * d_eq) << "the nearest spheres' gap";
    }
    {
      const auto i = rod.posed(ci, qi), j = rod.posed(cj, qj);
      double state[shapes::cylinder_tracking_state_size] = {};
      const shapes::ShapeContact tracked = CylinderBody::contact(i, j, state);
      const shapes::ShapeContact global = shapes::cylinder_cylinder_contact(i, j);
      if (!tracked.touching && !global.touching) {
        ++apart;
        const double g = pair_clearance(rod, rod, i, j, state);
        positive += g > 0.0;
        EXPECT_LE(g, -global.overlap + 1e-12 * d_eq) << "pose " << k;
      }
    }
    if (k % 10 == 0) {
      const auto i = blocky.posed(ci, qi), j = blocky.posed(cj, qj);
      double state[shapes::superquadric_state_size] = {};
      const double boxes = pair_clearance(blocky, blocky, i, j, state);  // no midway point yet: the boxes' bound
      const shapes::ShapeContact c = shapes::superquadric_midway_contact(i, j, state);
      if (c.touching || !c.converged) continue;
      const double g = pair_clearance(blocky, blocky, i, j, state);
      double nearest = std::numeric_limits<double>::infinity();
      Vec3 on_j[400];
      for (Vec3& y : on_j) y = shapes::support(j, random_unit(rng)).point;
      for (int a = 0; a < 400; ++a) {
        const Vec3 x = shapes::support(i, random_unit(rng)).point;
        for (const Vec3& y : on_j) nearest = std::min(nearest, norm(x - y));
      }
      EXPECT_LE(g, nearest) << "superquadric pose " << k;
      EXPECT_LE(boxes, nearest) << "superquadric pose " << k << ", bounding boxes";
      boxes_positive += boxes > 0.0;
      EXPECT_GT(g, 0.0) << "superquadric pose " << k << ": an apart midway point gives a separating plane";
    }
  }
  EXPECT_GT(apart, 500);
  EXPECT_GT(positive, apart / 2) << "the cylinders' clearances prove little";
  EXPECT_GT(boxes_positive, 20) << "the boxes' clearances prove little";
}

}  // namespace
