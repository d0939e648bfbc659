// The rigid bodies' wall geometry (shapes/half_space_contacts.h, walls/rigid_wall_touches.h)
// against a brute-force reference on random poses, the degenerate ones included (a face exactly
// parallel to the plane, an axis exactly along or across the normal, a body over a mesh's shared
// edge).
//
// The reference: each body's surface sampled densely in its own frame (cylinder: both faces and
// the side on polar and axial grids; spherocylinder: the two caps and the side; glued rod: every
// sphere; superquadric: its star parametrization x(d) = d / g(d) over a latitude-longitude grid),
// and the depth of the body below the plane the largest (p - x) . n over the samples. No support
// function and no feature logic. Asserted for every shape and pose:
//  * the deepest contact's overlap is the sampled depth: never below it (the samples are points of
//    the body) and above it by at most the sampling's error, 1e-3 of the bounding radius (measured
//    below 2e-4), and no contact is reported when the sampled body is above the plane by more;
//  * every contact's normal is the plane's, and its point minus half the overlap along the normal
//    lies on the body's surface (within 1e-9 of the bounding radius);
//  * through the flat poses the contacts' total Hertz load sum delta^(3/2) and its moment about the
//    centre are continuous: tilting a flat-lying body by 1e-9 rad changes them by less than 1e-6
//    of their size, and nothing is NaN;
//  * a flat mesh of two triangles gives exactly the plane's contacts for bodies whose contact points
//    lie over it, also straight over the shared diagonal (each body point once, with the features
//    of the triangle it lies on).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <type_traits>
#include <vector>

#include "../support/body_surface_samples.h"
#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/shapes/edge_contact.h"
#include "bagnold/dem/walls/rigid_cone_touches.h"
#include "bagnold/dem/walls/rigid_wall_touches.h"

namespace bagnold::dem {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double d_eq = 1e-3;

Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

Quaternion random_orientation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return normalized(Quaternion{g(rng), g(rng), g(rng), g(rng)});
}

Vec3 random_direction(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return unit(Vec3{g(rng), g(rng), g(rng)});
}

// The rotation taking the body axis e_z onto the unit a.
Quaternion turning_axis_onto(const Vec3& a) {
  const Vec3 ez{0, 0, 1};
  const Vec3 k = cross(ez, a);
  if (norm(k) < 1e-12) return dot(ez, a) > 0 ? Quaternion{1, 0, 0, 0} : quaternion_from_axis_angle({1, 0, 0}, pi);
  return quaternion_from_axis_angle(unit(k), std::acos(std::clamp(dot(ez, a), -1.0, 1.0)));
}

// ---- body-frame surface samples ---------------------------------------------------------------

std::vector<Vec3> samples(const CylinderBody& s) {
  std::vector<Vec3> x;
  const int na = 4096, nr = 32, nz = 64;
  for (int a = 0; a < na; ++a) {
    const double phi = 2 * pi * a / na, c = std::cos(phi), sn = std::sin(phi);
    for (int k = 0; k <= nr; ++k)  // both faces, rim included
      for (double z : {s.half_length, -s.half_length}) x.push_back({s.radius * k / nr * c, s.radius * k / nr * sn, z});
    for (int k = 0; k <= nz; ++k) x.push_back({s.radius * c, s.radius * sn, s.half_length * (2.0 * k / nz - 1.0)});
  }
  return x;
}

// Points of the sphere of radius r at `centre` on a latitude-longitude grid.
void add_sphere(std::vector<Vec3>& x, const Vec3& centre, double r, int n) {
  for (int i = 0; i <= n; ++i) {
    const double theta = pi * i / n;
    for (int j = 0; j < 2 * n; ++j) {
      const double phi = pi * j / n;
      x.push_back(centre + r * Vec3{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)});
    }
  }
}

std::vector<Vec3> samples(const SpherocylinderBody& s) {
  std::vector<Vec3> x;
  add_sphere(x, {0, 0, s.half_length}, s.radius, 400);
  add_sphere(x, {0, 0, -s.half_length}, s.radius, 400);
  // The side, deepest mid-length on a convex wall.
  const int na = 2048, nz = 64;
  for (int a = 0; a < na; ++a)
    for (int k = 0; k <= nz; ++k) {
      const double phi = 2 * pi * a / na;
      x.push_back({s.radius * std::cos(phi), s.radius * std::sin(phi), s.half_length * (2.0 * k / nz - 1.0)});
    }
  return x;
}

std::vector<Vec3> samples(const GluedSphereRodBody& s) {
  std::vector<Vec3> x;
  const shapes::SphereChain chain = s.posed({}, {});
  for (int k = 0; k < s.count; ++k) add_sphere(x, chain.sphere_centre(k), s.radius, 300);
  return x;
}

std::vector<Vec3> samples(const SuperquadricBody& s) { return test::superquadric_samples(s, 500); }

// ---- distance of a body-frame point from the surface (zero on it) -----------------------------

double surface_distance(const CylinderBody& s, const Vec3& x) {
  const double rho = std::hypot(x.x, x.y), z = std::abs(x.z);
  return std::min(std::abs(rho - s.radius) + std::max(0.0, z - s.half_length),   // the side
                  std::abs(z - s.half_length) + std::max(0.0, rho - s.radius));  // a face
}
// Of the half-space contacts: a rim point.
double rim_distance(const CylinderBody& s, const Vec3& x) {
  return std::abs(std::hypot(x.x, x.y) - s.radius) + std::abs(std::abs(x.z) - s.half_length);
}
// Of the half-space contacts: a point of an end sphere (on a curved wall the upper end's point
// may lie inside the body, where the end sphere and the side overlap).
double end_sphere_distance(const SpherocylinderBody& s, const Vec3& x) {
  return std::min(std::abs(norm(x - Vec3{0, 0, s.half_length}) - s.radius),
                  std::abs(norm(x - Vec3{0, 0, -s.half_length}) - s.radius));
}
double surface_distance(const SpherocylinderBody& s, const Vec3& x) {
  const double z = std::clamp(x.z, -s.half_length, s.half_length);
  return std::abs(norm(x - Vec3{0, 0, z}) - s.radius);
}
double surface_distance(const GluedSphereRodBody& s, const Vec3& x) {
  const shapes::SphereChain chain = s.posed({}, {});
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < s.count; ++k) best = std::min(best, std::abs(norm(x - chain.sphere_centre(k)) - s.radius));
  return best;
}
double surface_distance(const SuperquadricBody& s, const Vec3& x) {
  const Vec3 a = s.half_axes();
  const double n = s.blockiness;
  const double f = std::pow(std::abs(x.x / a.x), n) + std::pow(std::abs(x.y / a.y), n) + std::pow(std::abs(x.z / a.z), n);
  return std::abs(std::pow(f, 1.0 / n) - 1.0) * std::min(a.x, a.z);  // a gauge error, scaled to a length
}

