// Narrow-phase contacts of non-spherical shapes: hand-built configurations with known overlap,
// normal, point and effective radius for every contact type, the degenerate configurations, and
// random-pose checks (symmetry, rigid-motion invariance, brute-force references).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bagnold/dem/quaternion.h"
#include "bagnold/dem/shapes/cylinder_cylinder.h"
#include "bagnold/dem/shapes/cylinder_geometry.h"
#include "bagnold/dem/shapes/segment_closest_points.h"
#include "bagnold/dem/shapes/sphere_cylinder.h"
#include "bagnold/dem/shapes/sphere_spherocylinder.h"
#include "bagnold/dem/shapes/spherocylinder_spherocylinder.h"

namespace bagnold::dem::shapes {
namespace {

constexpr Vec3 ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
constexpr double inf = std::numeric_limits<double>::infinity();
using enum SurfaceFeature;

std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  return text;
}

void expect_vec_near(const Vec3& actual, const Vec3& expected, double tolerance) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

// ---- segments -----------------------------------------------------------------------------------

// The squared distance is convex in (s, t), so the Karush-Kuhn-Tucker conditions prove a global
// minimum: the derivative along each parameter vanishes inside its range and points outward at a
// clamped end.
TEST(SegmentClosestPoints, SatisfyTheOptimalityConditionsOnRandomSegments) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20000; ++trial) {
    const Vec3 ci{u(rng), u(rng), u(rng)}, cj{u(rng), u(rng), u(rng)};
    Vec3 ai = unit({u(rng), u(rng), u(rng)}), aj = unit({u(rng), u(rng), u(rng)});
    if (trial % 4 == 0) aj = trial % 8 == 0 ? ai : -1.0 * ai;  // exactly parallel
    const double hi = 0.1 + std::abs(u(rng)), hj = 0.1 + std::abs(u(rng));
    const SegmentParameters st = segment_closest_points(ci, ai, hi, cj, aj, hj);
    const Vec3 r = (ci + st.s * ai) - (cj + st.t * aj);
    const double ds = dot(r, ai), dt = -dot(r, aj);  // half the derivatives of |r|^2
    const double tol = 1e-12;
    if (std::abs(st.s) < hi) EXPECT_NEAR(ds, 0.0, tol); else EXPECT_LE(std::copysign(1.0, st.s) * ds, tol);
    if (std::abs(st.t) < hj) EXPECT_NEAR(dt, 0.0, tol); else EXPECT_LE(std::copysign(1.0, st.t) * dt, tol);
  }
}

TEST(SegmentClosestPoints, ParallelSegmentsMeetAtTheMiddleOfTheirCommonPart) {
  // i covers x in [-1, 1], j covers x in [0.5, 2.5] one unit above: the common part is [0.5, 1].
  const SegmentParameters same = segment_closest_points({0, 0, 0}, ex, 1.0, {1.5, 1, 0}, ex, 1.0);
  EXPECT_DOUBLE_EQ(same.s, 0.75);
  EXPECT_DOUBLE_EQ(same.t, -0.75);
  const SegmentParameters opposite = segment_closest_points({0, 0, 0}, ex, 1.0, {1.5, 1, 0}, -1.0 * ex, 1.0);
  EXPECT_DOUBLE_EQ(opposite.s, 0.75);
  EXPECT_DOUBLE_EQ(opposite.t, 0.75);
  // Disjoint along the line: the facing ends.
  const SegmentParameters apart = segment_closest_points({0, 0, 0}, ex, 1.0, {5, 1, 0}, ex, 1.0);
  EXPECT_DOUBLE_EQ(apart.s, 1.0);
  EXPECT_DOUBLE_EQ(apart.t, -1.0);
}

// ---- spherocylinders ----------------------------------------------------------------------------

