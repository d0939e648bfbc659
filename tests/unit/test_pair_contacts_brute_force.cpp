// Every convex shape pair's narrow phase against a brute-force reference on random poses, the
// degenerate ones included (parallel, antiparallel and perpendicular axes, coincident centres, an
// edge or a side placed exactly on a face and just through it). (Glued-sphere rods are checked
// against every sphere pair on 1e5 poses in test_glued_sphere_rods.cpp.)
//
// The reference. For convex bodies i and j the shortest translation of i that separates them, or
// minus their distance when apart, is the minimum over unit directions m of the support sum
//   G(m) = h_i(-m) + h_j(m),     h(m) = max over the body of m . x,
// (the signed distance of the origin to the boundary of the Minkowski difference j - i, whose
// support function G is), attained at the normal m = n from j to i. G is found by brute force: a
// Fibonacci lattice of directions, then, around the best few lattice points (G may have several
// local minima), grids that halve until their spacing is 1e-10 rad. No derivative, no
// feature logic: only the support functions, which are one line per shape.
//
// Asserted, with the size s = the sum of the bodies' bounding radii:
//  * exact narrow phases (sphere, spherocylinder and cylinder pairs): the reported normal attains
//    the reported overlap, |G(n) - overlap| <= 1e-9 s, and no direction the search visits gives
//    less, G >= overlap - 1e-9 s: the overlap is the minimum of G and n a minimiser. (The local
//    grids stall in the narrow V-shaped valleys that the kinks of the supports make, e.g. along a
//    side, so a search may stop above the minimum; that is no error of the narrow phase, and is
//    recorded as the worst search excess.) Where the search reached the result (within 1e-9 s)
//    and its minimiser is unique, the normals agree within 1e-4 rad, or G is flat between them
//    (within 2e-9 s of the minimum 1e-4 rad from the search's towards the reported normal: both
//    are minimisers, the direction is not determined to 1e-4 rad there);
//  * the superquadric pair (midway point, superquadric_superquadric.h), which defines its normal
//    and overlap by the bodies scaled about their centres rather than by the shortest
//    translation: against its own definition, exactly (a duality certificate from the support
//    functions, and the chord by bisection), and against the shortest translation where the two
//    agree (see MidwayTally below, where the measured difference is given);
//  * nothing is NaN or infinite (r_eff may be +infinity for conformal contacts).
// BAGNOLD_BRUTE_FORCE_POSES poses per pair: 1e3 in the unit test, 1e5 in the validation one (which
// also names the suite, BAGNOLD_BRUTE_FORCE_SUITE, so that the two binaries' ctest names differ).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bagnold/dem/quaternion.h"
#include "bagnold/dem/shapes/cylinder_cylinder.h"
#include "bagnold/dem/shapes/cylinder_geometry.h"
#include "bagnold/dem/shapes/sphere_cylinder.h"
#include "bagnold/dem/shapes/sphere_sphere.h"
#include "bagnold/dem/shapes/sphere_spherocylinder.h"
#include "bagnold/dem/shapes/spherocylinder_spherocylinder.h"
#include "bagnold/dem/shapes/superquadric_superquadric.h"

#ifndef BAGNOLD_BRUTE_FORCE_POSES
#define BAGNOLD_BRUTE_FORCE_POSES 1000
#define BAGNOLD_BRUTE_FORCE_SUITE PairContactsBruteForce
#endif