template <class Shape>
double contact_point_distance(const Shape& s, const Vec3& x) {
  if constexpr (std::is_same_v<Shape, CylinderBody>) return rim_distance(s, x);
  else if constexpr (std::is_same_v<Shape, SpherocylinderBody>) return end_sphere_distance(s, x);
  else return surface_distance(s, x);
}

// A rod's half-length (of its axis segment); 0 for the other shapes.
template <class Shape>
double axis_half_length(const Shape& s) {
  if constexpr (requires { s.half_length; }) return s.half_length;
  else return 0.0;
}

struct Contact {
  int feature;
  shapes::ShapeContact c;
};

template <class Shape>
std::vector<Contact> plane_contacts(const Shape& shape, const Vec3& centre, const Quaternion& q, const PlaneWall& w) {
  std::vector<Contact> out;
  rigid_touches(w, shape.posed(centre, q), [&](int k, const shapes::ShapeContact& c) { out.push_back({k, c}); });
  return out;
}

// Hertz's load sum delta^(3/2) and its moment about the centre.
struct Load {
  double force = 0;
  Vec3 moment;
};
Load load(const std::vector<Contact>& cs, const Vec3& centre) {
  Load l;
  for (const Contact& c : cs) {
    const double f = std::pow(c.c.overlap, 1.5);
    l.force += f;
    l.moment += cross(c.c.point - centre, f * c.c.normal);
  }
  return l;
}

template <class Shape>
void check_against_samples(const Shape& shape, int poses, std::uint64_t seed) {
  const std::vector<Vec3> body = samples(shape);
  const double R = shape.bounding_radius();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  double worst_excess = 0.0;
  for (int pose = 0; pose < poses; ++pose) {
    const Vec3 centre{u(rng) * 1e-3, u(rng) * 1e-3, u(rng) * 1e-3};
    Quaternion q = random_orientation(rng);
    Vec3 n = random_direction(rng);
    if (pose % 4 == 1) n = body_axis(q);  // a face, or an end, exactly along the normal
    if (pose % 4 == 2) n = unit(cross(body_axis(q), random_direction(rng)));  // lying exactly flat
    const PlaneWall w{centre - (R * (0.3 + 0.8 * u(rng))) * n, n};
    const std::vector<Contact> cs = plane_contacts(shape, centre, q, w);
    double sampled = -std::numeric_limits<double>::infinity();
    const Vec3 nb = rotate_inverse(q, n);
    const double plane = dot(rotate_inverse(q, w.point - centre), nb);
    for (const Vec3& x : body) sampled = std::max(sampled, plane - dot(x, nb));
    double deepest = -std::numeric_limits<double>::infinity();
    for (const Contact& c : cs) {
      ASSERT_TRUE(std::isfinite(c.c.overlap) && std::isfinite(norm(c.c.point)) && !std::isnan(c.c.r_eff));
      ASSERT_GT(c.c.overlap, 0.0);
      EXPECT_NEAR(norm(c.c.normal - n), 0.0, 1e-15);
      const Vec3 on_body = rotate_inverse(q, c.c.point - (0.5 * c.c.overlap) * n - centre);
      EXPECT_LT(contact_point_distance(shape, on_body), 1e-9 * R) << "pose " << pose;
      deepest = std::max(deepest, c.c.overlap);
    }
    if (cs.empty()) {
      EXPECT_LT(sampled, 1e-3 * R) << "pose " << pose << ": the sampled body is below the plane";
      continue;
    }
    EXPECT_GE(deepest, sampled - 1e-12 * R) << "pose " << pose;
    EXPECT_LE(deepest, sampled + 1e-3 * R) << "pose " << pose;
    worst_excess = std::max(worst_excess, (deepest - sampled) / R);
  }
  ::testing::Test::RecordProperty("worst_excess_over_bounding_radius", std::to_string(worst_excess));
}

TEST(RigidPlaneContacts, CylinderRodAgreesWithSampledSurface) {
  check_against_samples(CylinderBody::from_equivalent_diameter(d_eq, 3.0), 400, 1);
}
TEST(RigidPlaneContacts, CylinderDiskAgreesWithSampledSurface) {
  check_against_samples(CylinderBody::from_equivalent_diameter(d_eq, 0.4), 400, 2);
}
TEST(RigidPlaneContacts, SpherocylinderAgreesWithSampledSurface) {
  check_against_samples(SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0), 400, 3);
}
TEST(RigidPlaneContacts, GluedSphereRodAgreesWithSampledSurface) {
  check_against_samples(GluedSphereRodBody::from_equivalent_diameter(d_eq, 3.0, 4), 200, 4);
}
TEST(RigidPlaneContacts, SuperquadricsAgreeWithSampledSurface) {
  check_against_samples(SuperquadricBody::from_equivalent_diameter(d_eq, 1.5, 2.0), 300, 5);
  check_against_samples(SuperquadricBody::from_equivalent_diameter(d_eq, 0.6, 4.0), 300, 6);
  check_against_samples(SuperquadricBody::from_equivalent_diameter(d_eq, 2.0, 10.0), 300, 7);
}

// A flat-lying body tilted by 1e-9 rad about a random horizontal axis: its load and moment change
// by O(1e-9), not by a jump (the cylinder's rim points re-anchor there).
template <class Shape>
void check_continuous_through_flat(const Shape& shape, const Vec3& lying_axis) {
  const Vec3 n{0, 1, 0}, centre{0, 0, 0};
  const Quaternion flat = turning_axis_onto(lying_axis);
  // The lowest point of the flat pose 1% of the radius below the plane.
  double bottom = 0;
  for (const Vec3& x : samples(shape)) bottom = std::min(bottom, rotate(flat, x).y);
  const PlaneWall w{{0, bottom + 0.01 * shape.radius, 0}, n};
  const Load reference = load(plane_contacts(shape, centre, flat, w), centre);
  ASSERT_GT(reference.force, 0.0);
  std::mt19937_64 rng(11);
  for (int k = 0; k < 50; ++k) {
    const Vec3 axis = unit(cross(n, random_direction(rng)));
    const Quaternion tilted = quaternion_from_axis_angle(axis, 1e-9) * flat;
    const Load l = load(plane_contacts(shape, centre, tilted, w), centre);
    const double scale = reference.force * shape.bounding_radius();
    EXPECT_NEAR(l.force, reference.force, 1e-6 * reference.force);
    EXPECT_LT(norm(l.moment - reference.moment), 1e-6 * scale);
  }
  EXPECT_LT(norm(reference.moment), 1e-12 * reference.force * shape.bounding_radius());  // flat: no moment
}