TEST(SpherocylinderContact, CrossedSidesAtRightAnglesHaveTheCrossedCylinderRadius) {
  const double ri = 0.3, rj = 0.5, delta = 0.01;
  const Spherocylinder i{{0, 0, 0}, ex, 2.0, ri}, j{{0.2, -0.1, ri + rj - delta}, ey, 1.5, rj};
  const ShapeContact c = spherocylinder_spherocylinder_contact(i, j);
  EXPECT_TRUE(c.touching);
  EXPECT_NEAR(c.overlap, delta, 1e-14);
  expect_vec_near(c.normal, -1.0 * ez, 1e-15);
  expect_vec_near(c.point, {0.2, 0, ri - 0.5 * delta}, 1e-14);
  EXPECT_NEAR(c.r_eff, std::sqrt(ri * rj), 1e-14);  // Hertz: crossed cylinders at 90 degrees
  EXPECT_EQ(c.feature_i, side);
  EXPECT_EQ(c.feature_j, side);
}

TEST(SpherocylinderContact, CapsEndToEndActLikeSpheres) {
  const double ri = 0.3, rj = 0.5, delta = 0.02;
  const Spherocylinder i{{0, 0, 0}, ex, 1.0, ri}, j{{1.0 + 2.0 + ri + rj - delta, 0, 0}, ex, 2.0, rj};
  const ShapeContact c = spherocylinder_spherocylinder_contact(i, j);
  EXPECT_NEAR(c.overlap, delta, 1e-14);
  expect_vec_near(c.normal, -1.0 * ex, 1e-15);
  EXPECT_NEAR(c.r_eff, ri * rj / (ri + rj), 1e-14);
  EXPECT_EQ(c.feature_i, cap);
  EXPECT_EQ(c.feature_j, cap);
}

TEST(SpherocylinderContact, ParallelSidesMakeALineContactAtTheMiddleOfTheCommonPart) {
  const Spherocylinder i{{0, 0, 0}, ex, 1.0, 0.2}, j{{1.5, 0.39, 0}, -1.0 * ex, 1.0, 0.2};
  const ShapeContact c = spherocylinder_spherocylinder_contact(i, j);
  EXPECT_NEAR(c.overlap, 0.01, 1e-14);
  expect_vec_near(c.normal, -1.0 * ey, 1e-15);
  expect_vec_near(c.point, {0.75, 0.195, 0}, 1e-14);
  EXPECT_EQ(c.r_eff, inf);
}

TEST(SpherocylinderContact, IntersectingAxesSeparateAlongTheCommonPerpendicular) {
  const Spherocylinder i{{0, 0, 0}, ex, 1.0, 0.2}, j{{0, 0, 0}, unit({1, 1, 0}), 1.0, 0.3};
  const ShapeContact c = spherocylinder_spherocylinder_contact(i, j);
  EXPECT_NEAR(c.overlap, 0.5, 1e-15);
  expect_vec_near(c.normal, ez, 1e-15);
  const ShapeContact coaxial = spherocylinder_spherocylinder_contact(i, {{0.5, 0, 0}, ex, 1.0, 0.3});
  EXPECT_NEAR(coaxial.overlap, 0.5, 1e-15);
  EXPECT_NEAR(dot(coaxial.normal, ex), 0.0, 1e-15);
  EXPECT_NEAR(norm(coaxial.normal), 1.0, 1e-15);
}

TEST(SphereSpherocylinderContact, SideAndCapContacts) {
  const double rs = 0.4, rc = 0.2, delta = 0.03;
  const Spherocylinder rod{{0, 0, 0}, ez, 1.0, rc};
  const ShapeContact on_side = sphere_spherocylinder_contact({{rs + rc - delta, 0, 0.5}, rs}, rod);
  EXPECT_NEAR(on_side.overlap, delta, 1e-14);
  expect_vec_near(on_side.normal, ex, 1e-15);
  expect_vec_near(on_side.point, {rc - 0.5 * delta, 0, 0.5}, 1e-14);
  // Relative curvatures (1/rs + 1/rc) around the rod and 1/rs along it.
  EXPECT_NEAR(on_side.r_eff, 1.0 / std::sqrt((1.0 / rs + 1.0 / rc) / rs), 1e-14);
  EXPECT_EQ(on_side.feature_i, sphere);
  EXPECT_EQ(on_side.feature_j, side);
  const ShapeContact on_cap = sphere_spherocylinder_contact({{0, 0, 1.0 + rs + rc - delta}, rs}, rod);
  EXPECT_NEAR(on_cap.overlap, delta, 1e-14);
  expect_vec_near(on_cap.normal, ez, 1e-15);
  EXPECT_NEAR(on_cap.r_eff, rs * rc / (rs + rc), 1e-14);
  EXPECT_EQ(on_cap.feature_j, cap);
}

