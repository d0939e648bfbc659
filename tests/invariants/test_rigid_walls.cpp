// Rigid non-spherical bodies on walls against closed forms (walls/rigid_wall_contacts.h):
//  * resting: a rod lying on its side and a disk lying on its face, on a plane and on a mesh facet
//    (a square of two triangles, the body across their shared diagonal), settle from a small tilt
//    and then stay put: the wall carries the weight, N = m g, with no torque on the body, no drift
//    and no rocking (the tilt decays to nothing instead of growing), and the wall's torque about
//    its reference point is r x N (also with that point off to the side);
//    The same inside a horizontal cylinder wall (the rod along its axis on the bottom line, a true
//    cylinder and a rod of glued spheres): the curved wall carries N = m g, no drift, no rocking;
//    and balanced across a horizontal pillar, the outside of a cylinder wall (a cylinder and a
//    spherocylinder touching it mid-length, level), N = m g, no drift, on top of the pillar; and
//    lying along a generator of the convex side (along that pillar, along the top of a cone's
//    outside), held at both ends with no rocking, the same two contacts throughout;
//  * sliding: a multi-contact body (a rod on its side, two rim contacts; a rod of three glued
//    spheres, three) on a slope tilted slowly to theta stays, creeping only by its springs, below
//    tan(theta) = mu, and above it accelerates at g (sin(theta) - mu cos(theta)) without turning;
//    the same for a rod lying along the bottom meridian inside a cone wall whose axis is tilted so
//    that the meridian is the floor's line (its slope then the tilt of gravity, as on the plane);
//  * rebound: a superquadric and a spherocylinder falling onto a plane along their axis (the normal
//    through the centre of mass) leave it at e times their impact speed, with no spin.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "../support/glass.h"
#include "../support/rigid_body_on_walls.h"
#include "bagnold/dem/time_step.h"