TEST(RigidPlaneContacts, ContinuousThroughTheFlatPoses) {
  const auto rod = CylinderBody::from_equivalent_diameter(d_eq, 3.0);
  const auto disk = CylinderBody::from_equivalent_diameter(d_eq, 0.4);
  check_continuous_through_flat(rod, {1, 0, 0});   // on its side: two rim points
  check_continuous_through_flat(disk, {0, 1, 0});  // on its face: three rim points
  check_continuous_through_flat(rod, {0, 1, 0});   // standing on its face
  check_continuous_through_flat(SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0), {1, 0, 0});
  check_continuous_through_flat(GluedSphereRodBody::from_equivalent_diameter(d_eq, 3.0, 4), {1, 0, 0});
  check_continuous_through_flat(SuperquadricBody::from_equivalent_diameter(d_eq, 2.0, 2.0), {1, 0, 0});
}
// (A blocky superquadric's support point is continuous but not Lipschitz at the centre of a face,
// where its curvature vanishes: it moves as tilt^(1/(n-1)), the shape's own geometry.)

// A square of two triangles (its diagonal from corner 0 to corner 2), turned at random, against
// the plane it lies in.
// `point_tolerance` (of R): the mesh's face normals are the plane's to round-off, which moves the
// contact point by as much for every shape but the superquadric, whose support point moves as the
// round-off to the power 1/(n-1) where the body lies on a flat part of its surface.
template <class Shape>
void check_flat_mesh_is_the_plane(const Shape& shape, std::uint64_t seed, double point_tolerance = 1e-12) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const double R = shape.bounding_radius(), half = 4.0 * R;
  int compared = 0;
  for (int pose = 0; pose < 400; ++pose) {
    const Quaternion frame = random_orientation(rng);
    const Vec3 origin{1e-3 * u(rng), 1e-3 * u(rng), 1e-3 * u(rng)};
    const Vec3 e1 = rotate(frame, {1, 0, 0}), e2 = rotate(frame, {0, 1, 0}), n = rotate(frame, {0, 0, 1});
    const std::vector<std::array<Vec3, 3>> soup = {
        {origin - half * e1 - half * e2, origin + half * e1 - half * e2, origin + half * e1 + half * e2},
        {origin - half * e1 - half * e2, origin + half * e1 + half * e2, origin - half * e1 + half * e2}};
    const MeshWall mesh(weld(soup), R);
    // The centre above the inner half of the square; every fourth pose straight over the diagonal.
    const double s = 0.5 * half * u(rng), t = pose % 4 == 0 ? s : 0.5 * half * u(rng);
    const double side = pose % 2 == 0 ? 1.0 : -1.0;  // a sheet: from either side
    const Vec3 centre = origin + s * e1 + t * e2 + (side * R * (0.2 + 0.8 * (0.5 + 0.5 * u(rng)))) * n;
    Quaternion q = random_orientation(rng);
    if (pose % 3 == 0) q = quaternion_from_axis_angle(e1, 0.5 * pi) * frame;  // lying flat, axis in the plane
    std::vector<Contact> on_mesh;
    rigid_touches(mesh, shape.posed(centre, q), R,
                  [&](std::uint32_t f, const shapes::ShapeContact& c) { on_mesh.push_back({int(f), c}); });
    const std::vector<Contact> on_plane = plane_contacts(shape, centre, q, PlaneWall{origin, side * n});
    // DEM's overlaps: below a tenth of the body's smallest dimension.
    double deepest = 0.0;
    for (const Contact& c : on_plane) deepest = std::max(deepest, c.c.overlap);
    if (deepest > 0.1 * shape.smallest_dimension()) continue;
    ASSERT_EQ(on_mesh.size(), on_plane.size()) << "pose " << pose;
    const int slots = shapes::half_space_contact_slots(shape.posed(centre, q));
    const std::uint32_t stride = mesh_feature_stride(slots, shapes::edge_contact_slots(shape.posed(centre, q)));
    for (std::size_t k = 0; k < on_plane.size(); ++k) {
      const auto match = std::find_if(on_mesh.begin(), on_mesh.end(), [&](const Contact& m) { return m.feature % stride == std::uint32_t(on_plane[k].feature); });
      ASSERT_NE(match, on_mesh.end()) << "pose " << pose;
      EXPECT_NEAR(match->c.overlap, on_plane[k].c.overlap, 1e-12 * R);
      EXPECT_LT(norm(match->c.point - on_plane[k].c.point), point_tolerance * R);
      EXPECT_LT(norm(match->c.normal - on_plane[k].c.normal), 1e-12);
      ++compared;
    }
  }
  EXPECT_GT(compared, 20);  // not vacuous (measured 29 to 60 per shape)
}

TEST(RigidMeshContacts, FlatMeshGivesThePlanesContactsOverItsSharedEdge) {
  check_flat_mesh_is_the_plane(CylinderBody::from_equivalent_diameter(d_eq, 3.0), 21);
  check_flat_mesh_is_the_plane(CylinderBody::from_equivalent_diameter(d_eq, 0.4), 22);
  check_flat_mesh_is_the_plane(SpherocylinderBody::from_equivalent_diameter(d_eq, 2.0), 23);
  check_flat_mesh_is_the_plane(GluedSphereRodBody::from_equivalent_diameter(d_eq, 3.0, 3), 24);
  check_flat_mesh_is_the_plane(SuperquadricBody::from_equivalent_diameter(d_eq, 1.5, 4.0), 25, std::cbrt(1e-14));
}

// A rectangle keeps the plane's contacts over it and drops those beyond its edges.
TEST(RigidRectangleContacts, KeepsThePlanesContactsOverTheFaceOnly) {
  const auto rod = CylinderBody::from_equivalent_diameter(d_eq, 3.0);
  const double R = rod.bounding_radius();
  const Quaternion lying = quaternion_from_axis_angle({0, 1, 0}, 0.5 * pi);  // axis along x
  const Vec3 centre{0, rod.radius - 0.01 * rod.radius, 0};
  const auto touches = [&](const RectangleWall& w) {
    int n = 0;
    rigid_touches(w, rod.posed(centre, lying), R, [&](int, const shapes::ShapeContact&) { ++n; });
    return n;
  };
  EXPECT_EQ(touches(RectangleWall{{0, 0, 0}, {2 * R, 0, 0}, {0, 0, 2 * R}}), 2);        // both rims over it
  EXPECT_EQ(touches(RectangleWall{{R, 0, 0}, {R, 0, 0}, {0, 0, 2 * R}}), 1);            // one end over it
  EXPECT_EQ(touches(RectangleWall{{0, 0, 0}, {2 * R, 0, 0}, {0, 0, 0.1 * R}}), 2);      // a strip under it
  EXPECT_EQ(touches(RectangleWall{{0, 0, 3 * R}, {2 * R, 0, 0}, {0, 0, 0.5 * R}}), 0);  // beside it
}