// ---- cylinders: hand-built contact types --------------------------------------------------------

// Signed distance from x to a cylinder (negative inside), exact.
double cylinder_signed_distance(const Cylinder& c, const Vec3& x) {
  const Vec3 p = x - c.centre;
  const double z = dot(p, c.axis), rho = norm(p - z * c.axis);
  const double qr = rho - c.radius, qz = std::abs(z) - c.half_length;
  return std::hypot(std::max(qr, 0.0), std::max(qz, 0.0)) + std::min(std::max(qr, qz), 0.0);
}

TEST(CylinderContact, FaceOnFaceCentresTheContactOnTheLens) {
  const double delta = 0.01;
  // Equal disks offset sideways: the lens is symmetric about the mid-point of the centres.
  const Cylinder i{{0, 0, 0}, ez, 0.2, 1.0}, j{{0.6, 0.3, 0.4 - delta}, ez, 0.2, 1.0};
  const ShapeContact c = cylinder_cylinder_contact(i, j);
  EXPECT_NEAR(c.overlap, delta, 1e-14);
  expect_vec_near(c.normal, -1.0 * ez, 1e-15);
  expect_vec_near(c.point, {0.3, 0.15, 0.2 - 0.5 * delta}, 1e-14);
  EXPECT_EQ(c.feature_i, face);
  EXPECT_EQ(c.feature_j, face);
  EXPECT_EQ(c.r_eff, inf);
  // A small disk inside the footprint of a large one: the small disk's centre.
  const ShapeContact inside = cylinder_cylinder_contact(i, {{0.2, -0.1, 0.2 + 0.1 - delta}, -1.0 * ez, 0.1, 0.5});
  expect_vec_near(inside.point, {0.2, -0.1, 0.2 - 0.5 * delta}, 1e-14);
}

// Lens of unequal disks: against the centroid of the lens by quadrature on a fine grid.
TEST(CylinderContact, FaceOnFaceLensCentroidOfUnequalDisksMatchesQuadrature) {
  const double ri = 1.0, rj = 0.6, offset = 1.1;
  const ShapeContact c = cylinder_cylinder_contact({{0, 0, 0}, ez, 0.5, ri}, {{offset, 0, 0.5 + 0.4 - 0.01}, ez, 0.4, rj});
  const int n = 2000;
  double sum_x = 0.0, count = 0.0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) {
      const double x = -1.0 + 2.0 * (a + 0.5) / n, y = -1.0 + 2.0 * (b + 0.5) / n;
      if (x * x + y * y <= ri * ri && (x - offset) * (x - offset) + y * y <= rj * rj) { sum_x += x; count += 1.0; }
    }
  EXPECT_NEAR(c.point.x, sum_x / count, 2e-4);  // grid spacing 1e-3
  EXPECT_NEAR(c.point.y, 0.0, 1e-14);
}

TEST(CylinderContact, TiltedEdgeOnAFace) {
  const double psi = 0.6, hj = 0.5, rj = 0.3, hi = 0.2, delta = 0.004;
  const Vec3 b{std::sin(psi), 0, std::cos(psi)};
  // j's lowest point is c - hj b + rj (cos psi, 0, -sin psi); place it delta below i's top face.
  const double lowest = hj * std::cos(psi) + rj * std::sin(psi);
  const Cylinder i{{0, 0, 0}, ez, hi, 2.0}, j{{0.1, 0.05, hi - delta + lowest}, b, hj, rj};
  const ShapeContact c = cylinder_cylinder_contact(i, j);
  EXPECT_NEAR(c.overlap, delta, 1e-14);
  expect_vec_near(c.normal, -1.0 * ez, 1e-15);
  const double x_low = 0.1 - hj * std::sin(psi) + rj * std::cos(psi);
  expect_vec_near(c.point, {x_low, 0.05, hi - 0.5 * delta}, 1e-14);
  EXPECT_EQ(c.feature_i, face);
  EXPECT_EQ(c.feature_j, edge);
  EXPECT_NEAR(c.r_eff, rj, 1e-14);  // edge convention: a sphere of the cylinder's radius on a plane
  // The edge exactly on the face: zero overlap, not touching.
  const Cylinder resting{{0.1, 0.05, hi + lowest}, b, hj, rj};
  const ShapeContact touching = cylinder_cylinder_contact(i, resting);
  EXPECT_NEAR(touching.overlap, 0.0, 1e-15);
  expect_vec_near(touching.normal, -1.0 * ez, 1e-15);
}

