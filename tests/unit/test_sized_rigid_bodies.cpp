// Rigid bodies of several sizes (RigidBodyStore::scale): a body of scale s is the shape with every
// length times s, of mass s^3 m and principal moments s^5 I.
//  * Mass properties: a store's body of scale s has the closed-form mass and moments of the scaled
//    cylinder (m = rho pi r^2 L, I_axis = m r^2 / 2, I_across = m (3 r^2 + L^2) / 12), and those
//    each shape computes for its own equivalent diameter d s.
//  * Pair contacts: the pair loop's force and torque on two touching bodies of scales s_i != s_j
//    in random poses (random velocities and spins, so that the damping sees the effective mass)
//    equal those of the same contact computed from the shapes built at d s_i and d s_j, with their
//    own masses and moments, the effective radius capped at the smaller body's radius.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <variant>

#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/random_orientation.h"
#include "bagnold/dem/rigid/rigid_body_simulation.h"

namespace {

using namespace bagnold::dem;
using Law = contact::Frictional<contact::HertzNormal>;

constexpr double d = 1e-3, rho = 2500.0;

SpherocylinderBody spherocylinder(double deq) { return SpherocylinderBody::from_equivalent_diameter(deq, 2.5); }
CylinderBody cylinder(double deq) { return CylinderBody::from_equivalent_diameter(deq, 3.0); }
CylinderBody disk(double deq) { return CylinderBody::from_equivalent_diameter(deq, 0.4); }
GluedSphereRodBody glued_rod(double deq) { return GluedSphereRodBody::from_equivalent_diameter(deq, 3.0, 4); }
SuperquadricBody superquadric(double deq) { return SuperquadricBody::from_equivalent_diameter(deq, 1.8, 4.0); }

TEST(SizedRigidBodies, MassAndMomentsScaleAsTheClosedForm) {
  const CylinderBody unit = cylinder(d);
  RigidBodyStore s;
  s.inertia = unit.principal_inertia(rho);
  const double scales[] = {1.0, 0.55, 1.7};
  for (double k : scales) s.add_body({}, {1, 0, 0, 0}, rho * unit.volume() * k * k * k, k * unit.bounding_radius(), k);
  ASSERT_TRUE(s.sized());
  for (std::size_t b = 0; b < s.size(); ++b) {
    const double r = scales[b] * unit.radius, length = 2.0 * scales[b] * unit.half_length;
    const double m = rho * std::numbers::pi * r * r * length;
    EXPECT_NEAR(s.bodies.mass[b] / m, 1.0, 1e-13);
    const Vec3 I = s.inertia_of(b).moments;
    EXPECT_NEAR(I.z / (0.5 * m * r * r), 1.0, 1e-13);
    EXPECT_NEAR(I.x / (m * (3.0 * r * r + length * length) / 12.0), 1.0, 1e-13);
    EXPECT_EQ(I.x, I.y);  // still a symmetric top
  }
  // Each shape's own mass properties at d s.
  const auto check = [&](const auto& make) {
    const auto shape = make(d);
    for (double k : {0.6, 1.45}) {
      const auto direct = make(k * d);
      RigidBodyStore one;
      one.inertia = shape.principal_inertia(rho);
      one.add_body({}, {1, 0, 0, 0}, rho * shape.volume() * k * k * k, k * shape.bounding_radius(), k);
      EXPECT_NEAR(one.bodies.mass[0] / (rho * direct.volume()), 1.0, 1e-12) << decltype(shape)::name;
      EXPECT_NEAR(one.bodies.radius[0] / direct.bounding_radius(), 1.0, 1e-12) << decltype(shape)::name;
      const Vec3 I = one.inertia_of(0).moments, J = direct.principal_inertia(rho).moments;
      EXPECT_NEAR(I.x / J.x, 1.0, 1e-12) << decltype(shape)::name;
      EXPECT_NEAR(I.z / J.z, 1.0, 1e-12) << decltype(shape)::name;
    }
  };
  check(spherocylinder);
  check(cylinder);
  check(glued_rod);
  check(superquadric);
}

// The contact of the two posed shapes as the law sees it, built here from the shapes' own mass
// properties (rigid_pair_contact.h's formulas, written out).
struct Body {
  Vec3 x, v, w;
  Quaternion q;
  double m;
  PrincipalInertia inertia;
};

contact::ContactGeometry reference_geometry(const shapes::ShapeContact& c, const Body& i, const Body& j, double cap,
                                            double dt) {
  const Vec3 bi = c.point - i.x, bj = c.point - j.x;
  const auto form = [](const Body& b, const Vec3& v) {
    const Vec3 u = rotate_inverse(b.q, v);
    return u.x * u.x / b.inertia.moments.x + u.y * u.y / b.inertia.moments.y + u.z * u.z / b.inertia.moments.z;
  };
  contact::ContactGeometry g;
  g.normal = c.normal;
  g.overlap = c.overlap;
  g.r_eff = std::min(c.r_eff, cap);
  g.m_eff = 1.0 / (1.0 / i.m + 1.0 / j.m + form(i, cross(bi, c.normal)) + form(j, cross(bj, c.normal)));
  const Vec3 vc = (i.v + cross(i.w, bi)) - (j.v + cross(j.w, bj));
  g.normal_velocity = dot(vc, g.normal);
  g.tangential_velocity = vc - g.normal_velocity * g.normal;
  g.relative_angular_velocity = i.w - j.w;
  g.dt = dt;
  return g;
}

template <class Shape, class Make>
void check_pair_contacts(const Make& make, std::uint64_t seed) {
  contact::Material material;
  material.young_modulus = 1e8;
  material.restitution = 0.6;
  material.friction = 0.4;
  const Law l = std::get<Law>(contact::make_contact_law(contact::NormalModel::hertz, material, 0.0));
  const Shape unit = make(d);
  const double dt = 1e-7, box = 40.0 * d;
  Random random(seed);
  int touching = 0, capped = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const double si = 0.5 + random.uniform(), sj = 0.5 + random.uniform();
    const Shape shape_i = make(si * d), shape_j = make(sj * d);
    Body a{{0.5 * box, 0.5 * box, 0.5 * box}, {}, {}, random_orientation(random), rho * shape_i.volume(),
           shape_i.principal_inertia(rho)};
    Body b{{}, {}, {}, random_orientation(random), rho * shape_j.volume(), shape_j.principal_inertia(rho)};
    // Along a random direction, the distance at which the two shapes first touch (bisection on
    // their intersection), less a small overlap.
    const Vec3 u = rotate(random_orientation(random), Vec3{0, 0, 1});
    double lo = 0.0, hi = shape_i.bounding_radius() + shape_j.bounding_radius();
    const auto intersect = [&](double t) {
      return Shape::intersect(shape_i.posed(a.x, a.q), shape_j.posed(a.x + t * u, b.q));
    };
    if (!intersect(lo)) continue;
    for (int k = 0; k < 60; ++k) (intersect(0.5 * (lo + hi)) ? lo : hi) = 0.5 * (lo + hi);
    b.x = a.x + (lo - 0.004 * d * std::min(si, sj)) * u;
    for (Body* body : {&a, &b}) {
      body->v = 0.05 * Vec3{random.uniform() - 0.5, random.uniform() - 0.5, random.uniform() - 0.5};
      body->w = (50.0 / d) * Vec3{random.uniform() - 0.5, random.uniform() - 0.5, random.uniform() - 0.5};
    }

    // The reference: the shapes built at their own sizes.
    Vec3 force, torque;
    int contacts = 0;
    const double cap = std::min(shape_i.radius, shape_j.radius);
    const auto add = [&](const shapes::ShapeContact& c) {
      if (!c.touching) return;
      const contact::ContactGeometry g = reference_geometry(c, a, b, cap, dt);
      if (c.r_eff > cap) ++capped;
      double history[Law::history_size > 0 ? Law::history_size : 1] = {};
      const contact::ContactForce f = l.evaluate(g, history);
      force += f.force;
      torque += cross(c.point - a.x, f.force) + f.rolling_torque;
      ++contacts;
    };
    if constexpr (HasSubContacts<Shape>) {
      Shape::for_each_sub_contact(shape_i.posed(a.x, a.q), shape_j.posed(b.x, b.q),
                                  [&](int, const shapes::ShapeContact& c) { add(c); });
    } else {
      double state[Shape::history_size > 0 ? Shape::history_size : 1] = {};
      add(Shape::contact(shape_i.posed(a.x, a.q), shape_j.posed(b.x, b.q), state));
    }
    if (contacts == 0) continue;

    // The pair loop on the unit shape with the bodies' scales.
    RigidBodyStore s;
    s.inertia = unit.principal_inertia(rho);
    for (const auto& [body, k] : {std::pair{&a, si}, std::pair{&b, sj}}) {
      s.add_body(body->x, body->q, rho * unit.volume() * k * k * k, k * unit.bounding_radius(), k);
      s.bodies.velocity.back() = body->v;
      s.set_angular_velocity(s.size() - 1, body->w);
    }
    RigidBodySimulation<Shape, Law> sim(std::move(s), unit, LeesEdwardsBox({box, box, box}, 0.0), l, dt, 0.1 * d, 1,
                                        RigidBodySimulation<Shape, Law>::Order::keep);
    const Vec3 f = sim.state().bodies.force[0], t = sim.state().bodies.torque[0];
    const double fs = norm(force), ts = std::max(norm(torque), 1e-3 * fs * d);
    if (fs == 0.0) {  // parting faster than the spring pushes: the damping cancels it
      EXPECT_EQ(norm(f), 0.0) << Shape::name << " trial " << trial;
      continue;
    }
    ++touching;
    // The cylinder's narrow phase is an iterative minimisation, accurate to ~1e-10 in the normal
    // (cylinder_cylinder.h): shapes whose dimensions differ in the last bit (scaled here, built from
    // d s there) may converge to normals that far apart, which moves the force at 1e-8 of itself.
    // A wrong size, cap or inertia moves it by percents.
    constexpr double tolerance = 1e-6;
    EXPECT_LT(norm(f - force), tolerance * fs) << Shape::name << " trial " << trial << " s " << si << " " << sj;
    EXPECT_LT(norm(t - torque), tolerance * ts) << Shape::name << " trial " << trial;
    EXPECT_LT(norm(sim.state().bodies.force[1] + force), tolerance * fs) << Shape::name << " trial " << trial;
  }
  EXPECT_GE(touching, 30) << Shape::name;
  std::printf("%s: %d touching poses, %d contacts capped\n", Shape::name, touching, capped);
  // Sphere-sphere sub-contacts never reach the cap (R* = r_i r_j / (r_i + r_j) < min(r_i, r_j)).
  if constexpr (!HasSubContacts<Shape>) EXPECT_GE(capped, 3) << Shape::name << ": too few poses reach the smaller body's cap";
}