// A rod leaning over the free edge x = 0 of a sheet (x < 0, at y = 0; a rectangle, a mesh, a flat
// ring's rim) into the opening beside it,
// tilted 30 degrees with its upper end over the face, its lower side resting on the edge with an
// overlap of 1% of its radius and its centre already below the sheet's level (the pose at which a
// rod slides into a hopper's orifice). It is held by the edge and touches the face, if at all, from
// above: every contact pushes it up and out, none deeper than the edge's. Seen from its centre's
// side, the part of its upper rim over the face (a quarter of its radius above it) would be
// pushed down through the sheet; the hopper's rods were thrown out at 30% overlaps that way.
TEST(RigidSheetContacts, RodLeaningIntoAnOpeningIsHeldByTheEdge) {
  const auto rod = CylinderBody::from_equivalent_diameter(d_eq, 3.0);
  const double r = rod.radius, R = rod.bounding_radius(), a = pi / 6.0, gap = 0.01 * r;
  const Vec3 up_left{-std::cos(a), std::sin(a), 0}, above{std::sin(a), std::cos(a), 0};
  const Vec3 centre = Vec3{0, -gap / std::cos(a), 0} + r * above - (2.5 * r) * up_left;
  ASSERT_LT(centre.y, 0.0);
  ASSERT_GT(centre.x, 0.0);
  const Quaternion q = turning_axis_onto(up_left);
  const auto check = [&](const char* wall, const auto& touches) {
    int n = 0;
    double deepest = 0.0;
    touches([&](auto, const shapes::ShapeContact& c) {
      ++n;
      deepest = std::max(deepest, c.overlap);
      EXPECT_GT(c.normal.y, 0.0) << wall << ": a contact pushes the rod down through the sheet";
      EXPECT_GT(c.normal.x, -1e-12) << wall;
    });
    EXPECT_GE(n, 1) << wall << ": the edge holds the rod";
    EXPECT_NEAR(deepest, gap, 1e-3 * gap) << wall;
  };
  const RectangleWall sheet{{-4 * R, 0, 0}, {4 * R, 0, 0}, {0, 0, 4 * R}};
  check("rectangle", [&](auto&& f) { rigid_touches(sheet, rod.posed(centre, q), R, f); });
  const std::vector<std::array<Vec3, 3>> soup = {{Vec3{-8 * R, 0, -4 * R}, Vec3{0, 0, 4 * R}, Vec3{0, 0, -4 * R}},
                                                 {Vec3{-8 * R, 0, -4 * R}, Vec3{-8 * R, 0, 4 * R}, Vec3{0, 0, 4 * R}}};
  const MeshWall mesh(weld(soup), R);
  check("mesh", [&](auto&& f) { rigid_touches(mesh, rod.posed(centre, q), R, f); });
  // A flat ring around a wide orifice, its rim through the origin tangent to the edge there.
  const double r_orifice = 40 * R;
  const ConeWall ring{{r_orifice, 0, 0}, {0, 1, 0}, 0.0, r_orifice, 0.0, r_orifice + 8 * R};
  check("ring", [&](auto&& f) { rigid_touches(ring, rod.posed(centre, q), R, f); });
}

// The wall tests' five bodies, each checked with its own seed first_seed + 1, ..., + 5: a rod and a
// disk of true cylinders, a spherocylinder, a glued rod of 4 spheres and a blocky superquadric.
template <class Check>
void check_each_shape(Check&& check, std::uint64_t first_seed) {
  check(CylinderBody::from_equivalent_diameter(d_eq, 3.0), first_seed + 1);
  check(CylinderBody::from_equivalent_diameter(d_eq, 0.4), first_seed + 2);
  check(SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0), first_seed + 3);
  check(GluedSphereRodBody::from_equivalent_diameter(d_eq, 3.0, 4), first_seed + 4);
  check(SuperquadricBody::from_equivalent_diameter(d_eq, 1.5, 4.0), first_seed + 5);
}

// The support functions of the edge contacts against the sampled surfaces: h(u) never below the
// samples' largest x . u and above it by at most the sampling's error; the point attains h(u).
template <class Shape>
void check_support(const Shape& shape, std::uint64_t seed) {
  const std::vector<Vec3> body = samples(shape);
  const double R = shape.bounding_radius();
  std::mt19937_64 rng(seed);
  for (int k = 0; k < 100; ++k) {
    const Quaternion q = random_orientation(rng);
    const Vec3 centre{1e-3, 2e-3, -1e-3};
    const Vec3 u = k % 5 == 0 ? body_axis(q) : (k % 5 == 1 ? unit(cross(body_axis(q), random_direction(rng))) : random_direction(rng));
    const shapes::Support h = shapes::support(shape.posed(centre, q), u);
    double sampled = -std::numeric_limits<double>::infinity();
    const Vec3 ub = rotate_inverse(q, u);
    for (const Vec3& x : body) sampled = std::max(sampled, dot(x, ub));
    sampled += dot(centre, u);
    EXPECT_GE(h.value, sampled - 1e-12 * R) << Shape::name << " " << k;
    EXPECT_LE(h.value, sampled + 1e-3 * R) << Shape::name << " " << k;
    EXPECT_NEAR(dot(h.point, u), h.value, 1e-12 * R);
    EXPECT_LT(surface_distance(shape, rotate_inverse(q, h.point - centre)), 1e-9 * R);
  }
}

TEST(RigidEdgeContacts, SupportFunctionsAgreeWithSampledSurfaces) {
  check_each_shape([](const auto& shape, std::uint64_t seed) { check_support(shape, seed); }, 30);
}