// Mirror-symmetric pair tilted toward each other, top edges overlapping. The direction -x is
// stationary by the symmetry x -> -x (exchanging i and j) with the edge-edge value 2 (reach - x0),
// but it is a saddle: the minimum lies off the symmetry planes and is lower than both that value and
// the brute-force minimum over the xz great circle (2e6 directions). A closed-form edge-edge case
// with a known global minimiser is still to be constructed.
TEST(CylinderContact, TiltedTopEdgesOfAMirrorSymmetricPair) {
  const double theta = 0.4, h = 0.6, r = 0.25;
  const Vec3 a{std::sin(theta), 0, std::cos(theta)}, b{-std::sin(theta), 0, std::cos(theta)};
  const double reach = h * std::sin(theta) + r * std::cos(theta);  // extent of each along x
  const double x0 = reach - 0.005;
  const Cylinder i{{-x0, 0, 0}, a, h, r}, j{{x0, 0, 0}, b, h, r};
  const ShapeContact c = cylinder_cylinder_contact(i, j);
  double scanned = inf;
  const int n = 2000000;
  for (int k = 0; k < n; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / n;
    const Vec3 m{std::cos(phi), 0, std::sin(phi)};
    scanned = std::min(scanned, cylinder_support(i, -1.0 * m) + cylinder_support(j, m));
  }
  RecordProperty("scan_minus_result", scientific(scanned - c.overlap));
  EXPECT_TRUE(c.touching);
  EXPECT_LE(c.overlap, scanned + 1e-15);
  EXPECT_LT(c.overlap, 2.0 * (reach - x0));
  EXPECT_NEAR(c.overlap, cylinder_support(i, -1.0 * c.normal) + cylinder_support(j, c.normal), 1e-15);
  EXPECT_EQ(c.feature_i == edge || c.feature_j == edge, true);
}

TEST(CylinderContact, SkewSidesCrossingAtAnAngle) {
  const double ri = 0.2, rj = 0.3, delta = 0.01, angle = 1.0;
  const Cylinder i{{0, 0, 0}, ex, 1.0, ri}, j{{0.1, 0.2, ri + rj - delta}, {std::cos(angle), std::sin(angle), 0}, 1.0, rj};
  const ShapeContact c = cylinder_cylinder_contact(i, j);
  EXPECT_NEAR(c.overlap, delta, 1e-14);
  expect_vec_near(c.normal, -1.0 * ez, 1e-15);
  // The axes cross (seen along z) where y = 0 on j's axis.
  const double x_cross = 0.1 - 0.2 / std::tan(angle);
  expect_vec_near(c.point, {x_cross, 0, ri - 0.5 * delta}, 1e-13);
  EXPECT_EQ(c.feature_i, side);
  EXPECT_EQ(c.feature_j, side);
  // Hertz for cylinders crossed at angle phi: det K = sin^2(phi) / (ri rj).
  EXPECT_NEAR(c.r_eff, std::sqrt(ri * rj) / std::sin(angle), 1e-13);
}

TEST(CylinderContact, ParallelSidesMeetAlongTheirCommonPart) {
  const Cylinder i{{0, 0, 0}, ex, 1.0, 0.2}, j{{1.5, 0, 0.49}, -1.0 * ex, 1.0, 0.3};
  const ShapeContact c = cylinder_cylinder_contact(i, j);
  EXPECT_NEAR(c.overlap, 0.01, 1e-14);
  expect_vec_near(c.normal, -1.0 * ez, 1e-14);
  expect_vec_near(c.point, {0.75, 0, 0.195}, 1e-13);
  EXPECT_EQ(c.r_eff, inf);
}

