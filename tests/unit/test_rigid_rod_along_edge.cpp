// Rods lying along a wall's straight edge (shapes/rod_edge_contacts.h), on a rectangle and on the
// same rectangle as a mesh of two triangles (its free edges).
//  * Rocking: a rod lying on the slot hopper's gate under the orifice edge of the right bottom
//    rectangle (sized-spread seed 2, body tag 18: axis along z, the edge pressing into its side at
//    3% of D along (-0.62, -0.79, 0)), turned about the vertical by -1e-4 and +1e-4 rad. Between
//    the two poses every body point moves by at most 2e-4 R (R the bounding radius, at most
//    3.2 r), 1.1% of the 0.06 r overlap, so each contact's overlap (a least separation, which moves no more than
//    the body's points) changes by at most that, and the tent (a difference of three) by three
//    times that: the summed linear-spring load F = sum overlap n may change by a few per cent of
//    |F| and its torque about the centre T = sum (p - x) x overlap n by a few per cent of |F| h;
//    5% is asserted. One support point flipping from one end to the other changes T by 2 |F| h
//    (edge_contact's one point did on main, for all three rods).
//  * The line contact at a tilt: a rod lying in the sheet's plane beyond the edge, its side against
//    the edge, pitched by alpha in that plane, so that the edge cuts its ends to different depths
//    D(+-h) (closed form below). The rod's depth along the edge is linear in s, D(s), so a
//    linear-spring line contact of stiffness k per length carries k int D ds = k h (D(h) + D(-h)).
//    The edge must hold it by the two end contacts alone, each with its end's depth, normal and
//    rim point, as a plane holds a rod lying on it: their summed load is the line contact's with
//    k = K / h for a contact stiffness K; their moment about the centre is that of the plane's two
//    rim contacts, K h (D(h) - D(-h)), 3 times the line contact's k h^2 (D(h) - D(-h)) / 3 (the
//    line's load is spread over s with second moment h^2 / 3, the ends' at h^2). One support
//    point carries the deeper end alone (main: one contact).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "../support/rectangle_as_mesh.h"
#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/walls/rigid_wall_touches.h"