// A body hanging over the edge x = 0 of the half-plane sheet x < 0 (the rectangle's edge, the
// sheet's normal +y): the edge carries the minimum over the edge's cone of h_B(-u) + v . u, here
// found by a scan of 2e4 directions (never below the narrow phase's, and above it by at most the
// scan's resolution): one contact's overlap (a superquadric); the deepest of its spheres' (a glued
// rod, the reference the deepest of its spheres' own minima inside the cone: the union of spheres
// is the shape, and each sphere is carried by the edge or by a face); for a rod
// (shapes/rod_edge_contacts.h) the tent's overlap plus the chord of its ends' minima (scanned) at
// the tent's axial offset, or without a tent the deepest contact (an end's, or the face's where it
// holds the body). No edge contact is deeper than the body's minimum. Where the body's deepest
// point crosses the edge the face contact hands over to it: their deepest overlap is continuous.
template <class Shape>
void check_edge(const Shape& shape, std::uint64_t seed) {
  using Posed = decltype(shape.posed({}, {}));
  constexpr bool rod = std::is_same_v<Posed, shapes::Cylinder> || std::is_same_v<Posed, shapes::Spherocylinder>;
  const double R = shape.bounding_radius();
  const RectangleWall sheet{{-10 * R, 0, 0}, {10 * R, 0, 0}, {0, 0, 10 * R}};  // x in [-20R, 0]
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  // The least delta over the cone and whether it lies inside it (the edge's, not a face's).
  const auto scanned_minimum = [](const auto& body, bool* inside = nullptr) {
    double least = std::numeric_limits<double>::infinity();
    int at = 0;
    for (int j = 0; j <= 20000; ++j) {
      const double theta = std::numbers::pi * j / 20000;
      const Vec3 dir{std::sin(theta), std::cos(theta), 0.0};
      if (const double d = shapes::support(body, -1.0 * dir).value; d < least) least = d, at = j;
    }
    if (inside) *inside = at > 0 && at < 20000;
    return least;
  };
  int edges = 0;
  for (int pose = 0; pose < 100; ++pose) {
    const Quaternion q = random_orientation(rng);
    const Vec3 centre{R * (u(rng) - 0.2), R * (0.2 + 0.8 * u(rng)), 0.0};
    const Posed body = shape.posed(centre, q);
    const int slots = shapes::half_space_contact_slots(body), edge_slots = shapes::edge_contact_slots(body);
    double deepest_edge = 0.0, deepest = 0.0;
    int n_edge = 0;
    std::optional<shapes::ShapeContact> tent;
    rigid_touches(sheet, body, R, [&](int k, const shapes::ShapeContact& c) {
      ASSERT_TRUE(std::isfinite(c.overlap) && std::isfinite(norm(c.point)) && std::isfinite(norm(c.normal)));
      deepest = std::max(deepest, c.overlap);
      if (k < slots) return;
      deepest_edge = std::max(deepest_edge, c.overlap), ++n_edge;
      if (rod && (k - slots) % edge_slots == 0) tent = c;
    });
    if (n_edge == 0) continue;
    ++edges;
    // The scan's directions are pi / 2e4 apart: its minimum is above the cone's by at most about
    // that times the lever R (a kinked minimum), 1.6e-4 R; a chord of such minima too.
    double scanned = scanned_minimum(body), carried = deepest_edge;
    if constexpr (std::is_same_v<Posed, shapes::SphereChain>) {  // the spheres the edge carries
      scanned = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < body.count; ++k) {
        bool inside = false;
        const double d = scanned_minimum(shapes::Sphere{body.sphere_centre(k), body.radius}, &inside);
        if (inside) scanned = std::max(scanned, d);
      }
    }
    if constexpr (rod) {
      carried = deepest;
      if (tent) {
        const double h = body.half_length;
        const double s = dot(tent->point - 0.5 * tent->overlap * tent->normal - centre, body.axis);
        const double d_hi = std::max(0.0, scanned_minimum(shapes::rod_end_piece(body, h)));
        const double d_lo = std::max(0.0, scanned_minimum(shapes::rod_end_piece(body, -h)));
        carried = tent->overlap + (d_lo * (h - s) + d_hi * (h + s)) / (2 * h);
      }
    }
    EXPECT_LE(deepest_edge, scanned + 1e-12 * R) << Shape::name << " pose " << pose;
    EXPECT_NEAR(carried, scanned, 2e-4 * R) << Shape::name << " pose " << pose << (tent ? " tent" : "");
  }
  EXPECT_GE(edges, 8);  // not vacuous: poses hanging over the edge (measured 10 to 40 of 100)
  // The handover: a body (fixed orientation) moved across the edge in steps of 1e-6 R.
  const Quaternion q = random_orientation(rng);
  const shapes::Support low = shapes::support(shape.posed({}, q), {0, -1, 0});
  double previous = -1.0;
  for (int k = -2000; k <= 2000; ++k) {
    // The deepest point at x = 1e-6 R k, 0.02 R below the sheet's plane.
    const Vec3 c{1e-6 * R * k - low.point.x, -low.point.y - 0.02 * R, -low.point.z};
    double deepest = 0.0;
    rigid_touches(sheet, shape.posed(c, q), R, [&](int, const shapes::ShapeContact& contact) { deepest = std::max(deepest, contact.overlap); });
    if (previous >= 0.0) {
      EXPECT_NEAR(deepest, previous, 1e-4 * R) << k;
    }
    previous = deepest;
  }
}

TEST(RigidEdgeContacts, EdgeContactIsTheConesMinimumAndTakesOverFromTheFace) {
  check_each_shape([](const auto& shape, std::uint64_t seed) { check_edge(shape, seed); }, 40);
}