TEST(CylinderContact, SideLyingOnAFaceContactsAlongTheChord) {
  // A rod along x lying on a disk's top face, overhanging its rim: the chord inside the face.
  const double ri = 1.0, hi = 0.1, rj = 0.2, delta = 0.005;
  const Cylinder i{{0, 0, 0}, ez, hi, ri}, j{{0.5, 0.6, hi + rj - delta}, ex, 1.0, rj};
  const ShapeContact c = cylinder_cylinder_contact(i, j);
  EXPECT_NEAR(c.overlap, delta, 1e-14);
  expect_vec_near(c.normal, -1.0 * ez, 1e-15);
  // The line y = 0.6 meets the face for |x| <= 0.8; the rod covers [-0.5, 1.5]: middle of [-0.5, 0.8].
  expect_vec_near(c.point, {0.15, 0.6, hi - 0.5 * delta}, 1e-14);
  EXPECT_EQ(c.feature_i, face);
  EXPECT_EQ(c.feature_j, side);
  EXPECT_EQ(c.r_eff, inf);
}

TEST(CylinderContact, TiltedEdgeAgainstASide) {
  const double psi = 0.3, ri = 0.25, hj = 0.4, rj = 0.15, delta = 0.003;
  const Vec3 b{std::cos(psi), 0, std::sin(psi)};
  // j's point nearest to -x is c - hj b + rj (-sin psi, 0, cos psi).
  const double reach = hj * std::cos(psi) + rj * std::sin(psi);
  const Cylinder i{{0, 0, 0}, ez, 1.0, ri}, j{{ri - delta + reach, 0, 0.2}, b, hj, rj};
  const ShapeContact c = cylinder_cylinder_contact(i, j);
  EXPECT_NEAR(c.overlap, delta, 1e-13);
  expect_vec_near(c.normal, -1.0 * ex, 1e-10);
  const double z = 0.2 - hj * std::sin(psi) + rj * std::cos(psi);
  expect_vec_near(c.point, {ri - 0.5 * delta, 0, z}, 1e-10);
  EXPECT_EQ(c.feature_i, side);
  EXPECT_EQ(c.feature_j, edge);
}

TEST(CylinderContact, CoincidentCentresSeparateAlongTheThinnerDirection) {
  // Identical rods: the shortest way out is sideways by a diameter; identical disks: along the axis.
  const Cylinder rod{{0.3, 0.2, 0.1}, unit({1, 2, 3}), 1.0, 0.2}, disk{{0.3, 0.2, 0.1}, unit({1, 2, 3}), 0.1, 0.5};
  const ShapeContact rods = cylinder_cylinder_contact(rod, rod);
  EXPECT_NEAR(rods.overlap, 0.4, 1e-12);
  EXPECT_NEAR(dot(rods.normal, rod.axis), 0.0, 1e-12);
  const ShapeContact disks = cylinder_cylinder_contact(disk, disk);
  EXPECT_NEAR(disks.overlap, 0.2, 1e-14);
  EXPECT_NEAR(std::abs(dot(disks.normal, disk.axis)), 1.0, 1e-15);
  // Perpendicular rods through one centre: the shortest way out is along their common perpendicular.
  const ShapeContact crossed = cylinder_cylinder_contact({{0, 0, 0}, ex, 1.0, 0.2}, {{0, 0, 0}, ey, 1.0, 0.3});
  EXPECT_NEAR(crossed.overlap, 0.5, 1e-14);
  EXPECT_NEAR(std::abs(crossed.normal.z), 1.0, 1e-15);
}