namespace {

using namespace bagnold::dem;
using namespace bagnold::dem::contact;
using bagnold::test::RigidBodyOnWalls;
using bagnold::test::RigidStart;

constexpr double pi = std::numbers::pi;
constexpr double d_eq = 1e-3, rho = 2500.0, g = 9.81;
constexpr double L = 40 * d_eq;  // periodic box; the floor sits in its middle
constexpr Vec3 ex{1, 0, 0}, ey{0, 1, 0}, ez{0, 0, 1};
const Vec3 floor_point{0.5 * L, 0.5 * L, 0.5 * L};

// Body axis e_z turned onto ex or ey.
Quaternion axis_along(const Vec3& axis) {
  if (axis.x == 1.0) return quaternion_from_axis_angle(ey, 0.5 * pi);
  return quaternion_from_axis_angle(ex, -0.5 * pi);
}

// The period of the normal oscillation of a body of mass m on `contacts` Hertz contacts of radius r
// sharing its weight: the time unit of the runs (dt = period / 50).
double oscillation_period(double m, double r, double e_star, int contacts) {
  const double load = m * g / contacts;
  const double delta = std::pow(3.0 * load / (4.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  return 2 * pi * std::sqrt(m / (contacts * 2.0 * e_star * std::sqrt(r * delta)));
}

std::vector<Wall> floor_plane() { return {Wall{PlaneWall{floor_point, ey}}}; }

// A horizontal cylinder wall of radius 4 d along x whose bottom line is the floor's line along x.
std::vector<Wall> floor_cylinder() {
  const double radius = 4 * d_eq;
  return {Wall{cylinder_wall(floor_point + Vec3{-10 * d_eq, radius, 0}, ex, radius, 20 * d_eq)}};
}

// A horizontal pillar: the outside of a cylinder wall of radius 4 d along z whose top line runs
// through the floor point (a rod along x lies across it, touching it mid-length).
std::vector<Wall> floor_pillar() {
  const double radius = 4 * d_eq;
  return {Wall{cylinder_wall(floor_point + Vec3{0, -radius, -10 * d_eq}, ez, radius, 20 * d_eq, ConeWall::Side::outside)}};
}

// A horizontal pillar along x: the outside of a cylinder wall of radius 4 d whose top line is the
// floor's line along x (a rod along x lies along a generator).
std::vector<Wall> floor_pillar_along_x() {
  const double radius = 4 * d_eq;
  return {Wall{cylinder_wall(floor_point + Vec3{-10 * d_eq, -radius, 0}, ex, radius, 20 * d_eq, ConeWall::Side::outside)}};
}

// The outside of a cone of half-angle 30 degrees (a hopper's insert) whose axis, tilted down from x
// by that angle, puts its top generator on the floor's line along x (the outer normal there +y),
// the floor point 12 d from the apex along it: apex + l axis + l tan(alpha) e_up = apex + (l /
// cos(alpha)) ex.
std::vector<Wall> floor_cone_outside() {
  const double alpha = pi / 6, along = 12 * d_eq;
  const Vec3 axis{std::cos(alpha), -std::sin(alpha), 0};
  const double a0 = (along - 8 * d_eq) * std::cos(alpha), a1 = (along + 8 * d_eq) * std::cos(alpha);
  return {Wall{ConeWall{floor_point - along * ex, axis, a0, a0 * std::tan(alpha), a1, a1 * std::tan(alpha),
                        ConeWall::Side::outside}}};
}

// A cone wall of half-angle 30 degrees whose axis, tilted up from x by that angle, puts its bottom
// meridian on the floor's line along x (the inner normal there +y), 6 d from the axis under the
// floor point: base + a axis + a tan(alpha) e_down = base + (a / cos(alpha)) ex.
std::vector<Wall> floor_cone() {
  const double alpha = pi / 6, a = 6 * d_eq / std::tan(alpha);
  const Vec3 axis{std::cos(alpha), std::sin(alpha), 0};
  const Vec3 apex = floor_point - (a / std::cos(alpha)) * ex;
  return {Wall{ConeWall{apex, axis, 2 * d_eq, 2 * d_eq * std::tan(alpha), 2 * a, 2 * a * std::tan(alpha)}}};
}

// A square facet of two triangles in the floor's plane, its diagonal through the floor point
// along x + z.
std::vector<Wall> floor_facet(double reach) {
  const double h = 6 * d_eq;
  const Vec3 c = floor_point;
  const std::vector<std::array<Vec3, 3>> soup = {{c + Vec3{-h, 0, -h}, c + Vec3{h, 0, h}, c + Vec3{h, 0, -h}},
                                                 {c + Vec3{-h, 0, -h}, c + Vec3{-h, 0, h}, c + Vec3{h, 0, h}}};
  return {Wall{MeshWall(weld(soup), reach)}};
}

struct Rest {
  double normal_load_over_weight, torque, drift, speed, spin, tilt_start, tilt_end;
  double wall_torque_error;  // |T_wall - r x N| / (m g |r|), r from the wall's reference point
  double height;             // of the centre over the floor point, over `lowest` (1 less the overlap)
  // On a cone wall: the steps of the watch at which the features of the body's contacts changed,
  // and how many contacts it has at the end.
  int contact_set_changes;
  std::size_t contacts;
};

// The features of the body's contacts with `wall` where it is a cone wall (none otherwise).
template <class Shape>
std::vector<int> cone_contact_features(const Shape& shape, const RigidBodyStore& s, const Wall& wall) {
  std::vector<int> features;
  if (const auto* cone = std::get_if<ConeWall>(&wall.shape))
    rigid_touches(*cone, shape.posed(s.bodies.position[0], s.orientation[0]), shape.bounding_radius(),
                  [&](int k, const shapes::ShapeContact&) { features.push_back(k); });
  return features;
}

// The body just above the floor, tilted by 1e-3 rad about z, left to settle for 150 periods and
// watched for 150 more (the drift is over those).
template <class Shape>
Rest settle(const Shape& shape, const Vec3& axis, double lowest, std::vector<Wall> walls, double tilt = 1e-3) {
  Material mat = bagnold::test::glass(0.3, 0.5, rho);
  const auto law = std::get<Frictional<HertzNormal>>(make_contact_law(NormalModel::hertz, mat, 0));
  const double m = rho * shape.volume();
  const double period = oscillation_period(m, shape.radius, effective_modulus(mat), 2);
  const Quaternion q = quaternion_from_axis_angle(ez, tilt) * axis_along(axis);
  // `lowest`: the depth of the flat body's lowest point under its centre; tilted, a rim dips by
  // about tilt times the body's half-extent, which the start clears.
  const Vec3 x0 = floor_point + Vec3{0, lowest + tilt * shape.bounding_radius(), 0};
  RigidBodyOnWalls<Shape, decltype(law)> rig(shape, law, rho, {x0, q, {}}, std::move(walls),
                                             [](double) { return Vec3{0, -g, 0}; }, L, period / 50);
  Vec3 settled;
  std::vector<int> features;
  int changes = 0;
  for (int k = 1; k <= 300 * 50; ++k) {
    rig.sim->step();
    if (k == 150 * 50) settled = rig.state().bodies.position[0];
    if (k < 150 * 50) continue;
    const std::vector<int> now = cone_contact_features(shape, rig.state(), rig.walls->walls()[0]);
    if (k > 150 * 50 && now != features) ++changes;
    features = now;
  }
  const RigidBodyStore& s = rig.state();
  const Vec3 a = body_axis(s.orientation[0]);
  const double tilt_end = axis.x == 1.0 ? std::abs(a.y) : std::hypot(a.x, a.z);  // sin of the tilt
  const Vec3 drift = s.bodies.position[0] - settled;
  // At rest the centre of pressure lies straight below the centre of mass: the wall's torque about
  // its reference point is r x N with N = (0, -m g, 0).
  const Vec3 lever = s.bodies.position[0] - rig.walls->walls()[0].motion.pivot;
  const Vec3 r_cross_n = cross(lever, Vec3{0, -m * g, 0});
  return {rig.walls->loads().force[0].y / (-m * g), norm(s.bodies.torque[0]) / (m * g * shape.radius),
          std::hypot(drift.x, drift.z) / d_eq, norm(s.bodies.velocity[0]), norm(s.bodies.angular_velocity[0]), tilt,
          tilt_end, norm(rig.walls->loads().torque[0] - r_cross_n) / (m * g * norm(lever)),
          (s.bodies.position[0].y - floor_point.y) / lowest, changes, features.size()};
}

// `tilt_left`: the largest tilt left, of tilt_start (of a level start: round-off, 1e-12).
void expect_at_rest(const Rest& r, double tilt_left = 1e-3) {
  ::testing::Test::RecordProperty("tilt_end", std::to_string(r.tilt_end));
  ::testing::Test::RecordProperty("drift_over_d", std::to_string(r.drift));
  EXPECT_NEAR(r.normal_load_over_weight, 1.0, 1e-9);
  EXPECT_LT(r.torque, 1e-9);
  EXPECT_LT(r.wall_torque_error, 1e-9);
  EXPECT_LT(r.drift, 1e-9);
  EXPECT_LT(r.speed, 1e-9);
  EXPECT_LT(r.spin * d_eq, 1e-9);
  EXPECT_LE(r.tilt_end, std::max(tilt_left * r.tilt_start, 1e-12));  // no rocking: the tilt died away
}

TEST(RigidBodyAtRest, RodLyingOnAPlane) {
  const auto rod = CylinderBody::from_equivalent_diameter(d_eq, 3.0);
  expect_at_rest(settle(rod, ex, rod.radius, floor_plane()));
}

// The plane's reference point off to the side (the pivot of a motion at rest).
TEST(RigidBodyAtRest, RodLyingOffCentreLoadsThePlaneWithTorqueRCrossN) {
  const auto rod = CylinderBody::from_equivalent_diameter(d_eq, 3.0);
  const WallMotion at_rest{{}, {}, floor_point + Vec3{5 * d_eq, 0, -3 * d_eq}};
  expect_at_rest(settle(rod, ex, rod.radius, {Wall{PlaneWall{floor_point, ey}, at_rest}}));
}

TEST(RigidBodyAtRest, DiskLyingOnAPlane) {
  const auto disk = CylinderBody::from_equivalent_diameter(d_eq, 0.4);
  expect_at_rest(settle(disk, ey, disk.half_length, floor_plane()));
}

TEST(RigidBodyAtRest, RodLyingOnAMeshFacetAcrossItsDiagonal) {
  const auto rod = CylinderBody::from_equivalent_diameter(d_eq, 3.0);
  expect_at_rest(settle(rod, ex, rod.radius, floor_facet(rod.bounding_radius())));
}

TEST(RigidBodyAtRest, RodLyingInAHorizontalCylinderWall) {
  const auto rod = CylinderBody::from_equivalent_diameter(d_eq, 3.0);
  expect_at_rest(settle(rod, ex, rod.radius, floor_cylinder()));
}

TEST(RigidBodyAtRest, GluedSphereRodLyingInAHorizontalCylinderWall) {
  const auto rod = GluedSphereRodBody::from_equivalent_diameter(d_eq, 3.0, 4);
  expect_at_rest(settle(rod, ex, rod.radius, floor_cylinder()));
}

TEST(RigidBodyAtRest, DiskLyingOnAMeshFacetAcrossItsDiagonal) {
  const auto disk = CylinderBody::from_equivalent_diameter(d_eq, 0.4);
  expect_at_rest(settle(disk, ey, disk.half_length, floor_facet(disk.bounding_radius())));
}

// Balanced across the pillar (walls/rigid_convex_side_touches.h), level: one contact mid-length
// carries the weight. (Tilted, it would rock as a see-saw rolling on the pillar, with nothing but
// the normal dashpot to damp it.)
// On top of the pillar, not fallen through its sheet onto the inside's bottom line (where the
// rims and ends alone would let it go).
void expect_on_top(const Rest& r) {
  expect_at_rest(r, 0.0);
  EXPECT_NEAR(r.height, 1.0, 1e-2);
}

TEST(RigidBodyAtRest, RodBalancedAcrossAHorizontalPillar) {
  const auto rod = CylinderBody::from_equivalent_diameter(d_eq, 3.0);
  expect_on_top(settle(rod, ex, rod.radius, floor_pillar(), 0.0));
}

TEST(RigidBodyAtRest, SpherocylinderBalancedAcrossAHorizontalPillar) {
  const auto rod = SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0);
  expect_on_top(settle(rod, ex, rod.radius, floor_pillar(), 0.0));
}

// Lying along a generator of the convex side (walls/rigid_convex_side_touches.h: a rod down the
// slope of a hopper's insert, along a pillar), pitched by 1e-3 rad in the generator's plane: it
// settles level on both ends, as on a plane, and keeps the same two contacts (not one at an end
// chosen by round-off, whose spring history restarted as it flipped, the body rocking on it).
// A true cylinder and a spherocylinder, each.
void expect_held_at_both_ends(const Rest& r) {
  expect_at_rest(r);
  EXPECT_NEAR(r.height, 1.0, 1e-2);
  EXPECT_EQ(r.contacts, 2u);
  EXPECT_EQ(r.contact_set_changes, 0);
}
void expect_rods_held_at_both_ends(const std::vector<Wall>& walls) {
  const auto rod = CylinderBody::from_equivalent_diameter(d_eq, 3.0);
  expect_held_at_both_ends(settle(rod, ex, rod.radius, walls));
  const auto capsule = SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0);
  expect_held_at_both_ends(settle(capsule, ex, capsule.radius, walls));
}

TEST(RigidBodyAtRest, RodsLyingAlongAHorizontalPillar) { expect_rods_held_at_both_ends(floor_pillar_along_x()); }

TEST(RigidBodyAtRest, RodsLyingAlongAGeneratorOfAConesOutside) { expect_rods_held_at_both_ends(floor_cone_outside()); }

struct Slide {
  double displacement, speed, spin, acceleration;
};

// The body lying along x on the floor; the slope tilted from 0 to theta over 200 periods (slowly
// against the contacts' own dynamics, as in test_sliding_block.cpp), held 200 more.
template <class Shape>
Slide tilt_to(const Shape& shape, double theta, double mu, int contacts, const std::vector<Wall>& floor) {
  Material mat = bagnold::test::glass(0.5, mu, rho);
  const auto law = std::get<Frictional<HertzNormal>>(make_contact_law(NormalModel::hertz, mat, 0));
  const double m = rho * shape.volume();
  const double period = oscillation_period(m, shape.radius, effective_modulus(mat), contacts), dt = period / 50;
  const double ramp = 200 * period;
  const Vec3 x0 = floor_point + Vec3{0, shape.radius, 0};
  RigidBodyOnWalls<Shape, decltype(law)> rig(
      shape, law, rho, {x0, axis_along(ex), {}}, floor,
      [=](double t) { return inclined_gravity(g, theta * std::min(1.0, t / ramp)).acceleration; }, L, dt);
  const int steps = 400 * 50, measure = 300 * 50;
  double v_measure = 0;
  for (int k = 1; k <= steps; ++k) {
    rig.sim->step();
    if (k == measure) v_measure = rig.state().bodies.velocity[0].x;
  }
  const ParticleStore& p = rig.state().bodies;
  return {(p.position[0].x - x0.x) / d_eq, norm(p.velocity[0]), norm(p.angular_velocity[0]),
          (p.velocity[0].x - v_measure) / ((steps - measure) * dt)};
}

template <class Shape>
void expect_sliding_threshold(const Shape& shape, int contacts, const std::vector<Wall>& floor = floor_plane()) {
  const double mu = 0.3;
  const Slide below = tilt_to(shape, std::atan(0.95 * mu), mu, contacts, floor);
  // Below: the springs' stretch, F_t / k_t ~ 1e-6 d here (a body sliding at 5% of mu g cos(theta)
  // covers 0.03 d in the hold), and at rest.
  EXPECT_LT(std::abs(below.displacement), 1e-4);
  EXPECT_LT(below.speed, 1e-8);
  const double theta = std::atan(1.05 * mu);
  const Slide above = tilt_to(shape, theta, mu, contacts, floor);
  const double expected = g * (std::sin(theta) - mu * std::cos(theta));
  ::testing::Test::RecordProperty("acceleration_over_closed_form", std::to_string(above.acceleration / expected));
  EXPECT_NEAR(above.acceleration, expected, 1e-6 * expected);
  EXPECT_LT(above.spin * d_eq, 1e-9 * above.speed);  // sliding, not turning
}

TEST(RigidBodySliding, RodOnItsSideSlidesOnlyAboveTanThetaEqualsMu) {
  expect_sliding_threshold(CylinderBody::from_equivalent_diameter(d_eq, 3.0), 2);
}

TEST(RigidBodySliding, RodOnItsSideSlidesDownAConeWallOnlyAboveTanThetaEqualsMu) {
  expect_sliding_threshold(CylinderBody::from_equivalent_diameter(d_eq, 3.0), 2, floor_cone());
}

TEST(RigidBodySliding, ThreeGluedSpheresSlideOnlyAboveTanThetaEqualsMu) {
  expect_sliding_threshold(GluedSphereRodBody::from_equivalent_diameter(d_eq, 2.0, 3), 3);
}

// The body, axis along the normal, approaches the plane at `speed` without gravity; the rebound
// speed over the impact speed is the law's e (the lever arm is parallel to the normal, so
// m* = m and the one-degree-of-freedom impact the damping was calibrated on is the body's).
// `spin_bound` (of speed / d): the orientation's round-off (1e-16) tilts the normal in the body
// frame by that much; the support point of a smooth body moves by as much times its size, but on
// the flat tip of a superquadric of blockiness n > 2 (zero curvature there) by the round-off to the
// power 1/(n-1), 5e-6 of its size at n = 4, the lever arm of the force: that spin is the shape's.
template <class Shape>
void expect_rebound(const Shape& shape, double lowest, double spin_bound = 1e-12) {
  const double e = 0.8, speed = 0.5;
  const Material mat = bagnold::test::glass(e, 0.0, rho);
  const auto law = std::get<Frictionless<HertzNormal>>(make_contact_law(NormalModel::hertz, mat, 0));
  const double m = rho * shape.volume();
  const double tc = hertz_contact_time(m, shape.radius, effective_modulus(mat), speed);
  const Vec3 x0 = floor_point + Vec3{0, lowest + 1e-6 * d_eq, 0};
  RigidBodyOnWalls<Shape, decltype(law)> rig(shape, law, rho, {x0, axis_along(ey), {0, -speed, 0}}, floor_plane(),
                                             [](double) { return Vec3{}; }, L, tc / 200);
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    rig.sim->step();
    if (rig.walls->loads().contacts > 0) touched = true;
    else if (touched) break;
  }
  ASSERT_TRUE(touched);
  const ParticleStore& p = rig.state().bodies;
  ::testing::Test::RecordProperty("restitution", std::to_string(p.velocity[0].y / speed));
  EXPECT_NEAR(p.velocity[0].y / speed, e, 0.01 * e);  // 200 steps per contact: within 1%, as for spheres
  EXPECT_LT(std::hypot(p.velocity[0].x, p.velocity[0].z), 1e-12 * speed);
  EXPECT_LT(norm(p.angular_velocity[0]) * d_eq, spin_bound * speed);
}

TEST(RigidBodyRebound, EllipsoidAlongItsAxisReboundsAtE) {
  const auto sq = SuperquadricBody::from_equivalent_diameter(d_eq, 1.5, 2.0);
  expect_rebound(sq, sq.half_length);
}

TEST(RigidBodyRebound, BlockySuperquadricAlongItsAxisReboundsAtE) {
  const auto sq = SuperquadricBody::from_equivalent_diameter(d_eq, 1.5, 4.0);
  expect_rebound(sq, sq.half_length, 1e-5);  // measured 1.4e-7
}

TEST(RigidBodyRebound, SpherocylinderOnItsCapReboundsAtE) {
  const auto sc = SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0);
  expect_rebound(sc, sc.bounding_radius());
}

}  // namespace