TEST(SizedRigidBodies, PairContactIsThatOfTheScaledShapes) {
  check_pair_contacts<SpherocylinderBody>(spherocylinder, 1);
  check_pair_contacts<CylinderBody>(cylinder, 2);
  check_pair_contacts<CylinderBody>(disk, 3);
  check_pair_contacts<GluedSphereRodBody>(glued_rod, 4);
  check_pair_contacts<SuperquadricBody>(superquadric, 5);
}

// A store of one size stays unsized, and reordering and removing keep each body's scale.
TEST(SizedRigidBodies, ScalesFollowTheirBodies) {
  RigidBodyStore s;
  s.add_body({}, {1, 0, 0, 0}, 1.0, 1.0);
  s.add_body({}, {1, 0, 0, 0}, 1.0, 1.0);
  EXPECT_FALSE(s.sized());
  s.add_body({}, {1, 0, 0, 0}, 8.0, 2.0, 2.0);
  ASSERT_TRUE(s.sized());
  EXPECT_EQ(s.scale, (std::vector<double>{1.0, 1.0, 2.0}));
  s.reorder({2, 0, 1});
  EXPECT_EQ(s.scale, (std::vector<double>{2.0, 1.0, 1.0}));
  s.keep_rigid_columns([](std::size_t k) { return k != 1; });
  EXPECT_EQ(s.scale, (std::vector<double>{2.0, 1.0}));
  EXPECT_EQ(s.orientation.size(), 2u);
}

}  // namespace