namespace bagnold::dem::shapes {
namespace {

constexpr double pi = std::numbers::pi;
constexpr int poses = BAGNOLD_BRUTE_FORCE_POSES;

Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

std::string scientific(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3e", value);
  return text;
}

// ---- support functions ------------------------------------------------------------------------

double support(const Sphere& s, const Vec3& m) { return dot(s.centre, m) + s.radius; }
double support(const Spherocylinder& s, const Vec3& m) {
  return dot(s.centre, m) + s.half_length * std::abs(dot(s.axis, m)) + s.radius;
}
double support(const Cylinder& c, const Vec3& m) { return cylinder_support(c, m); }
// |x/a|^n + ... <= 1: h(m) = (sum |a_k m_k|^q)^(1/q) in the body frame, q = n / (n - 1).
double support(const Superquadric& s, const Vec3& m) {
  const Vec3 b = rotate_inverse(s.orientation, m);
  const double q = s.blockiness / (s.blockiness - 1.0);
  const double sum = std::pow(std::abs(s.half_axes.x * b.x), q) + std::pow(std::abs(s.half_axes.y * b.y), q) +
                     std::pow(std::abs(s.half_axes.z * b.z), q);
  return dot(s.centre, m) + std::pow(sum, 1.0 / q);
}

double bounding_radius(const Sphere& s) { return s.radius; }
double bounding_radius(const Spherocylinder& s) { return s.half_length + s.radius; }
double bounding_radius(const Cylinder& c) { return std::hypot(c.half_length, c.radius); }
double bounding_radius(const Superquadric& s) { return norm(s.half_axes); }

// The body's own axis: the face normal of a cylinder, e_z of a superquadric's body frame.
Vec3 body_axis(const Sphere&) { return {0, 0, 1}; }
Vec3 body_axis(const Spherocylinder& s) { return s.axis; }
Vec3 body_axis(const Cylinder& c) { return c.axis; }
Vec3 body_axis(const Superquadric& s) { return rotate(s.orientation, {0, 0, 1}); }

// ---- the brute-force minimum of G -------------------------------------------------------------

struct Minimum {
  double value;
  Vec3 direction;
  bool unique;  // no lattice direction far from the minimiser comes close to its value
};

Minimum brute_force_minimum(const std::function<double(const Vec3&)>& G, double size) {
  static const std::vector<Vec3> lattice = [] {
    std::vector<Vec3> l;
    const int n = 4000;
    const double golden_angle = pi * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < n; ++k) {
      const double z = 1.0 - (2.0 * k + 1.0) / n, rho = std::sqrt(1.0 - z * z);
      l.push_back({rho * std::cos(golden_angle * k), rho * std::sin(golden_angle * k), z});
    }
    return l;
  }();
  std::vector<std::pair<double, Vec3>> values;
  for (const Vec3& m : lattice) values.emplace_back(G(m), m);
  std::sort(values.begin(), values.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  // Refine around the best lattice points that are not neighbours of a better one: 7 x 7 grids in
  // the tangent plane, recentred on their best point, halving and turning by 1 rad from one to the
  // next (so that a narrow valley of G oblique to one grid is not oblique to all).
  std::vector<Vec3> seeds;
  for (const auto& [value, m] : values) {
    if (seeds.size() == 6) break;
    if (std::none_of(seeds.begin(), seeds.end(), [&](const Vec3& s) { return dot(s, m) > std::cos(0.2); })) seeds.push_back(m);
  }
  std::vector<std::pair<double, Vec3>> refined;
  for (Vec3 m : seeds) {
    double value = G(m), turn = 0.0;
    for (double step = 0.06; step > 1e-10; step *= 0.5, turn += 1.0) {
      const Vec3 a = unit(cross(m, std::abs(m.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0})), b = cross(m, a);
      const Vec3 e1 = std::cos(turn) * a + std::sin(turn) * b, e2 = cross(m, e1);
      const Vec3 centre = m;
      for (int p = -3; p <= 3; ++p)
        for (int q = -3; q <= 3; ++q) {
          const Vec3 trial = unit(centre + (p * step) * e1 + (q * step) * e2);
          const double g = G(trial);
          if (g < value) value = g, m = trial;
        }
    }
    refined.emplace_back(value, m);
  }
  const auto best = *std::min_element(refined.begin(), refined.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Minimum minimum{best.first, best.second, true};
  // Unique: no other basin's minimum more than 0.1 rad away (nor the opposite direction, for
  // centrally symmetric pairs) comes within 1e-6 s of it.
  for (const auto& [value, m] : refined)
    if (dot(m, minimum.direction) < std::cos(0.1) && value < minimum.value + 1e-6 * size) minimum.unique = false;
  if (G(-1.0 * minimum.direction) < minimum.value + 1e-6 * size) minimum.unique = false;
  return minimum;
}

// ---- random poses -----------------------------------------------------------------------------

struct PoseSampler {
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  explicit PoseSampler(unsigned seed) : rng(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * 0.5 * (1.0 + u(rng)); }
  Vec3 direction() {
    while (true) {
      const Vec3 v{u(rng), u(rng), u(rng)};
      if (norm2(v) > 1e-4 && norm2(v) <= 1.0) return unit(v);
    }
  }
  Quaternion rotation() { return quaternion_from_axis_angle(direction(), pi * u(rng)); }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }

  Sphere sphere() { return {{}, uniform(0.25, 0.5)}; }
  Spherocylinder spherocylinder() {
    const double r = uniform(0.25, 0.5);
    return {{}, direction(), 0.5 * (log_uniform(1.0, 6.0) - 1.0) * 2.0 * r, r};
  }
  Cylinder cylinder() {
    const double r = uniform(0.25, 0.5);
    return {{}, direction(), log_uniform(0.25, 6.0) * r, r};
  }
  Superquadric superquadric() {
    const double r = uniform(0.25, 0.5);
    return {{}, rotation(), {r, r, log_uniform(0.5, 3.0) * r}, uniform(2.0, 10.0)};
  }
};

void set_axis(Sphere&, const Vec3&) {}
void set_axis(Spherocylinder& s, const Vec3& a) { s.axis = a; }
void set_axis(Cylinder& c, const Vec3& a) { c.axis = a; }
void set_axis(Superquadric& s, const Vec3& a) {  // the rotation taking e_z to a
  const Vec3 z{0, 0, 1};
  const double c = std::clamp(dot(z, a), -1.0, 1.0);
  const Vec3 w = cross(z, a);
  s.orientation = norm(w) < 1e-12 ? (c > 0 ? Quaternion{1, 0, 0, 0} : Quaternion{0, 1, 0, 0})
                                  : quaternion_from_axis_angle(unit(w), std::acos(c));
}
void translate(auto& body, const Vec3& shift) { body.centre += shift; }

// Pose k of a pair: i at the origin, j near it; of every 16 poses, 0-7 are degenerate:
// j's axis parallel, antiparallel or perpendicular to i's, coincident centres, and j placed
// against i's face plane (the plane perpendicular to i's axis through i's extreme point; a
// cylinder's face) exactly touching it or 1e-3 s through it, tilted (an edge or a cap on the face)
// or lying flat on it (j's axis perpendicular to i's: a side on the face).
template <class I, class J>
void place(int k, PoseSampler& p, I& i, J& j) {
  const double size = bounding_radius(i) + bounding_radius(j);
  translate(j, (0.9 * size * std::abs(p.u(p.rng))) * p.direction());
  const Vec3 a = body_axis(i);
  switch (k % 16) {
    case 0: set_axis(j, a); break;
    case 1: set_axis(j, -1.0 * a); break;
    case 2: set_axis(j, unit(cross(a, p.direction()))); break;
    case 3: j.centre = i.centre; break;
    case 4: case 5: case 6: case 7: {
      if (k % 16 >= 6) set_axis(j, unit(cross(a, p.direction())));
      const Vec3 lateral = unit(cross(a, p.direction()));
      j.centre = i.centre + (0.5 * bounding_radius(i) * std::abs(p.u(p.rng))) * lateral;
      // j on the far side of i's face plane, then moved along a until G(-a) = h_i(a) + h_j(-a) = depth
      const double depth = (k % 2 == 0) ? 0.0 : 1e-3 * size;
      translate(j, (support(i, a) + support(j, -1.0 * a) - depth) * a);
      break;
    }
    default: break;
  }
}

bool finite(const ShapeContact& c) {
  return std::isfinite(c.overlap) && std::isfinite(c.normal.x) && std::isfinite(c.normal.y) && std::isfinite(c.normal.z) &&
         std::isfinite(c.point.x) && std::isfinite(c.point.y) && std::isfinite(c.point.z) && !std::isnan(c.r_eff);
}

struct Tally {
  int not_finite = 0, not_attained = 0, below = 0, converged = 0, normal_off = 0, unique = 0, touching = 0;
  double worst_attainment = 0.0, worst_below = 0.0, worst_search_excess = 0.0, worst_angle = 0.0;
  void record(const std::string& pair) const {
    testing::Test::RecordProperty(pair + "_touching", touching);
    testing::Test::RecordProperty(pair + "_searches_reaching_the_result", converged);
    testing::Test::RecordProperty(pair + "_unique_minimisers_compared", unique);
    testing::Test::RecordProperty(pair + "_worst_attainment_error", scientific(worst_attainment));
    testing::Test::RecordProperty(pair + "_worst_search_below_result", scientific(worst_below));
    testing::Test::RecordProperty(pair + "_worst_search_above_result", scientific(worst_search_excess));
    testing::Test::RecordProperty(pair + "_worst_normal_angle", scientific(worst_angle));
  }
};

// An exact narrow phase against the brute-force minimum of G.
template <class I, class J, class Contact>
Tally check_exact_pair(unsigned seed, I (PoseSampler::*make_i)(), J (PoseSampler::*make_j)(), Contact contact) {
  PoseSampler p(seed);
  Tally t;
  for (int k = 0; k < poses; ++k) {
    I i = (p.*make_i)();
    J j = (p.*make_j)();
    place(k, p, i, j);
    const double size = bounding_radius(i) + bounding_radius(j);
    const auto G = [&](const Vec3& m) { return support(i, -1.0 * m) + support(j, m); };
    const ShapeContact c = contact(i, j);
    if (!finite(c)) { ++t.not_finite; continue; }
    t.touching += c.touching;
    const double attainment = std::abs(G(c.normal) - c.overlap) / size;
    t.worst_attainment = std::max(t.worst_attainment, attainment);
    t.not_attained += attainment > 1e-9;
    const Minimum search = brute_force_minimum(G, size);
    const double below = (c.overlap - search.value) / size;
    t.worst_below = std::max(t.worst_below, below);
    t.below += below > 1e-9;
    t.worst_search_excess = std::max(t.worst_search_excess, -below);
    if (std::abs(below) > 1e-9) continue;  // the search stopped above the minimum (a valley of G)
    ++t.converged;
    if (!search.unique) continue;
    ++t.unique;
    const double angle = std::acos(std::clamp(dot(c.normal, search.direction), -1.0, 1.0));
    t.worst_angle = std::max(t.worst_angle, angle);
    if (angle <= 1e-4) continue;
    // Farther apart, both must be minimisers of a G that is flat between them: within 2e-9 s of
    // the minimum 1e-4 rad from the search's towards the reported normal (G is matched to 1e-9 s,
    // so a flatter minimum does not fix its direction to 1e-4 rad).
    const Vec3 towards = unit(c.normal - dot(c.normal, search.direction) * search.direction);
    t.normal_off += G(unit(search.direction + 1e-4 * towards)) > search.value + 2e-9 * size;
  }
  return t;
}

void expect_exact(const Tally& t, const std::string& pair) {
  t.record(pair);
  EXPECT_EQ(t.not_finite, 0) << pair;
  EXPECT_EQ(t.not_attained, 0) << pair << ": worst " << t.worst_attainment;
  EXPECT_EQ(t.below, 0) << pair << ": worst " << t.worst_below;
  EXPECT_EQ(t.normal_off, 0) << pair << ": worst " << t.worst_angle;
  EXPECT_GT(t.touching, poses / 4) << pair;
  EXPECT_GT(t.unique, poses / 5) << pair;
}

ShapeContact spheres(const Sphere& i, const Sphere& j) { return sphere_sphere_contact(i, j, {0, 0, 1}); }

TEST(BAGNOLD_BRUTE_FORCE_SUITE, SphereSphere) {
  expect_exact(check_exact_pair(1, &PoseSampler::sphere, &PoseSampler::sphere, spheres), "sphere_sphere");
}

TEST(BAGNOLD_BRUTE_FORCE_SUITE, SphereSpherocylinder) {
  expect_exact(check_exact_pair(2, &PoseSampler::sphere, &PoseSampler::spherocylinder, sphere_spherocylinder_contact),
               "sphere_spherocylinder");
}

TEST(BAGNOLD_BRUTE_FORCE_SUITE, SpherocylinderSpherocylinder) {
  expect_exact(check_exact_pair(3, &PoseSampler::spherocylinder, &PoseSampler::spherocylinder,
                                spherocylinder_spherocylinder_contact),
               "spherocylinder_spherocylinder");
}

TEST(BAGNOLD_BRUTE_FORCE_SUITE, SphereCylinder) {
  expect_exact(check_exact_pair(4, &PoseSampler::sphere, &PoseSampler::cylinder, sphere_cylinder_contact),
               "sphere_cylinder");
}

TEST(BAGNOLD_BRUTE_FORCE_SUITE, CylinderCylinder) {
  const auto contact = [](const Cylinder& i, const Cylinder& j) { return cylinder_cylinder_contact(i, j); };
  expect_exact(check_exact_pair(5, &PoseSampler::cylinder, &PoseSampler::cylinder, contact), "cylinder_cylinder");
}

// ---- the midway point's own definition (superquadric pair) ----------------------------------------

// The gauge g(x) = (|u/a|^n + |v/b|^n + |w/c|^n)^(1/n) of x's body-frame offset (u, v, w): < 1 inside.
double gauge(const Superquadric& s, const Vec3& x) {
  const Vec3 u = rotate_inverse(s.orientation, x - s.centre);
  const double n = s.blockiness;
  return std::pow(std::pow(std::abs(u.x / s.half_axes.x), n) + std::pow(std::abs(u.y / s.half_axes.y), n) +
                      std::pow(std::abs(u.z / s.half_axes.z), n),
                  1.0 / n);
}

// The midway point X (kept in the pair's state, in i's body frame) minimises max(g_i, g_j), the
// factor mu by which both bodies, scaled about their centres, just touch. Its dual is a maximum
// over planes: the scaled bodies mu B_i and mu B_j are apart exactly when a plane of unit normal m
// separates them, m.(c_i - c_j) > mu (h_i(m) + h_j(m)) with h the support about the centre (the
// bodies are centrally symmetric). So for every point x and unit m (weak duality)
//   R(m) = m.(c_i - c_j) / (h_i(m) + h_j(m)) <= mu* <= max(g_i(x), g_j(x)),
// and a reported point and normal whose two sides agree are the midway point and its normal to
// that gap, however they were found (the gap is dimensionless, mu being about 1 at contact).
double midway_duality_gap(const Superquadric& i, const Superquadric& j, const Vec3& x, const Vec3& normal) {
  const double h_i = support(i, normal) - dot(i.centre, normal), h_j = support(j, normal) - dot(j.centre, normal);
  return std::max(gauge(i, x), gauge(j, x)) - dot(normal, i.centre - j.centre) / (h_i + h_j);
}

// The overlap the midway point defines: the chord of the line x + t n between the two surfaces,
// each met by bisection on its gauge (convex along the line, below 1 at x, rising outwards).
double midway_chord(const Superquadric& i, const Superquadric& j, const Vec3& x, const Vec3& normal) {
  const auto exit = [&](const Superquadric& b, const Vec3& direction) {
    double inside = 0.0, outside = 2.0 * bounding_radius(b);
    for (int halving = 0; halving < 80; ++halving) {
      const double t = 0.5 * (inside + outside);
      (gauge(b, x + t * direction) < 1.0 ? inside : outside) = t;
    }
    return 0.5 * (inside + outside);
  };
  return exit(i, -1.0 * normal) + exit(j, normal);
}

// The midway point checked against its own definition (duality gap, chord), and its difference
// from the shortest translation measured. The two definitions differ at finite overlap: the
// midway normal is the common normal of the bodies scaled about their centres, the shortest
// translation's that of the bodies moved, and the chord through X is shorter than the depth along
// the normal when the deepest points lie off the line through X (tilted flat faces). Measured on
// 1e5 poses at overlaps below 2% of s (validation): normals up to 0.128 rad apart and overlaps up
// to 5.9% where n > 4 (the faces flatten, and a small overlap turns the normal far), up to 0.046
// rad and 1.8% where n <= 4 (superquadric_superquadric.h). Asserted, with the worst values recorded:
//  * the midway point and normal close the duality gap to 1e-9 (measured: 6e-11) and the overlap
//    is the chord to 1e-9 s (3e-16 s), wherever a midway point was computed;
//  * against the shortest translation, where n <= 4 (curved enough that the two definitions stay
//    close): overlaps within 5% plus 1e-6 s and unique normals within 0.05 rad;
//  * the contact is found (converged, touching) whenever min G > 1e-6 s;
//  * at coincident centres (the midway point is the common centre, where both gauges vanish) the
//    narrow phase does not report overlapping bodies as converged and apart.
// j is first moved along the narrow phase's own normal to a depth drawn in [-1%, 2%] of s (the
// degenerate poses 4-7 keep theirs).
struct MidwayTally {
  int not_finite = 0, unconverged = 0, missed = 0, checked = 0, unique = 0, coincident_resolved = 0, coincident_silent = 0;
  int gap_off = 0, chord_off = 0, overlap_off = 0, normal_off = 0;
  int certified = 0;  // poses held to the midway point's own definition (the duality gap)
  double worst_gap = 0.0, worst_chord = 0.0;
  double worst_overlap[2] = {0.0, 0.0}, worst_angle[2] = {0.0, 0.0};  // against the shortest translation, n <= 4 and n > 4