// ---- cone walls (walls/rigid_cone_touches.h) -------------------------------------------------
//
// The reference: the depth of each sampled body point behind the wall's surface, -g(x) with g the
// signed distance from the meridian line on the centre's side (where its foot lies on the
// meridian segment), and the surface normal under the deepest sample. Asserted on random poses
// of the body over the face, on both sides of cylinders, cones and a flat ring (the convex side,
// walls/rigid_convex_side_touches.h, for cylinders and spherocylinders too):
//  * the deepest contact point's depth is the sampled depth: never below it (by more than 1e-9 of
//    the bounding radius: where the body's surface matches the wall's curvature the depth is flat
//    to 1e-11 R over a tenth of R, and the iteration stops somewhere on that plateau) and above it
//    by at most the sampling's error, 1e-3 R; no contact when the sampled body is clear;
//  * every contact's normal is the surface normal under its point (within 1e-9: the iteration's
//    fixed point), its point minus half the overlap lies on the body's surface (but for the convex
//    side's deepest point of a rod, at a cylinder's rim, on a spherocylinder's end sphere), at the
//    depth of its overlap (that deepest point: its depth less the chord of the ends' overlaps at
//    its axial offset, the tent of rigid_convex_side_touches.h), and where one
//    contact is clearly the deepest and the deepest sample unique (no sample half a bounding radius
//    away within 1e-2 R of its depth) its normal is the one under the deepest sample within 2e-2
//    rad (the samples' spacing over the wall's radius of curvature).
template <class Shape>
void check_cone_against_samples(const Shape& shape, const ConeWall& w, int poses, std::uint64_t seed) {
  const std::vector<Vec3> body = samples(shape);
  const double R = shape.bounding_radius();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double sa = w.a1 - w.a0, sr = w.r1 - w.r0, len = std::hypot(sa, sr);
  double worst_excess = 0.0, worst_normal = 0.0, narrow_seconds = 0.0;
  int touching = 0;
  for (int pose = 0; pose < poses; ++pose) {
    // A point of the face away from its rims, and the body on one side of it.
    const double t = 0.25 + 0.5 * u(rng), phi = 2 * pi * u(rng);
    const Vec3 e = std::cos(phi) * w.any_perpendicular() + std::sin(phi) * cross(w.axis, w.any_perpendicular());
    const Vec3 q = w.base + (w.a0 + t * sa) * w.axis + (w.r0 + t * sr) * e;
    const Vec3 n_in = (sr / len) * w.axis + (-sa / len) * e;  // towards the axis side for a rising meridian
    const double side = u(rng) < 0.5 ? 1.0 : -1.0;
    Quaternion qb = random_orientation(rng);
    if (pose % 4 == 1) qb = turning_axis_onto(w.axis);  // lying along a cylinder's axis
    if (pose % 4 == 2) qb = turning_axis_onto(e);       // standing across it
    Vec3 centre = q + (side * R * (0.3 + 0.8 * u(rng))) * n_in;
    if (side < 0.0 && pose % 4 == 3) {
      // Lying across the convex side, its axis in the tangent plane, close enough for its middle to
      // touch (a rod across a pillar), the case the rims and ends miss.
      const Vec3 t1 = unit(cross(n_in, w.axis)), t2 = cross(n_in, t1);
      const double psi = 2 * pi * u(rng);
      qb = turning_axis_onto(std::cos(psi) * t1 + std::sin(psi) * t2);
      centre = q - (shape.radius * (0.3 + 0.65 * u(rng))) * n_in;
    }
    const bool convex = ConeSide(w, side).nr > 0.0;
    const shapes::ShapeContact* deepest_contact = nullptr;
    std::vector<Contact> cs;
    const auto t0 = std::chrono::steady_clock::now();
    rigid_touches(w, shape.posed(centre, qb), R, [&](int k, const shapes::ShapeContact& c) { cs.push_back({k, c}); });
    narrow_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // The reference from the samples.
    const auto foot = [&](const Vec3& x, double& gap, double& tf) {
      const Vec3 d = x - w.base;
      const double a = dot(d, w.axis);
      const Vec3 rv = d - a * w.axis;
      const double rho = norm(rv);
      const Vec3 er = (1.0 / rho) * rv;
      const Vec3 n = side * ((sr / len) * w.axis + (-sa / len) * er);
      gap = dot(d - w.r0 * er - w.a0 * w.axis, n);
      tf = ((a - w.a0) * sa + (rho - w.r0) * sr) / (len * len);
      return n;
    };
    // Every fourth sample: spaced by at most 6e-3 of the radius, their depth misses the greatest
    // by about that squared.
    const auto each_sample = [&](auto&& f) {
      for (std::size_t m = 0; m < body.size(); m += 4) {
        const Vec3 x = centre + rotate(qb, body[m]);
        double gap, tf;
        const Vec3 n = foot(x, gap, tf);
        if (tf >= 0.0 && tf <= 1.0) f(x, -gap, n);
      }
    };
    double sampled = -std::numeric_limits<double>::infinity();
    Vec3 sampled_normal, sampled_at;
    each_sample([&](const Vec3& x, double depth, const Vec3& n) {
      if (depth > sampled) sampled = depth, sampled_normal = n, sampled_at = x;
    });
    // The deepest point is unique when every sample half a bounding radius away from it is
    // shallower by 1e-2 R.
    bool unique = true;
    each_sample([&](const Vec3& x, double depth, const Vec3&) {
      if (norm(x - sampled_at) > 0.5 * R && depth > sampled - 1e-2 * R) unique = false;
    });
    // On the convex side a cylinder's or a spherocylinder's deepest point x(s*) - r n may lie on its
    // side, with the tent's overlap: its depth less the chord of the ends' (features tent + 1 at +h
    // and tent + 2 at -h) at its axial offset s*.
    const int tent = has_convex_side_contacts<decltype(shape.posed(centre, qb))> && convex
                         ? shapes::half_space_contact_slots(shape.posed(centre, qb)) + 2
                         : -1;
    double end_overlap[2] = {0.0, 0.0};
    for (const Contact& c : cs)
      if (tent >= 0 && (c.feature == tent + 1 || c.feature == tent + 2)) end_overlap[c.feature - tent - 1] = c.c.overlap;
    const auto chord = [&](double s_star) {
      const double h = axis_half_length(shape);
      return (end_overlap[1] * (h - s_star) + end_overlap[0] * (h + s_star)) / (2 * h);
    };
    double deepest = -std::numeric_limits<double>::infinity(), second = 0.0;  // of the contact points' depths
    for (const Contact& c : cs) {
      ASSERT_TRUE(std::isfinite(c.c.overlap) && std::isfinite(norm(c.c.point)) && !std::isnan(c.c.r_eff));
      ASSERT_GT(c.c.overlap, 0.0);
      const Vec3 on_surface = c.c.point - (0.5 * c.c.overlap) * c.c.normal;
      double gap, tf;
      EXPECT_LT(norm(foot(on_surface, gap, tf) - c.c.normal), 1e-9) << "pose " << pose;
      const Vec3 local = rotate_inverse(qb, on_surface - centre);
      const double depth = -gap;
      EXPECT_NEAR(c.feature == tent ? depth - chord(local.z) : depth, c.c.overlap, 1e-9 * R) << "pose " << pose;
      EXPECT_LT(c.feature == tent ? surface_distance(shape, local) : contact_point_distance(shape, local), 1e-9 * R)
          << "pose " << pose;
      if (depth > deepest) second = std::max(second, deepest), deepest = depth, deepest_contact = &c.c;
      else second = std::max(second, depth);
    }
    if (cs.empty()) {
      EXPECT_LT(sampled, 1e-3 * R) << "pose " << pose << ": the sampled body is behind the wall";
      continue;
    }
    ++touching;
    EXPECT_GE(deepest, sampled - 1e-9 * R) << "pose " << pose;
    EXPECT_LE(deepest, sampled + 1e-3 * R) << "pose " << pose;
    worst_excess = std::max(worst_excess, (deepest - sampled) / R);
    if (unique && second < 0.5 * deepest) {
      const double angle = norm(deepest_contact->normal - sampled_normal);
      EXPECT_LT(angle, 2e-2) << "pose " << pose;
      worst_normal = std::max(worst_normal, angle);
    }
  }
  EXPECT_GT(touching, poses / 4);  // not vacuous
  ::testing::Test::RecordProperty("worst_excess_over_bounding_radius", std::to_string(worst_excess));
  ::testing::Test::RecordProperty("worst_normal_angle", std::to_string(worst_normal));
  ::testing::Test::RecordProperty(std::string(Shape::name) + "_microseconds_per_call", std::to_string(1e6 * narrow_seconds / poses));
}

