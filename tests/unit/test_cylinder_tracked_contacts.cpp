// The tracked cylinder narrow phase (track_cylinder_contact) on hand-built contacts: each kind of
// local minimum its certified search closes in closed form (a face normal, the common perpendicular
// of skew axes, a side circle, the smooth edge-edge interior) against the hand-computed geometry,
// the degenerate poses that certify nothing (parallel and perpendicular axes, coincident centres, an
// edge exactly on a face) against the same, and the intersection test against the global search.
#include <gtest/gtest.h>

#include <cmath>

#include "bagnold/dem/quaternion.h"
#include "bagnold/dem/random.h"
#include "bagnold/dem/shapes/cylinder_cylinder.h"
#include "bagnold/dem/shapes/cylinder_geometry.h"

namespace bagnold::dem::shapes {
namespace {

constexpr Vec3 ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
using enum SurfaceFeature;

void expect_vec_near(const Vec3& actual, const Vec3& expected, double tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

struct Tracked {
  ShapeContact contact;
  CylinderStratum stratum;  // where the search left the stored direction
};

// Tracking started (global search) with j displaced by `back`, then the pose itself: the second call
// is the warm, certified path a simulation takes on every step of a contact.
Tracked tracked(const Cylinder& i, const Cylinder& j, const Vec3& back) {
  double state[cylinder_tracking_state_size] = {};
  Cylinder before = j;
  before.centre += back;
  track_cylinder_contact(i, before, state);
  const ShapeContact c = track_cylinder_contact(i, j, state);
  return {c, CylinderStratum(int(state[3]))};
}

TEST(TrackedCylinderContact, EdgeOnAFaceIsCertifiedAtTheFaceNormal) {
  const double psi = 0.6, hj = 0.5, rj = 0.3, hi = 0.2, delta = 0.004;
  const Vec3 b{std::sin(psi), 0, std::cos(psi)};
  // j's lowest point is c - hj b + rj (cos psi, 0, -sin psi); place it delta below i's top face.
  const double lowest = hj * std::cos(psi) + rj * std::sin(psi);
  const Cylinder i{{0, 0, 0}, ez, hi, 2.0}, j{{0.1, 0.05, hi - delta + lowest}, b, hj, rj};
  const Tracked t = tracked(i, j, 1e-4 * ez);
  EXPECT_EQ(t.stratum, CylinderStratum::point);
  EXPECT_NEAR(t.contact.overlap, delta, 1e-14);
  expect_vec_near(t.contact.normal, -1.0 * ez, 1e-15);
  expect_vec_near(t.contact.point, {0.1 - hj * std::sin(psi) + rj * std::cos(psi), 0.05, hi - 0.5 * delta}, 1e-14);
  EXPECT_EQ(t.contact.feature_i, face);
  EXPECT_EQ(t.contact.feature_j, edge);
}

TEST(TrackedCylinderContact, SkewSidesAreCertifiedAtTheCommonPerpendicular) {
  const double ri = 0.2, rj = 0.3, delta = 0.01, angle = 1.0;
  const Cylinder i{{0, 0, 0}, ex, 1.0, ri}, j{{0.1, 0.2, ri + rj - delta}, {std::cos(angle), std::sin(angle), 0}, 1.0, rj};
  const Tracked t = tracked(i, j, 1e-4 * ez);
  EXPECT_EQ(t.stratum, CylinderStratum::point);
  EXPECT_NEAR(t.contact.overlap, delta, 1e-14);
  expect_vec_near(t.contact.normal, -1.0 * ez, 1e-15);
  expect_vec_near(t.contact.point, {0.1 - 0.2 / std::tan(angle), 0, ri - 0.5 * delta}, 1e-13);
  EXPECT_NEAR(t.contact.r_eff, std::sqrt(ri * rj) / std::sin(angle), 1e-13);
}

TEST(TrackedCylinderContact, EdgeAgainstASideIsCertifiedOnTheSideCircle) {
  const double psi = 0.3, ri = 0.25, hj = 0.4, rj = 0.15, delta = 0.003;
  const Vec3 b{std::cos(psi), 0, std::sin(psi)};
  // j's point nearest to -x is c - hj b + rj (-sin psi, 0, cos psi).
  const double reach = hj * std::cos(psi) + rj * std::sin(psi);
  const Cylinder i{{0, 0, 0}, ez, 1.0, ri}, j{{ri - delta + reach, 0, 0.2}, b, hj, rj};
  const Tracked t = tracked(i, j, 1e-4 * ex);
  EXPECT_EQ(t.stratum, CylinderStratum::side_circle_i);
  EXPECT_NEAR(t.contact.overlap, delta, 1e-13);
  expect_vec_near(t.contact.normal, -1.0 * ex, 1e-10);
  expect_vec_near(t.contact.point, {ri - 0.5 * delta, 0, 0.2 - hj * std::sin(psi) + rj * std::cos(psi)}, 1e-10);
  EXPECT_EQ(t.contact.feature_i, side);
  EXPECT_EQ(t.contact.feature_j, edge);
}

// Random rods and disks (aspect ratio 0.25 to 6) with centres up to two sizes apart.
struct RandomPoses {
  Random rng{3};
  Vec3 direction() {
    while (true) {
      const Vec3 v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
      if (norm2(v) > 1e-4 && norm2(v) <= 1.0) return unit(v);
    }
  }
  Cylinder cylinder(const Vec3& centre) {
    const double ar = std::exp(std::log(0.25) + rng.uniform() * std::log(24.0)), d = std::cbrt(2.0 / (3.0 * ar));
    return Cylinder{centre, direction(), 0.5 * ar * d, 0.5 * d};
  }
};

// Edge-edge (the minimum of two rims, a circle against a circle) has no closed form; the certified
// interior minimum is checked against the global search on the first 20 edge-edge contacts of random poses
// and against G nearby (no direction 1e-4 rad away is lower).
TEST(TrackedCylinderContact, EdgeAgainstEdgeIsCertifiedInTheSmoothInterior) {
  RandomPoses poses;
  int found = 0;
  for (int k = 0; k < 2000 && found < 20; ++k) {
    // A random pose, then j moved along the normal to an overlap of about 0.005.
    const Cylinder i = poses.cylinder({0, 0, 0});
    Cylinder j = poses.cylinder(poses.direction());
    const ShapeContact first = cylinder_cylinder_contact(i, j);
    j.centre += (0.005 - first.overlap) * first.normal;
    const ShapeContact global = cylinder_cylinder_contact(i, j);
    if (!(global.overlap > 1e-3 && global.overlap < 1e-2 && global.feature_i == edge && global.feature_j == edge)) continue;
    ++found;
    const Tracked t = tracked(i, j, -1e-5 * global.normal);
    EXPECT_EQ(t.stratum, CylinderStratum::interior);
    EXPECT_NEAR(t.contact.overlap, global.overlap, 1e-14);
    expect_vec_near(t.contact.normal, global.normal, 1e-8);
    const auto depth = [&](const Vec3& m) { return cylinder_support(i, -1.0 * m) + cylinder_support(j, m); };
    EXPECT_NEAR(t.contact.overlap, depth(t.contact.normal), 1e-15);
    for (const Vec3& e : {ex, ey, ez, -1.0 * ex, -1.0 * ey, -1.0 * ez})
      EXPECT_GE(depth(unit(t.contact.normal + 1e-4 * e)), t.contact.overlap - 1e-15);
    EXPECT_EQ(t.contact.feature_i, edge);
    EXPECT_EQ(t.contact.feature_j, edge);
  }
  EXPECT_EQ(found, 20);
}

// Parallel axes: the face normals of both bodies coincide and both side circles too; nothing is
// certified and the slower searches give the exact answers.
TEST(TrackedCylinderContact, ParallelAxesFallBackToTheExactAnswers) {
  const Tracked sides = tracked({{0, 0, 0}, ex, 1.0, 0.2}, {{1.5, 0, 0.49}, -1.0 * ex, 1.0, 0.3}, 1e-4 * ez);
  EXPECT_NEAR(sides.contact.overlap, 0.01, 1e-14);
  expect_vec_near(sides.contact.normal, -1.0 * ez, 1e-14);
  expect_vec_near(sides.contact.point, {0.75, 0, 0.195}, 1e-13);
  const double delta = 0.01;
  const Tracked faces = tracked({{0, 0, 0}, ez, 0.2, 1.0}, {{0.6, 0.3, 0.4 - delta}, ez, 0.2, 1.0}, 1e-4 * ez);
  EXPECT_NEAR(faces.contact.overlap, delta, 1e-14);
  expect_vec_near(faces.contact.normal, -1.0 * ez, 1e-15);
  expect_vec_near(faces.contact.point, {0.3, 0.15, 0.2 - 0.5 * delta}, 1e-14);
  EXPECT_EQ(faces.contact.feature_i, face);
  EXPECT_EQ(faces.contact.feature_j, face);
}

// Perpendicular axes: a rod lying on a disk's face, overhanging its rim (side on face).
TEST(TrackedCylinderContact, PerpendicularAxesFallBackToTheExactAnswers) {
  const double ri = 1.0, hi = 0.1, rj = 0.2, delta = 0.005;
  const Tracked t = tracked({{0, 0, 0}, ez, hi, ri}, {{0.5, 0.6, hi + rj - delta}, ex, 1.0, rj}, 1e-4 * ez);
  EXPECT_NEAR(t.contact.overlap, delta, 1e-14);
  expect_vec_near(t.contact.normal, -1.0 * ez, 1e-15);
  expect_vec_near(t.contact.point, {0.15, 0.6, hi - 0.5 * delta}, 1e-14);
  EXPECT_EQ(t.contact.feature_i, face);
  EXPECT_EQ(t.contact.feature_j, side);
}

TEST(TrackedCylinderContact, CoincidentCentres) {
  // Perpendicular rods through one centre: out along their common perpendicular, by r_i + r_j.
  const Tracked crossed = tracked({{0, 0, 0}, ex, 1.0, 0.2}, {{0, 0, 0}, ey, 1.0, 0.3}, 1e-4 * ez);
  EXPECT_NEAR(crossed.contact.overlap, 0.5, 1e-14);
  EXPECT_NEAR(std::abs(crossed.contact.normal.z), 1.0, 1e-15);
  // Identical disks: along the axis, by the thickness.
  const Cylinder disk{{0.3, 0.2, 0.1}, unit({1, 2, 3}), 0.1, 0.5};
  const Tracked disks = tracked(disk, disk, 1e-4 * disk.axis);
  EXPECT_NEAR(disks.contact.overlap, 0.2, 1e-14);
  EXPECT_NEAR(std::abs(dot(disks.contact.normal, disk.axis)), 1.0, 1e-15);
}

// An edge exactly on a face, approached from 1e-4 above: zero overlap, not touching, no NaN.
TEST(TrackedCylinderContact, EdgeExactlyOnAFace) {
  const double psi = 0.6, hj = 0.5, rj = 0.3, hi = 0.2;
  const Vec3 b{std::sin(psi), 0, std::cos(psi)};
  const Cylinder i{{0, 0, 0}, ez, hi, 2.0}, j{{0.1, 0.05, hi + hj * std::cos(psi) + rj * std::sin(psi)}, b, hj, rj};
  const Tracked t = tracked(i, j, 1e-4 * ez);
  EXPECT_FALSE(t.contact.touching);
  EXPECT_NEAR(t.contact.overlap, 0.0, 1e-15);
  expect_vec_near(t.contact.normal, -1.0 * ez, 1e-15);
}

// The intersection test against the sign of the global search's overlap on random poses: both of its quick answers are
// proofs (a common point; a separating axis), so they must agree wherever the overlap is not within
// round-off of zero.
TEST(CylinderIntersection, AgreesWithTheGlobalSearch) {
  RandomPoses poses;
  int intersecting = 0, checked = 0;
  for (int k = 0; k < 4000; ++k) {
    const Cylinder i = poses.cylinder({0, 0, 0}), j = poses.cylinder(poses.rng.uniform(0.0, 2.0) * poses.direction());
    const ShapeContact global = cylinder_cylinder_contact(i, j);
    if (std::abs(global.overlap) < 1e-12) continue;
    ++checked;
    intersecting += global.touching;
    EXPECT_EQ(cylinders_intersect(i, j), global.touching) << "pose " << k << ", overlap " << global.overlap;
  }
  EXPECT_GT(intersecting, checked / 5);
  EXPECT_LT(intersecting, checked - checked / 5);
}

}  // namespace
}  // namespace bagnold::dem::shapes
