// The wall loop of rigid bodies of several sizes (RigidWallContacts with RigidBodyStore::scale): a
// body of scale s touches a wall as the shape built at s times the unit's size does.
//  * On a plane: the force and torque on a body of scale s in random poses (pressed in by 0.3% of
//    its size, random velocities and spins, so that the damping sees the effective mass) and its
//    overlap (max_overlap_ratio times its own smallest dimension) equal those of the same pose of
//    the shape built directly at d s, in an unsized store with that shape's own mass and moments.
//  * On a mesh: a mesh wall lists the triangles within its reach only, so a body larger than the
//    reach would miss facets. A body of scale 2 over a flat mesh built with the unit body's
//    bounding radius as its reach is refused, naming the mesh's reach; with the large body's own
//    radius it touches as on the plane. The check allows round-off only (1e-12 relative: the CLI
//    computes the reach and the bodies' bounding radii apart, which then differ in the last bits):
//    a body whose bounding radius is the reach times 1 + 5e-13 is accepted (and touches the mesh),
//    at 1 + 2e-12 it is refused.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <variant>
#include <vector>

#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/random.h"
#include "bagnold/dem/random_orientation.h"
#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/walls/rigid_wall_contacts.h"
#include "bagnold/dem/walls/triangle_mesh.h"