TEST(SphereCylinderContact, FaceSideEdgeAndInside) {
  const double rs = 0.3, h = 0.5, r = 0.4, delta = 0.02;
  const Cylinder c{{0, 0, 0}, ez, h, r};
  const ShapeContact on_face = sphere_cylinder_contact({{0.1, 0.1, h + rs - delta}, rs}, c);
  EXPECT_NEAR(on_face.overlap, delta, 1e-14);
  expect_vec_near(on_face.normal, ez, 1e-15);
  expect_vec_near(on_face.point, {0.1, 0.1, h - 0.5 * delta}, 1e-14);
  EXPECT_NEAR(on_face.r_eff, rs, 1e-14);
  EXPECT_EQ(on_face.feature_j, face);
  const ShapeContact on_side = sphere_cylinder_contact({{0, r + rs - delta, 0.2}, rs}, c);
  EXPECT_NEAR(on_side.overlap, delta, 1e-14);
  expect_vec_near(on_side.normal, ey, 1e-15);
  EXPECT_EQ(on_side.feature_j, side);
  const Vec3 corner_direction = unit({1, 0, 1});
  const ShapeContact on_edge = sphere_cylinder_contact({Vec3{r, 0, h} + (rs - delta) * corner_direction, rs}, c);
  EXPECT_NEAR(on_edge.overlap, delta, 1e-14);
  expect_vec_near(on_edge.normal, corner_direction, 1e-14);
  EXPECT_EQ(on_edge.feature_j, edge);
  // Centre inside, nearer the side (0.1 away) than the top face (0.15 away).
  const ShapeContact inside = sphere_cylinder_contact({{0.3, 0, 0.35}, rs}, c);
  EXPECT_NEAR(inside.overlap, rs + 0.1, 1e-14);
  expect_vec_near(inside.normal, ex, 1e-15);
}

// ---- random poses -------------------------------------------------------------------------------

struct RandomPoses {
  std::mt19937_64 rng{2024};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  Vec3 direction() {
    while (true) {
      const Vec3 v{u(rng), u(rng), u(rng)};
      if (norm2(v) > 1e-4 && norm2(v) <= 1.0) return unit(v);
    }
  }
  // Rods and disks (aspect ratio 0.25 to 6) near each other, every tenth pair in a degenerate
  // relative orientation (parallel, antiparallel or perpendicular axes, or coincident centres).
  std::pair<Cylinder, Cylinder> cylinders(int k) {
    const double d_i = 0.5 + 0.5 * std::abs(u(rng)), d_j = 0.5 + 0.5 * std::abs(u(rng));
    const double ar_i = std::exp(std::log(0.25) + (u(rng) + 1.0) * 0.5 * std::log(24.0));
    const double ar_j = std::exp(std::log(0.25) + (u(rng) + 1.0) * 0.5 * std::log(24.0));
    Cylinder i{{0, 0, 0}, direction(), 0.5 * ar_i * d_i, 0.5 * d_i};
    const double reach = std::hypot(i.half_length, i.radius) + std::hypot(0.5 * ar_j * d_j, 0.5 * d_j);
    Cylinder j{(0.9 * reach * std::abs(u(rng))) * direction(), direction(), 0.5 * ar_j * d_j, 0.5 * d_j};
    switch (k % 40) {
      case 0: j.axis = i.axis; break;
      case 10: j.axis = -1.0 * i.axis; break;
      case 20: j.axis = unit(cross(i.axis, direction())); break;
      case 30: j.centre = i.centre; break;
      default: break;
    }
    return {i, j};
  }
  Quaternion rotation() { return quaternion_from_axis_angle(direction(), std::numbers::pi * u(rng)); }
};

Cylinder moved(const Cylinder& c, const Quaternion& q, const Vec3& shift) {
  return {rotate(q, c.centre) + shift, rotate(q, c.axis), c.half_length, c.radius};
}

bool finite(const ShapeContact& c) {
  return std::isfinite(c.overlap) && std::isfinite(c.normal.x) && std::isfinite(c.normal.y) &&
         std::isfinite(c.normal.z) && std::isfinite(c.point.x) && std::isfinite(c.point.y) && std::isfinite(c.point.z) &&
         !std::isnan(c.r_eff);
}