// Walls of radius 3 to 5 bounding radii: a horizontal cylinder, a cone of half-angle 30 degrees
// (a hopper's), and a flat ring, each touched from both sides (the convex one: the outside of the
// cylinder and the cone, rigid_convex_side_touches.h for cylinders and spherocylinders).
std::vector<ConeWall> cone_cases(double R) {
  const Vec3 axis = unit(Vec3{0.3, 1.0, -0.2});
  return {cylinder_wall({1e-4, 0, 0}, axis, 4 * R, 10 * R),
          ConeWall{{0, 2e-4, 0}, axis, 0.0, 3 * R, 8 * R, 3 * R + 8 * R * std::tan(pi / 6)},
          ConeWall{{0, 0, 1e-4}, axis, 0.0, 2 * R, 0.0, 8 * R}};
}

template <class Shape>
void check_cone_walls(const Shape& shape, std::uint64_t seed) {
  for (const ConeWall& w : cone_cases(shape.bounding_radius())) check_cone_against_samples(shape, w, 24, seed++);
}

TEST(RigidConeContacts, CylindersAgreeWithSampledSurfaces) {
  check_cone_walls(CylinderBody::from_equivalent_diameter(d_eq, 3.0), 51);
  check_cone_walls(CylinderBody::from_equivalent_diameter(d_eq, 0.4), 54);
}
TEST(RigidConeContacts, SpherocylinderAgreesWithSampledSurfaces) {
  check_cone_walls(SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0), 57);
}
TEST(RigidConeContacts, GluedSphereRodAgreesWithSampledSurfaces) {
  check_cone_walls(GluedSphereRodBody::from_equivalent_diameter(d_eq, 3.0, 4), 60);
}
TEST(RigidConeContacts, SuperquadricsAgreeWithSampledSurfaces) {
  check_cone_walls(SuperquadricBody::from_equivalent_diameter(d_eq, 1.5, 2.0), 63);
  check_cone_walls(SuperquadricBody::from_equivalent_diameter(d_eq, 0.6, 4.0), 66);
}

// A rod lying along a generator of a convex wall, 1% of its radius deep: the top line y = 0 along x
// of a horizontal pillar (the outside of a cylinder of radius 4 R along x) and of a cone's outside
// (half-angle 30 degrees, its axis tilted down from x by as much, the apex 10 R back along x). Along
// the generator the depth is flat; the rod is held, as on a plane, at both ends (two contacts, no
// moment about its centre), not at one of them chosen by round-off; turned by 1e-9 rad about a
// random axis (onto the pillar's slope, across it, about the normal) the Hertz load and its moment
// change by O(1e-9), not by a jump; and turned about the normal by up to 0.6 rad in 600 steps,
// onto a crossing where the deepest point alone touches, no step changes them by more than 2% of
// the load (the tent grows from nothing as the ends lift).
std::vector<ConeWall> generator_walls(double R) {
  const double alpha = pi / 6, along = 10 * R;
  const Vec3 axis{std::cos(alpha), -std::sin(alpha), 0};
  return {cylinder_wall({-6 * R, -4 * R, 0}, {1, 0, 0}, 4 * R, 12 * R, ConeWall::Side::outside),
          ConeWall{{-along, 0, 0}, axis, (along - 4 * R) * std::cos(alpha), (along - 4 * R) * std::sin(alpha),
                   (along + 4 * R) * std::cos(alpha), (along + 4 * R) * std::sin(alpha), ConeWall::Side::outside}};
}

template <class Shape>
void check_continuous_along_a_generator(const Shape& shape, const ConeWall& w) {
  const double R = shape.bounding_radius();
  const Vec3 centre{0, 0.99 * shape.radius, 0};
  const Quaternion along = turning_axis_onto({1, 0, 0});
  const auto contacts = [&](const Quaternion& q) {
    std::vector<Contact> cs;
    rigid_touches(w, shape.posed(centre, q), R, [&](int k, const shapes::ShapeContact& c) { cs.push_back({k, c}); });
    return cs;
  };
  const std::vector<Contact> flat = contacts(along);
  ASSERT_EQ(flat.size(), 2u) << Shape::name;
  const Load reference = load(flat, centre);
  const double scale = reference.force * R;
  EXPECT_LT(norm(reference.moment), 1e-12 * scale) << Shape::name;
  std::mt19937_64 rng(13);
  for (int k = 0; k < 50; ++k) {
    const Quaternion turned = quaternion_from_axis_angle(random_direction(rng), 1e-9) * along;
    const Load l = load(contacts(turned), centre);
    EXPECT_NEAR(l.force, reference.force, 1e-6 * reference.force) << Shape::name;
    EXPECT_LT(norm(l.moment - reference.moment), 1e-6 * scale) << Shape::name;
  }
  Load last = reference;
  double worst = 0.0;
  for (int k = 1; k <= 600; ++k) {
    const Load l = load(contacts(quaternion_from_axis_angle({0, 1, 0}, 1e-3 * k) * along), centre);
    worst = std::max({worst, std::abs(l.force - last.force) / reference.force, norm(l.moment - last.moment) / scale});
    last = l;
  }
  EXPECT_LT(worst, 2e-2) << Shape::name;
  EXPECT_EQ(contacts(quaternion_from_axis_angle({0, 1, 0}, 0.6) * along).size(), 1u) << Shape::name << ": crossing";
}

TEST(RigidConeContacts, RodAlongAGeneratorOfTheConvexSideIsHeldAtBothEnds) {
  const auto rod = CylinderBody::from_equivalent_diameter(d_eq, 3.0);
  const auto capsule = SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0);
  for (const ConeWall& w : generator_walls(rod.bounding_radius())) check_continuous_along_a_generator(rod, w);
  for (const ConeWall& w : generator_walls(capsule.bounding_radius())) check_continuous_along_a_generator(capsule, w);
}

