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
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <type_traits>
#include <vector>

#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/shapes/edge_contact.h"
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
  return x;  // (the side lies between the caps' samples: no point of it is deeper than both ends)
}

std::vector<Vec3> samples(const GluedSphereRodBody& s) {
  std::vector<Vec3> x;
  const shapes::SphereChain chain = s.posed({}, {});
  for (int k = 0; k < s.count; ++k) add_sphere(x, chain.sphere_centre(k), s.radius, 300);
  return x;
}

std::vector<Vec3> samples(const SuperquadricBody& s) {
  std::vector<Vec3> x;
  const Vec3 a = s.half_axes();
  const double n = s.blockiness;
  const int m = 500;
  for (int i = 0; i <= m; ++i) {
    const double theta = pi * i / m;
    for (int j = 0; j < 2 * m; ++j) {
      const double phi = pi * j / m;
      const Vec3 d{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
      const double g = std::pow(std::pow(std::abs(d.x / a.x), n) + std::pow(std::abs(d.y / a.y), n) +
                                    std::pow(std::abs(d.z / a.z), n),
                                1.0 / n);
      x.push_back((1.0 / g) * d);
    }
  }
  return x;
}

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
  else return surface_distance(s, x);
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
  const Quaternion flat = [&] {  // body axis e_z onto lying_axis
    const Vec3 ez{0, 0, 1};
    const Vec3 k = cross(ez, lying_axis);
    if (norm(k) < 1e-12) return dot(ez, lying_axis) > 0 ? Quaternion{1, 0, 0, 0} : quaternion_from_axis_angle({1, 0, 0}, pi);
    return quaternion_from_axis_angle(unit(k), std::acos(std::clamp(dot(ez, lying_axis), -1.0, 1.0)));
  }();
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
    for (std::size_t k = 0; k < on_plane.size(); ++k) {
      const auto match = std::find_if(on_mesh.begin(), on_mesh.end(), [&](const Contact& m) { return m.feature % (slots + 3) == on_plane[k].feature; });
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
    rigid_touches(w, rod.posed(centre, lying), R, rod.smallest_dimension(), [&](int, const shapes::ShapeContact&) { ++n; });
    return n;
  };
  EXPECT_EQ(touches(RectangleWall{{0, 0, 0}, {2 * R, 0, 0}, {0, 0, 2 * R}}), 2);        // both rims over it
  EXPECT_EQ(touches(RectangleWall{{R, 0, 0}, {R, 0, 0}, {0, 0, 2 * R}}), 1);            // one end over it
  EXPECT_EQ(touches(RectangleWall{{0, 0, 0}, {2 * R, 0, 0}, {0, 0, 0.1 * R}}), 2);      // a strip under it
  EXPECT_EQ(touches(RectangleWall{{0, 0, 3 * R}, {2 * R, 0, 0}, {0, 0, 0.5 * R}}), 0);  // beside it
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
  check_support(CylinderBody::from_equivalent_diameter(d_eq, 3.0), 31);
  check_support(CylinderBody::from_equivalent_diameter(d_eq, 0.4), 32);
  check_support(SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0), 33);
  check_support(GluedSphereRodBody::from_equivalent_diameter(d_eq, 3.0, 4), 34);
  check_support(SuperquadricBody::from_equivalent_diameter(d_eq, 1.5, 4.0), 35);
}

// A body hanging over the edge x = 0 of the half-plane sheet x < 0 (the rectangle's edge, the
// sheet's normal +y): the edge contact's overlap is the minimum over the edge's cone of
// h_B(-u) + v . u, here found by a scan of 2e4 directions (never below the narrow phase's, and
// above it by at most the scan's resolution), and where the body's deepest point
// crosses the edge the face contact hands over to it: their deepest overlap is continuous.
template <class Shape>
void check_edge(const Shape& shape, std::uint64_t seed) {
  const double R = shape.bounding_radius();
  const RectangleWall sheet{{-10 * R, 0, 0}, {10 * R, 0, 0}, {0, 0, 10 * R}};  // x in [-20R, 0]
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  int edges = 0;
  for (int pose = 0; pose < 100; ++pose) {
    const Quaternion q = random_orientation(rng);
    const Vec3 centre{R * (u(rng) - 0.2), R * (0.2 + 0.8 * u(rng)), 0.0};
    double deepest_edge = 0.0;
    int n_edge = 0;
    rigid_touches(sheet, shape.posed(centre, q), R, shape.smallest_dimension(), [&](int k, const shapes::ShapeContact& c) {
      ASSERT_TRUE(std::isfinite(c.overlap) && std::isfinite(norm(c.point)) && std::isfinite(norm(c.normal)));
      if (k >= shapes::half_space_contact_slots(shape.posed(centre, q))) deepest_edge = std::max(deepest_edge, c.overlap), ++n_edge;
    });
    if (n_edge == 0) continue;
    ++edges;
    double scanned = std::numeric_limits<double>::infinity();
    for (int j = 0; j <= 20000; ++j) {
      const double theta = std::numbers::pi * j / 20000;
      const Vec3 dir{std::sin(theta), std::cos(theta), 0.0};
      scanned = std::min(scanned, shapes::support(shape.posed(centre, q), -1.0 * dir).value);
    }
    // The scan's directions are pi / 2e4 apart: its minimum is above the cone's by at most about
    // that times the lever R (a kinked minimum), 1.6e-4 R.
    EXPECT_LE(deepest_edge, scanned + 1e-12 * R) << "pose " << pose;
    EXPECT_GE(deepest_edge, scanned - 2e-4 * R) << "pose " << pose;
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
    rigid_touches(sheet, shape.posed(c, q), R, shape.smallest_dimension(), [&](int, const shapes::ShapeContact& contact) { deepest = std::max(deepest, contact.overlap); });
    if (previous >= 0.0) EXPECT_NEAR(deepest, previous, 1e-4 * R) << k;
    previous = deepest;
  }
}

TEST(RigidEdgeContacts, EdgeContactIsTheConesMinimumAndTakesOverFromTheFace) {
  check_edge(CylinderBody::from_equivalent_diameter(d_eq, 3.0), 41);
  check_edge(CylinderBody::from_equivalent_diameter(d_eq, 0.4), 42);
  check_edge(SpherocylinderBody::from_equivalent_diameter(d_eq, 3.0), 43);
  check_edge(GluedSphereRodBody::from_equivalent_diameter(d_eq, 3.0, 4), 44);
  check_edge(SuperquadricBody::from_equivalent_diameter(d_eq, 1.5, 4.0), 45);
}

}  // namespace
}  // namespace bagnold::dem