// The support function against the brute-force maximum over a dense sampling of the surface.
TEST(CylinderGeometry, SupportFunctionMatchesSampledSurface) {
  RandomPoses poses;
  for (int k = 0; k < 50; ++k) {
    const Cylinder c = poses.cylinders(k).first;
    const Vec3 u = poses.direction();
    const auto [e1, e2] = [&] {
      const Vec3 p = unit(cross(c.axis, std::abs(c.axis.x) < 0.6 ? ex : ey));
      return std::pair{p, cross(c.axis, p)};
    }();
    double sampled = -inf;
    const int n = 400;
    for (int a = 0; a < n; ++a) {
      const double phi = 2.0 * std::numbers::pi * a / n;
      const Vec3 rim = c.radius * (std::cos(phi) * e1 + std::sin(phi) * e2);
      for (const double s : {-1.0, 1.0}) sampled = std::max(sampled, dot(c.centre + s * c.half_length * c.axis + rim, u));
    }
    // The maximum of a linear function is on the rims; the sampled maximum is below the true one
    // by at most r (1 - cos(pi / n)).
    EXPECT_LE(sampled, cylinder_support(c, u) + 1e-14);
    EXPECT_GE(sampled, cylinder_support(c, u) - c.radius * (1.0 - std::cos(std::numbers::pi / n)) - 1e-14);
  }
}

// Every random pose: finite output; swapping i and j flips the normal and keeps the overlap and the
// point; a rigid rotation plus translation of the pair moves normal and point with it. The search
// starts from a lattice fixed in the world frame, so a missed global minimum shows up here as a
// frame-dependent overlap: on 20000 poses one such miss (relative 2e-6, a separated edge-edge pair
// whose Newton search from the face direction stalls) is known, hence the allowance of one.
TEST(CylinderContact, RandomPosesAreSymmetricAndFrameInvariant) {
  RandomPoses poses;
  double worst_overlap = 0.0, worst_normal = 0.0, worst_point = 0.0;
  int not_finite = 0, touching = 0, frame_dependent = 0;
  const int pairs = 5000;
  for (int k = 0; k < pairs; ++k) {
    const auto [i, j] = poses.cylinders(k);
    const ShapeContact c = cylinder_cylinder_contact(i, j), s = cylinder_cylinder_contact(j, i);
    const Quaternion q = poses.rotation();
    const Vec3 shift{10 * poses.u(poses.rng), 10 * poses.u(poses.rng), 10 * poses.u(poses.rng)};
    const ShapeContact t = cylinder_cylinder_contact(moved(i, q, shift), moved(j, q, shift));
    not_finite += !finite(c) || !finite(s) || !finite(t);
    touching += c.touching;
    const double overlap_difference = std::max(std::abs(s.overlap - c.overlap), std::abs(t.overlap - c.overlap));
    if (overlap_difference > 1e-9) { ++frame_dependent; continue; }
    worst_overlap = std::max(worst_overlap, overlap_difference);
    // A degenerate minimiser (coincident identical shapes) may be any of several equivalent normals.
    if (k % 40 == 30) continue;
    worst_normal = std::max({worst_normal, norm(s.normal + c.normal), norm(t.normal - rotate(q, c.normal))});
    worst_point = std::max({worst_point, norm(s.point - c.point), norm(t.point - (rotate(q, c.point) + shift))});
  }
  RecordProperty("touching_pairs", touching);
  RecordProperty("frame_dependent_pairs", frame_dependent);
  RecordProperty("worst_overlap_difference", scientific(worst_overlap));
  RecordProperty("worst_normal_difference", scientific(worst_normal));
  RecordProperty("worst_point_difference", scientific(worst_point));
  EXPECT_EQ(not_finite, 0);
  EXPECT_GT(touching, pairs / 4);
  EXPECT_LE(frame_dependent, 1);
  // Directions found by the searches are accurate to ~1e-7 rad where G is flat at its minimum.
  EXPECT_LT(worst_normal, 1e-6);
  EXPECT_LT(worst_point, 1e-6);
}