namespace {

using namespace bagnold::dem;
using Law = contact::Frictional<contact::HertzNormal>;

constexpr double d = 1e-3, rho = 2500.0, dt = 1e-7;

// Built once: the damping's restitution inversion is costly.
const Law& law() {
  static const Law l = [] {
    contact::Material material;
    material.young_modulus = 1e8;
    material.restitution = 0.6;
    material.friction = 0.4;
    return std::get<Law>(contact::make_contact_law(contact::NormalModel::hertz, material, 0.0));
  }();
  return l;
}

struct Pose {
  Vec3 x, v, w;
  Quaternion q;
};

// A body of the shape `shape` at scale `scale` (1: unsized) of mass and moments rho V s^3, I s^5.
template <class Shape>
RigidBodyStore one_body(const Shape& shape, double scale, const Pose& p) {
  RigidBodyStore s;
  s.inertia = shape.principal_inertia(rho);
  s.add_body(p.x, p.q, rho * shape.volume() * scale * scale * scale, scale * shape.bounding_radius(), scale);
  s.bodies.velocity[0] = p.v;
  s.set_angular_velocity(0, p.w);
  return s;
}

// Where the direct shape, turned by q, first touches the plane z = 0 from above (bisection on its
// centre's height), less 0.3% of its smallest dimension.
template <class Shape>
double pressed_height(const Shape& direct, const Quaternion& q) {
  const auto touching = [&](double z) {
    bool any = false;
    rigid_touches(PlaneWall{{0, 0, 0}, {0, 0, 1}}, direct.posed({0, 0, z}, q),
                  [&](int, const shapes::ShapeContact& c) { any = any || c.touching; });
    return any;
  };
  double lo = 0.0, hi = 2.0 * direct.bounding_radius();
  for (int k = 0; k < 50; ++k) (touching(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
  return lo - 0.003 * direct.smallest_dimension();
}

template <class Shape>
struct Applied {
  Vec3 force, torque;
  double overlap;  // the deepest, m
};

template <class Shape>
Applied<Shape> apply_walls(const Shape& shape, double scale, const Pose& p, const std::vector<Wall>& walls,
                           double smallest) {
  RigidBodyStore s = one_body(shape, scale, p);
  RigidWallContacts<Shape, Law> loop(walls, shape, law());
  loop.apply(s, dt, 0.0);
  return {s.bodies.force[0], s.bodies.torque[0], loop.loads().max_overlap_ratio * smallest};
}

template <class Shape, class Make>
void check_plane(const Make& make, std::uint64_t seed) {
  const Shape unit = make(d);
  const std::vector<Wall> plane = {Wall{PlaneWall{{0, 0, 0}, {0, 0, 1}}}};
  Random random(seed);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const double scale = 0.5 + 1.5 * random.uniform();
    const Shape direct = make(scale * d);
    Pose p;
    p.q = random_orientation(random);
    p.x = {0, 0, pressed_height(direct, p.q)};
    p.v = 0.01 * Vec3{random.uniform() - 0.5, random.uniform() - 0.5, random.uniform() - 0.5};
    p.w = (0.02 / d) * Vec3{random.uniform() - 0.5, random.uniform() - 0.5, random.uniform() - 0.5};
    const double smallest = direct.smallest_dimension();
    const Applied<Shape> sized = apply_walls(unit, scale, p, plane, smallest);
    const Applied<Shape> built = apply_walls(direct, 1.0, p, plane, smallest);
    const double f = norm(built.force);
    if (f == 0.0) continue;  // parting faster than the spring pushes
    ++compared;
    // Shapes whose dimensions differ in the last bit (scaled here, built from d s there): the
    // force agrees to round-off; a wrong size, cap or inertia moves it by percents.
    EXPECT_LT(norm(sized.force - built.force), 1e-9 * f) << Shape::name << " trial " << trial << " s " << scale;
    EXPECT_LT(norm(sized.torque - built.torque), 1e-9 * std::max(norm(built.torque), f * d)) << Shape::name;
    EXPECT_NEAR(sized.overlap, built.overlap, 1e-9 * built.overlap) << Shape::name << " trial " << trial;
    EXPECT_NEAR(built.overlap, 0.003 * smallest, 1e-3 * smallest) << Shape::name << " trial " << trial;
  }
  EXPECT_GE(compared, 20) << Shape::name;
}

TEST(SizedRigidWallContacts, BodyOnAPlaneIsTheShapeBuiltAtItsSize) {
  check_plane<CylinderBody>([](double e) { return CylinderBody::from_equivalent_diameter(e, 3.0); }, 1);
  check_plane<CylinderBody>([](double e) { return CylinderBody::from_equivalent_diameter(e, 0.4); }, 2);
  check_plane<SpherocylinderBody>([](double e) { return SpherocylinderBody::from_equivalent_diameter(e, 2.5); }, 3);
  check_plane<SuperquadricBody>([](double e) { return SuperquadricBody::from_equivalent_diameter(e, 1.8, 4.0); }, 4);
}

// The square |x|, |y| <= half in the plane z = 0, as two triangles.
TriangleMesh flat_square(double half) {
  return weld({{Vec3{-half, -half, 0}, Vec3{half, -half, 0}, Vec3{half, half, 0}},
               {Vec3{-half, -half, 0}, Vec3{half, half, 0}, Vec3{-half, half, 0}}});
}

TEST(SizedRigidWallContacts, MeshReachMustHoldTheLargestBody) {
  const CylinderBody unit = CylinderBody::from_equivalent_diameter(d, 3.0);
  const double scale = 2.0, large = scale * unit.bounding_radius(), half = 4.0 * large;
  const CylinderBody direct = CylinderBody::from_equivalent_diameter(scale * d, 3.0);
  Pose p;
  p.q = quaternion_from_axis_angle({1, 0, 0}, 0.3);  // tilted: one rim low, the centre 0.6 b up
  p.x = {0.1 * large, -0.2 * large, pressed_height(direct, p.q)};
  const double smallest = direct.smallest_dimension();
  const std::vector<Wall> short_reach = {Wall{MeshWall(flat_square(half), unit.bounding_radius())}};
  try {
    apply_walls(unit, scale, p, short_reach, smallest);
    ADD_FAILURE() << "a mesh whose reach is the unit body's was accepted for a body of scale 2";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reach"), std::string::npos) << e.what();
  }
  const std::vector<Wall> mesh = {Wall{MeshWall(flat_square(half), large)}};
  const std::vector<Wall> plane = {Wall{PlaneWall{{0, 0, 0}, {0, 0, 1}}}};
  const Applied<CylinderBody> on_mesh = apply_walls(unit, scale, p, mesh, smallest);
  const Applied<CylinderBody> on_plane = apply_walls(direct, 1.0, p, plane, smallest);
  ASSERT_GT(norm(on_plane.force), 0.0);
  EXPECT_LT(norm(on_mesh.force - on_plane.force), 1e-9 * norm(on_plane.force));
}

// The reach check at its round-off allowance: the body of scale 2 with its bounding radius set to
// the mesh's reach times `factor`.
bool accepted_at_reach(double factor) {
  const CylinderBody unit = CylinderBody::from_equivalent_diameter(d, 3.0);
  const double scale = 2.0, reach = scale * unit.bounding_radius(), half = 4.0 * reach;
  const CylinderBody direct = CylinderBody::from_equivalent_diameter(scale * d, 3.0);
  const Quaternion q = quaternion_from_axis_angle({1, 0, 0}, 0.3);
  RigidBodyStore s;
  s.inertia = unit.principal_inertia(rho);
  s.add_body({0, 0, pressed_height(direct, q)}, q, rho * unit.volume() * scale * scale * scale, factor * reach, scale);
  RigidWallContacts<CylinderBody, Law> loop({Wall{MeshWall(flat_square(half), reach)}}, unit, law());
  try {
    loop.apply(s, dt, 0.0);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reach"), std::string::npos) << e.what();
    return false;
  }
  EXPECT_GT(norm(s.bodies.force[0]), 0.0) << "pressed into the mesh, the body must touch it";
  return true;
}

TEST(SizedRigidWallContacts, MeshReachCheckAllowsRoundOffOnly) {
  EXPECT_TRUE(accepted_at_reach(1.0));
  EXPECT_TRUE(accepted_at_reach(1.0 + 5e-13)) << "just inside the round-off allowance";
  EXPECT_FALSE(accepted_at_reach(1.0 + 2e-12)) << "just outside it";
}

}  // namespace