  void check(const Superquadric& i, const Superquadric& j, bool coincident) {
    const double size = bounding_radius(i) + bounding_radius(j);
    double state[superquadric_state_size] = {};
    const ShapeContact c = superquadric_superquadric_contact(i, j, state);
    if (!finite(c)) { ++not_finite; return; }
    if (coincident) {
      coincident_resolved += c.converged;
      coincident_silent += c.converged && !c.touching;  // overlapping bodies may not pass as apart
      return;
    }
    if (!c.converged) { ++unconverged; return; }
    if (state[3] > 0.0) {  // a midway point was computed (not a pair proven apart beforehand)
      const Vec3 x = i.centre + rotate(i.orientation, {state[0], state[1], state[2]});
      const double gap = std::abs(midway_duality_gap(i, j, x, c.normal));
      ++certified;
      worst_gap = std::max(worst_gap, gap);
      gap_off += gap > 1e-9;
      if (c.touching) {
        const double chord_error = std::abs(c.overlap - midway_chord(i, j, x, c.normal)) / size;
        worst_chord = std::max(worst_chord, chord_error);
        chord_off += chord_error > 1e-9;
      }
    }
    const auto G = [&](const Vec3& m) { return support(i, -1.0 * m) + support(j, m); };
    const Minimum reference = brute_force_minimum(G, size);
    if (reference.value > 1e-6 * size) missed += !c.touching;
    if (!c.touching || reference.value > 0.02 * size) return;
    ++checked;
    const bool flat = i.blockiness > 4.0 || j.blockiness > 4.0;
    const double overlap_error = std::abs(c.overlap - reference.value);
    worst_overlap[flat] = std::max(worst_overlap[flat], overlap_error / std::max(reference.value, 1e-6 * size));
    overlap_off += !flat && overlap_error > 0.05 * reference.value + 1e-6 * size;
    if (!reference.unique) return;
    ++unique;
    const double angle = std::acos(std::clamp(dot(c.normal, reference.direction), -1.0, 1.0));
    worst_angle[flat] = std::max(worst_angle[flat], angle);
    normal_off += !flat && angle > 0.05;
  }