// ---- mesh corners (shapes/vertex_contact.h) ---------------------------------------------------
//
// A closed cube of 12 triangles and a body pushed onto its corner v = (+h, +h, +h) along a random
// direction u0 inside the corner's normal cone (the octant u > 0), by 1% to 10% of its smallest
// dimension. The reference: the least of delta(u) = h_B(-u) + v . u over the octant, by a scan of
// 4e4 directions, the best 8 of them refined by four local scans each (41 x 41 directions 1e-3,
// 1e-4, 1e-5 and 1e-6 rad apart).
// Where its minimiser lies inside the octant (every component above 1e-3) the corner must carry a
// contact whose normal lies inside the octant, along which the body clears the whole cube by
// exactly the contact's overlap (1e-12 R), and whose overlap is not above the reference by more
// than 1e-12 R: the narrow phase finds a direction at least as good as the brute force's (on a
// cylinder's kinked delta sometimes a better one). Where the minimiser lies on the boundary (an
// edge or a face carries it), no corner contact deeper than the reference by more than 1e-6 R.
template <class Shape>
void check_corner(const Shape& shape, std::uint64_t seed) {
  const double R = shape.bounding_radius(), h = 3 * R;
  std::vector<Vec3> corners;
  for (int k = 0; k < 8; ++k) corners.push_back({k & 1 ? h : -h, k & 2 ? h : -h, k & 4 ? h : -h});
  const auto quad = [&](int a, int b, int c, int d) {
    return std::vector<std::array<Vec3, 3>>{{corners[a], corners[b], corners[c]}, {corners[a], corners[c], corners[d]}};
  };
  std::vector<std::array<Vec3, 3>> soup;
  for (const auto& q : {quad(0, 2, 3, 1), quad(4, 5, 7, 6), quad(0, 1, 5, 4), quad(2, 6, 7, 3), quad(0, 4, 6, 2), quad(1, 3, 7, 5)})
    soup.insert(soup.end(), q.begin(), q.end());
  const MeshWall mesh(weld(soup), R);
  const Vec3 v{h, h, h};
  const auto cube_support = [&](const Vec3& u) {
    double best = -std::numeric_limits<double>::infinity();
    for (const Vec3& c : corners) best = std::max(best, dot(c, u));
    return best;
  };
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u01(0, 1);
  const int slots = shapes::half_space_contact_slots(shape.posed({}, {}));
  const int edge_slots = shapes::edge_contact_slots(shape.posed({}, {}));
  const std::uint32_t stride = mesh_feature_stride(slots, edge_slots);
  int inside = 0;
  for (int pose = 0; pose < 30; ++pose) {
    Vec3 u0;
    do u0 = unit(Vec3{1, 1, 1} + 1.2 * random_direction(rng));
    while (!(u0.x > 0.1 && u0.y > 0.1 && u0.z > 0.1));
    const Quaternion q = random_orientation(rng);
    const double depth = shape.smallest_dimension() * (0.01 + 0.09 * u01(rng));
    const Vec3 centre = v - depth * u0 - shapes::support(shape.posed({}, q), -1.0 * u0).point;
    const auto posed = shape.posed(centre, q);
    const auto delta = [&](const Vec3& u) { return shapes::support(posed, -1.0 * u).value + dot(v, u); };
    const auto in_octant = [](const Vec3& u) { return u.x >= 0 && u.y >= 0 && u.z >= 0; };
    std::vector<std::pair<double, Vec3>> scanned;
    const int n_scan = 40000;
    for (int k = 0; k < n_scan; ++k) {  // a Fibonacci sphere
      const double z = 1.0 - (2.0 * k + 1.0) / n_scan, r = std::sqrt(1.0 - z * z), phi = k * pi * (3.0 - std::sqrt(5.0));
      const Vec3 u{r * std::cos(phi), r * std::sin(phi), z};
      if (in_octant(u)) scanned.push_back({delta(u), u});
    }
    std::partial_sort(scanned.begin(), scanned.begin() + 8, scanned.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    double reference = std::numeric_limits<double>::infinity();
    Vec3 best_u;
    for (int start = 0; start < 8; ++start) {  // refined from each of the 8 best
      auto [least, at] = scanned[std::size_t(start)];
      for (double spacing : {1e-3, 1e-4, 1e-5, 1e-6}) {
        const Vec3 t1 = shapes::perpendicular_to(at), t2 = cross(at, t1), around = at;
        for (int i = -20; i <= 20; ++i)
          for (int j = -20; j <= 20; ++j) {
            const Vec3 u = unit(around + (spacing * i) * t1 + (spacing * j) * t2);
            if (!in_octant(u)) continue;
            if (const double o = delta(u); o < least) least = o, at = u;
          }
      }
      if (least < reference) reference = least, best_u = at;
    }
    std::vector<Contact> cs;
    rigid_touches(mesh, posed, R, [&](std::uint32_t f, const shapes::ShapeContact& c) {
      ASSERT_TRUE(std::isfinite(c.overlap) && std::isfinite(norm(c.point)) && std::isfinite(norm(c.normal)));
      if (f % stride >= std::uint32_t(slots + 3 * edge_slots)) cs.push_back({int(f), c});
    });
    ASSERT_LE(cs.size(), 1u) << Shape::name << " pose " << pose;  // the corner once
    const bool interior = best_u.x > 1e-3 && best_u.y > 1e-3 && best_u.z > 1e-3;
    if (!interior) {
      if (!cs.empty()) {
        EXPECT_LE(cs[0].c.overlap, reference + 1e-6 * R) << Shape::name << " pose " << pose;
      }
      continue;
    }
    ++inside;
    ASSERT_EQ(cs.size(), 1u) << Shape::name << " pose " << pose;
    const shapes::ShapeContact& c = cs[0].c;
    EXPECT_LE(c.overlap, reference + 1e-12 * R) << Shape::name << " pose " << pose;
    EXPECT_TRUE(c.normal.x > 0 && c.normal.y > 0 && c.normal.z > 0) << Shape::name << " pose " << pose;
    EXPECT_NEAR(shapes::support(posed, -1.0 * c.normal).value + cube_support(c.normal), c.overlap, 1e-12 * R)
        << Shape::name << " pose " << pose;
  }
  EXPECT_GE(inside, 8) << Shape::name;  // not vacuous (measured 10 of 30 for cylinders, 30 for the others)
}

TEST(RigidMeshContacts, ConvexCornerIsTheLeastSeparation) {
  check_each_shape([](const auto& shape, std::uint64_t seed) { check_corner(shape, seed); }, 70);
}

}  // namespace
}  // namespace bagnold::dem