namespace {

using namespace bagnold::dem;

const RectangleWall right_bottom{{13e-3, 6e-3, 2.75e-3}, {1.5e-3, 0, 0}, {0, 0, 5.5e-3}};

using bagnold::test::rectangle_as_mesh;

struct Load {
  Vec3 force, torque;
  std::vector<shapes::ShapeContact> contacts;
};

template <class Wall, class Shape>
Load load(const Wall& w, const Shape& shape, const Vec3& x, const Quaternion& q) {
  Load l{};
  rigid_touches(w, shape.posed(x, q), shape.bounding_radius(), [&](auto, const shapes::ShapeContact& c) {
    l.force += c.overlap * c.normal;
    l.torque += cross(c.point - x, c.overlap * c.normal);
    l.contacts.push_back(c);
  });
  return l;
}

// Body axis z turned by `angle` about y.
Quaternion about_y(double angle) { return {std::cos(0.5 * angle), 0, std::sin(0.5 * angle), 0}; }

template <class Shape>
void check_rocking(const Shape& rod) {
  const double r = rod.radius, h = rod.half_length;
  const Vec3 u = (1.0 / std::hypot(0.62, 0.79)) * Vec3{-0.62, -0.79, 0};
  const Vec3 x = Vec3{11.5e-3, 6e-3, 3.0e-3} + (r - 0.06 * r) * u;
  const MeshWall mesh = rectangle_as_mesh(right_bottom, rod.bounding_radius());
  const auto check = [&](const char* wall, const Load& a, const Load& b) {
    ASSERT_GT(norm(a.force), 0.05 * r) << Shape::name << " " << wall;
    EXPECT_LT(norm(b.force - a.force), 0.05 * norm(a.force)) << Shape::name << " " << wall;
    EXPECT_LT(norm(b.torque - a.torque), 0.05 * norm(a.force) * h) << Shape::name << " " << wall;
  };
  check("rectangle", load(right_bottom, rod, x, about_y(-1e-4)), load(right_bottom, rod, x, about_y(1e-4)));
  check("mesh", load(mesh, rod, x, about_y(-1e-4)), load(mesh, rod, x, about_y(1e-4)));
}

TEST(RigidRodAlongEdge, LoadContinuousAsTheRodRocks) {
  check_rocking(CylinderBody::from_equivalent_diameter(0.9e-3, 3.0).scaled(1.077));
  check_rocking(SpherocylinderBody::from_equivalent_diameter(0.9e-3, 3.0).scaled(1.077));
  check_rocking(GluedSphereRodBody::from_equivalent_diameter(0.9e-3, 3.0, 4).scaled(1.077));
}

// The sheet x < 0 of the plane y = 0 (normal +y), its edge the z axis; the rod beyond it
// (x > 0), its axis a = (sin alpha, 0, cos alpha) through (r - d, 0, 0): the edge cuts each end
// face (the disk of normal a, whose extent along -x from its centre is r cos alpha) to the depth
//   D(+-h) = r cos alpha - (r - d) -+ h sin alpha,
// along +x (the configuration is symmetric about the plane y = 0, and the disk's delta(theta) falls
// to theta = pi / 2 and rises after it), at the rim point c(+-h) - r (x - sin alpha a) / cos alpha.
// A spherocylinder's end sphere: D(+-h) = d -+ h sin alpha at c(+-h) - r x.
template <class Shape, class Wall>
void check_line_contact(const Shape& rod, const Wall& sheet, const char* wall) {
  const double r = rod.radius, h = rod.half_length, d = 0.03 * r, alpha = 0.01 * r / h;
  const Vec3 ex{1, 0, 0}, a{std::sin(alpha), 0, std::cos(alpha)}, x{r - d, 0, 0};
  const Load l = load(sheet, rod, x, about_y(alpha));
  // The least separation's direction is refined on delta's values, flat to round-off within about
  // 2e-8 rad of its minimum (sqrt of the double's epsilon): the normals and rim points to 1e-7 (of r),
  // the depths, second order in that, to 1e-9 r.
  ASSERT_EQ(l.contacts.size(), 2u) << Shape::name << " " << wall;
  Vec3 torque{};
  double sum = 0.0;
  for (double s : {h, -h}) {
    const Vec3 end = x + s * a;
    const bool disk = std::is_same_v<Shape, CylinderBody>;
    const double depth = disk ? r * std::cos(alpha) - end.x : r - end.x;
    const Vec3 rim = disk ? end - (r / std::cos(alpha)) * (ex - std::sin(alpha) * a) : end - r * ex;
    const auto c = std::find_if(l.contacts.begin(), l.contacts.end(),
                                [&](const shapes::ShapeContact& k) { return std::abs(k.overlap - depth) < 1e-9 * r; });
    ASSERT_NE(c, l.contacts.end()) << Shape::name << " " << wall << " end " << s;
    EXPECT_LT(norm(c->normal - ex), 1e-7) << Shape::name << " " << wall;
    EXPECT_LT(norm(c->point - (rim + 0.5 * depth * ex)), 1e-7 * r) << Shape::name << " " << wall;
    torque += cross(rim + 0.5 * depth * ex - x, depth * ex);
    sum += c->overlap;
  }
  // The line contact's load, (1/h) int D(s) ds along +x: the mean depth is the depth at the centre.
  const double mean = std::is_same_v<Shape, CylinderBody> ? r * std::cos(alpha) - x.x : r - x.x;
  EXPECT_NEAR(sum, 2 * mean, 1e-12 * r);
  EXPECT_LT(norm(l.force - 2 * mean * ex), 1e-7 * r) << Shape::name << " " << wall;
  EXPECT_LT(norm(l.torque - torque), 1e-7 * r * r) << Shape::name << " " << wall;
}

TEST(RigidRodAlongEdge, TiltedRodIsHeldAtBothEndsAsByALineContact) {
  for (const auto& rod : {CylinderBody::from_equivalent_diameter(1e-3, 3.0), CylinderBody::from_equivalent_diameter(1e-3, 6.0)}) {
    const double R = rod.bounding_radius();
    const RectangleWall sheet{{-10 * R, 0, 0}, {10 * R, 0, 0}, {0, 0, 10 * R}};
    check_line_contact(rod, sheet, "rectangle");
    check_line_contact(rod, rectangle_as_mesh(sheet, R), "mesh");
  }
  const auto capsule = SpherocylinderBody::from_equivalent_diameter(1e-3, 3.0);
  const double R = capsule.bounding_radius();
  const RectangleWall sheet{{-10 * R, 0, 0}, {10 * R, 0, 0}, {0, 0, 10 * R}};
  check_line_contact(capsule, sheet, "rectangle");
  check_line_contact(capsule, rectangle_as_mesh(sheet, R), "mesh");
}

}  // namespace