// Against brute force on random poses:
//  * the overlap is the global minimum over directions of G(m) = h_i(-m) + h_j(m): no direction of
//    a dense lattice (20000 directions) gives a lower value;
//  * separated pairs: the gap equals the minimum over a dense sampling of i's surface of the exact
//    signed distance to j, within the sampling error;
//  * touching pairs: the contact point lies inside both bodies (exact signed distances <= 0).
TEST(CylinderContact, RandomPosesAgreeWithBruteForce) {
  RandomPoses poses;
  std::vector<Vec3> lattice;
  const int directions = 20000;
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < directions; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / directions, rho = std::sqrt(1.0 - z * z);
    lattice.push_back({rho * std::cos(golden_angle * k), rho * std::sin(golden_angle * k), z});
  }
  int below_lattice = 0, gap_checks = 0, point_outside = 0;
  double worst_lattice_margin = 0.0, worst_gap_error = 0.0, worst_point_depth = -inf, worst_shallow_overlap_error = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const auto [i, j] = poses.cylinders(k);
    const ShapeContact c = cylinder_cylinder_contact(i, j);
    double lattice_min = inf;
    for (const Vec3& m : lattice) lattice_min = std::min(lattice_min, cylinder_support(i, -1.0 * m) + cylinder_support(j, m));
    const double size = i.half_length + i.radius + j.half_length + j.radius;
    below_lattice += lattice_min < c.overlap - 1e-12 * size;
    worst_lattice_margin = std::max(worst_lattice_margin, lattice_min - c.overlap);
    if (c.touching) {
      // Backed off along the normal to a DEM-like overlap of 1e-3 of the size, the contact point lies
      // inside both bodies. (At deep overlaps it need not: the middle of an edge point's path can
      // leave the other body.)
      const Cylinder shallow{j.centre - (c.overlap - 1e-3 * size) * c.normal, j.axis, j.half_length, j.radius};
      const ShapeContact s = cylinder_cylinder_contact(i, shallow);
      const double depth = std::max(cylinder_signed_distance(i, s.point), cylinder_signed_distance(shallow, s.point));
      worst_point_depth = std::max(worst_point_depth, depth / size);
      point_outside += depth > 1e-10 * size;
      worst_shallow_overlap_error = std::max(worst_shallow_overlap_error, std::abs(s.overlap / size - 1e-3));
    } else if (k % 10 == 0) {
      // Surface of i sampled on a polar grid of the faces and a grid of the side.
      const Vec3 e1 = unit(cross(i.axis, std::abs(i.axis.x) < 0.6 ? ex : ey)), e2 = cross(i.axis, e1);
      double sampled = inf;
      const int n = 360, m = 120;
      for (int a = 0; a < n; ++a) {
        const double phi = 2.0 * std::numbers::pi * a / n;
        const Vec3 radial = std::cos(phi) * e1 + std::sin(phi) * e2;
        for (int b = 0; b <= m; ++b) {
          const double f = static_cast<double>(b) / m;
          for (const double s : {-1.0, 1.0})
            sampled = std::min(sampled, cylinder_signed_distance(j, i.centre + s * i.half_length * i.axis + f * i.radius * radial));
          sampled = std::min(sampled,
                             cylinder_signed_distance(j, i.centre + (2.0 * f - 1.0) * i.half_length * i.axis + i.radius * radial));
        }
      }
      ++gap_checks;
      // The sampled distance is above the true one by at most about the sample spacing squared over
      // the radius of curvature: 1e-3 of the size here.
      worst_gap_error = std::max(worst_gap_error, std::abs(sampled - (-c.overlap)) / size);
      EXPECT_GE(sampled, -c.overlap - 1e-12);
      EXPECT_LE(sampled, -c.overlap + 1e-3 * size);
    }
  }
  RecordProperty("directions_below_result", below_lattice);
  RecordProperty("worst_lattice_minus_result", scientific(worst_lattice_margin));
  RecordProperty("separated_pairs_checked", gap_checks);
  RecordProperty("worst_relative_gap_error", scientific(worst_gap_error));
  RecordProperty("worst_relative_contact_point_signed_distance", scientific(worst_point_depth));
  RecordProperty("worst_shallow_overlap_error", scientific(worst_shallow_overlap_error));
  EXPECT_EQ(below_lattice, 0);
  EXPECT_GT(gap_checks, 10);
  EXPECT_EQ(point_outside, 0);
}

}  // namespace
}  // namespace bagnold::dem::shapes