  void expect() const {
    testing::Test::RecordProperty("unconverged", unconverged);
    testing::Test::RecordProperty("coincident_centres_resolved", coincident_resolved);
    testing::Test::RecordProperty("checked", checked);
    testing::Test::RecordProperty("unique_minimisers_compared", unique);
    testing::Test::RecordProperty("worst_duality_gap", scientific(worst_gap));
    testing::Test::RecordProperty("worst_chord_error", scientific(worst_chord));
    testing::Test::RecordProperty("worst_relative_overlap_difference_n_le_4", scientific(worst_overlap[0]));
    testing::Test::RecordProperty("worst_normal_angle_n_le_4", scientific(worst_angle[0]));
    testing::Test::RecordProperty("worst_relative_overlap_difference_n_gt_4", scientific(worst_overlap[1]));
    testing::Test::RecordProperty("worst_normal_angle_n_gt_4", scientific(worst_angle[1]));
    EXPECT_EQ(not_finite, 0);
    EXPECT_EQ(unconverged, 0);
    EXPECT_EQ(coincident_silent, 0);
    EXPECT_EQ(missed, 0);
    EXPECT_EQ(gap_off, 0) << "worst " << worst_gap;
    EXPECT_EQ(chord_off, 0) << "worst " << worst_chord;
    EXPECT_EQ(overlap_off, 0) << "worst relative " << worst_overlap[0];
    EXPECT_EQ(normal_off, 0) << "worst " << worst_angle[0];
  }
};

TEST(BAGNOLD_BRUTE_FORCE_SUITE, SuperquadricSuperquadric) {
  PoseSampler p(6);
  MidwayTally t;
  for (int k = 0; k < poses; ++k) {
    Superquadric i = p.superquadric(), j = p.superquadric();
    j.blockiness = i.blockiness;
    place(k, p, i, j);
    if (k % 16 < 3 || k % 16 > 7) {
      const double size = bounding_radius(i) + bounding_radius(j);
      double state[superquadric_state_size] = {};
      const ShapeContact first = superquadric_superquadric_contact(i, j, state);
      j.centre += (p.uniform(-0.01, 0.02) * size - first.overlap) * first.normal;  // towards i: deeper
    }
    t.check(i, j, k % 16 == 3);
  }
  t.expect();
  EXPECT_GT(t.checked, poses / 4);
  EXPECT_GT(t.unique, poses / 4);
  EXPECT_GE(t.certified, t.checked);  // every touching pose compared is certified too
}

// The poses of the 1e5 (validation) where the midway point differs most from the shortest
// translation, fixed: the two worst normals (0.128 and 0.117 rad, n = 7.4 and 8.3), the two worst
// overlaps (5.9% of an overlap of 2e-4 s, 5.5% with the same normal: the chord is shorter than
// the depth), and the two worst normals at n <= 4 (0.046 and 0.044 rad, asserted within 0.05).
// These failed the former comparison with the shortest translation alone at n > 4, where the
// definitions differ, and hold the midway point to its own definition.
TEST(BAGNOLD_BRUTE_FORCE_SUITE, SuperquadricSuperquadricWorstPoses) {
  const Superquadric poses_i_j[][2] = {
      {{{0, 0, 0}, {0.53878320280149827, -0.0097669514867897555, -0.78614697012793811, -0.30263874239144761},
        {0.39155311336143495, 0.39155311336143495, 0.96376566294074373}, 7.4135207022175553},
       {{0.81709184619561515, 0.7178516700262273, -0.23813902964064593}, {0.78620763922941028, 0.30930861981495833, 0.53498198635606697, -0.0},
        {0.48016641552053457, 0.48016641552053457, 0.86078297542699522}, 7.4135207022175553}},
      {{{0, 0, 0}, {0.65446061997596228, -0.039054672641057012, 0.75407538972817412, 0.039068351025877628},
        {0.3081951918090009, 0.3081951918090009, 0.82152073015097393}, 8.2770218437322143},
       {{-0.24500222639753486, 0.58741121903769189, 0.62669227266874494}, {0.65562568524364728, -0.083920182710738811, 0.75040813147419594, 0.0},
        {0.37975745709825021, 0.37975745709825021, 0.6593204126070028}, 8.2770218437322143}},
      {{{0, 0, 0}, {0.90439765252036841, -0.27177747219109766, -0.31118005096285445, 0.10662489206474957},
        {0.30247259447132469, 0.30247259447132469, 0.55658604329623718}, 9.8726271413016082},
       {{0.41078325913681629, 1.0452573268102252, 1.1653701804941963}, {0.14576416846619841, 0.58858881567653221, 0.7878683416798713, -0.10760803608682887},
        {0.48609685576224615, 0.48609685576224615, 1.3524213520580155}, 9.8726271413016082}},
      {{{0, 0, 0}, {0.45812003519553895, -0.2982553877745045, 0.68160725187295335, -0.48639624917357105},
        {0.28921871479301225, 0.28921871479301225, 0.54301560094261869}, 7.7926372494599869},
       {{1.0032923858341709, -0.49439557097819353, -0.089222141657285897}, {0.68647706210285009, -0.67069616008301169, 0.28091974664758418, 0.0},
        {0.49777116586849651, 0.49777116586849651, 1.3207555690997383}, 7.7926372494599869}},
      {{{0, 0, 0}, {0.86857950500092873, -0.11883756085879299, 0.07274922497121683, -0.47555738653453966},
        {0.28976053385696809, 0.28976053385696809, 0.15230484796140076}, 3.6304505270057015},
       {{0.60632933353197205, -0.1989281352464832, -0.41537280913589258}, {0.13933705754313908, 0.4924995524989973, -0.85908636072487354, 0.0},
        {0.45420005065915248, 0.45420005065915248, 0.23500314991812585}, 3.6304505270057015}},
      {{{0, 0, 0}, {0.48007770230534624, -0.74712968101627208, 0.049429309591918533, -0.45703324041803478},
        {0.4789477130306305, 0.4789477130306305, 1.4066172552326388}, 2.1440167869332556},
       {{-0.99376261228428076, -1.6454132650381459, -0.38687911260532099}, {0.36432481068775846, 0.40037116260745881, 0.68869856868833312, -0.4823532377379901},
        {0.42398055742241414, 0.42398055742241414, 0.94438216703901345}, 2.1440167869332556}},
  };
  MidwayTally t;
  for (const auto& [i, j] : poses_i_j) t.check(i, j, false);
  t.expect();
  EXPECT_EQ(t.checked, 6);
  EXPECT_EQ(t.unique, 6);
  EXPECT_EQ(t.certified, 6);
  EXPECT_GT(t.worst_angle[1], 0.1);  // the definitions do differ there: the reason for the split
}

}  // namespace
}  // namespace bagnold::dem::shapes
