#include "bagnold/dem/shapes/cylinder_cylinder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "bagnold/dem/shapes/segment_closest_points.h"
#include "cylinder_depth_function.h"

namespace bagnold::dem::shapes {
using cylinder_depth::DepthFunction;
using cylinder_depth::Direction;
using cylinder_depth::perpendicular_basis;
using cylinder_depth::size_of;
using cylinder_depth::unit;
namespace {

// Minimum of G on the great circle perpendicular to the axis of i (or of j), where that body's side
// carries the contact: sampled, then the three lowest sampled local minima are refined by
// golden-section search between their neighbours and a few Newton steps.
Direction minimum_on_great_circle(const DepthFunction& depth, bool around_i) {
  const Vec3& axis = around_i ? depth.i.axis : depth.j.axis;
  constexpr int samples = 96;
  const auto [u, v] = perpendicular_basis(axis);
  const auto at = [&](double theta) { return std::cos(theta) * u + std::sin(theta) * v; };
  const double step = 2.0 * std::numbers::pi / samples;
  std::array<double, samples> value;
  for (int k = 0; k < samples; ++k) value[k] = depth(at(k * step));
  std::vector<int> local_minima;
  for (int k = 0; k < samples; ++k)
    if (value[k] <= value[(k + samples - 1) % samples] && value[k] <= value[(k + 1) % samples]) local_minima.push_back(k);
  std::sort(local_minima.begin(), local_minima.end(), [&](int p, int q) { return value[p] < value[q]; });
  if (local_minima.size() > 3) local_minima.resize(3);
  Direction best{at(local_minima.front() * step), value[local_minima.front()]};
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  for (const int k : local_minima) {
    double lo = (k - 1) * step, hi = (k + 1) * step;
    double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
    double f1 = depth(at(x1)), f2 = depth(at(x2));
    while (hi - lo > 1e-13) {
      if (f1 < f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - golden * (hi - lo); f1 = depth(at(x1)); }
      else { lo = x1; x1 = x2; f1 = f2; x2 = lo + golden * (hi - lo); f2 = depth(at(x2)); }
    }
    // Golden section resolves theta only to ~sqrt(machine epsilon); Newton on the circle finishes.
    double theta = 0.5 * (lo + hi);
    for (int iteration = 0; iteration < 4; ++iteration) {
      const auto [slope, curvature] = depth.derivatives_on_circle(at(theta), around_i);
      if (!(curvature > 0.0) || std::abs(slope / curvature) > step) break;
      theta -= slope / curvature;
    }
    const Vec3 m = at(theta);
    const double f = depth(m);
    if (f < best.value) best = {m, f};
  }
  return best;
}

// Minimum of G in its smooth region by Newton from the best of a spread of starting directions
// (a Fibonacci lattice on the sphere, and the directions along the centre line), and from points
// around the best stratum minimiser `near` (an edge-edge minimum next to a face or side direction,
// which the lattice starts can miss because Newton stalls on the kink).
Direction minimum_in_smooth_region(const DepthFunction& depth, double size, const Vec3& near) {
  constexpr int lattice = 64, starts = 6;
  std::vector<Direction> candidates;
  const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int k = 0; k < lattice; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / lattice, rho = std::sqrt(1.0 - z * z);
    const Vec3 m{rho * std::cos(golden_angle * k), rho * std::sin(golden_angle * k), z};
    candidates.push_back({m, depth(m)});
  }
  if (norm(depth.d) > 1e-12 * size)
    for (const Vec3& m : {unit(depth.d), -1.0 * unit(depth.d)}) candidates.push_back({m, depth(m)});
  std::partial_sort(candidates.begin(), candidates.begin() + starts, candidates.end(),
                    [](const Direction& p, const Direction& q) { return p.value < q.value; });
  candidates.resize(starts);
  const auto [t1, t2] = perpendicular_basis(near);
  for (const double offset : {1e-2, 1e-4})
    for (const Vec3& t : {t1, t2, -1.0 * t1, -1.0 * t2}) {
      const Vec3 m = unit(near + offset * t);
      candidates.push_back({m, depth(m)});
    }
  Direction best = candidates.front();
  for (Direction current : candidates) {
    for (int iteration = 0; iteration < 60 && depth.newton_step(current.m, current.value, size); ++iteration) {}
    if (current.value < best.value) best = current;
  }
  return best;
}

// Centroid of the intersection of two coplanar disks (centres p, q in a plane, radii r, s).
Vec3 lens_centroid(const Vec3& p, double r, const Vec3& q, double s) {
  const double distance = norm(q - p);
  if (distance <= std::abs(r - s)) return r < s ? p : q;  // one disk inside the other
  const Vec3 e = (1.0 / distance) * (q - p);
  if (distance >= r + s) return p + r * e;  // touching at one point
  // The chord is at x from p along e; the lens is the circular segment of disk p beyond the chord
  // plus that of disk q before it. A segment of half-angle alpha has area r^2 (alpha - sin alpha
  // cos alpha) and its centroid at 4 r sin^3 alpha / (3 (2 alpha - sin 2 alpha)) from its centre.
  const double x = (distance * distance + r * r - s * s) / (2.0 * distance);
  const double alpha = std::acos(std::clamp(x / r, -1.0, 1.0)), beta = std::acos(std::clamp((distance - x) / s, -1.0, 1.0));
  const auto area = [](double radius, double angle) { return radius * radius * (angle - std::sin(angle) * std::cos(angle)); };
  const auto arm = [](double radius, double angle) {
    return 4.0 * radius * std::pow(std::sin(angle), 3) / (3.0 * (2.0 * angle - std::sin(2.0 * angle)));
  };
  const double area_p = area(r, alpha), area_q = area(s, beta);
  return p + ((area_p * arm(r, alpha) + area_q * (distance - arm(s, beta))) / (area_p + area_q)) * e;
}

// Middle of the part of the segment c + t e, |t| <= h, inside the disk (centre q, radius s), all in
// one plane; the point of the segment nearest to q if they do not meet.
Vec3 chord_middle(const Vec3& c, const Vec3& e, double h, const Vec3& q, double s) {
  const double beta = dot(e, c - q), gamma = norm2(c - q) - s * s;
  const double discriminant = beta * beta - gamma;
  if (discriminant < 0.0) return c + std::clamp(-beta, -h, h) * e;
  const double root = std::sqrt(discriminant);
  const double lo = std::max(-beta - root, -h), hi = std::min(-beta + root, h);
  return c + std::clamp(0.5 * (lo + hi), -h, h) * e;
}

// Centroid of the overlap of the two extreme features seen along the normal m, at mid-depth.
Vec3 contact_point(const CylinderFeature& f_i, const CylinderFeature& f_j, const Vec3& m) {
  const auto flat = [&](const Vec3& x) { return x - dot(x, m) * m; };
  const Vec3 mid_depth = (0.5 * (dot(f_i.centre, m) + dot(f_j.centre, m))) * m;
  const Vec3 c_i = flat(f_i.centre), c_j = flat(f_j.centre);
  using enum SurfaceFeature;
  Vec3 centroid;
  if (f_i.kind == edge && f_j.kind == edge) centroid = 0.5 * (c_i + c_j);
  else if (f_i.kind == edge) centroid = c_i;
  else if (f_j.kind == edge) centroid = c_j;
  else if (f_i.kind == face && f_j.kind == face) centroid = lens_centroid(c_i, f_i.extent, c_j, f_j.extent);
  else if (f_i.kind == side && f_j.kind == face) centroid = chord_middle(c_i, f_i.direction, f_i.extent, c_j, f_j.extent);
  else if (f_i.kind == face && f_j.kind == side) centroid = chord_middle(c_j, f_j.direction, f_j.extent, c_i, f_i.extent);
  else {  // side-side: the side generators, parallel or crossing, seen along m
    const SegmentParameters st =
        segment_closest_points(c_i, f_i.direction, f_i.extent, c_j, f_j.direction, f_j.extent);
    centroid = 0.5 * ((c_i + st.s * f_i.direction) + (c_j + st.t * f_j.direction));
  }
  return centroid + mid_depth;
}

// Local minimum of G on the great circle perpendicular to the axis of i (or of j), from the point of
// the circle nearest to `start`: Newton in the angle with backtracking (steps of at most 0.1 rad,
// each must lower G). Value +infinity when `start` is (nearly) along the axis, where the nearest
// point of the circle is not defined.
Direction local_minimum_on_great_circle(const DepthFunction& depth, bool around_i, const Vec3& start) {
  const Vec3& axis = around_i ? depth.i.axis : depth.j.axis;
  const Vec3 projected = start - dot(start, axis) * axis;
  if (norm(projected) < 1e-3) return {start, std::numeric_limits<double>::infinity()};
  const auto [u, v] = perpendicular_basis(axis);
  const auto at = [&](double theta) { return std::cos(theta) * u + std::sin(theta) * v; };
  double theta = std::atan2(dot(projected, v), dot(projected, u));
  double value = depth(at(theta));
  for (int iteration = 0; iteration < 30; ++iteration) {
    const auto [slope, curvature] = depth.derivatives_on_circle(at(theta), around_i);
    if (slope == 0.0) break;  // converged, or on a kink of the other body (an isolated point)
    double step = curvature > 0.0 ? -slope / curvature : -std::copysign(0.05, slope);
    step = std::clamp(step, -0.1, 0.1);
    bool lowered = false;
    for (int halving = 0; halving < 30 && std::abs(step) > 1e-14 && !lowered; ++halving, step *= 0.5) {
      const double trial = depth(at(theta + step));
      if (trial < value) {
        theta += step;
        value = trial;
        lowered = true;
      }
    }
    if (!lowered) break;
  }
  return {at(theta), value};
}

// Newton in the smooth region from `start` and from eight points 0.01 and 0.1 rad around it: an
// edge-edge minimum can lie next to the face or side direction the pair was last minimised at,
// separated from it by a kink that Newton from `start` itself cannot cross.
Direction local_minimum_in_smooth_region(const DepthFunction& depth, double size, const Vec3& start) {
  Direction best{start, depth(start)};
  for (int iteration = 0; iteration < 12 && depth.newton_step(best.m, best.value, size); ++iteration) {}
  const auto [t1, t2] = perpendicular_basis(start);
  for (const double offset : {1e-2, 1e-1})
    for (const Vec3& t : {t1, t2, -1.0 * t1, -1.0 * t2}) {
      Direction current{unit(start + offset * t), 0.0};
      current.value = depth(current.m);
      for (int iteration = 0; iteration < 12 && depth.newton_step(current.m, current.value, size); ++iteration) {}
      if (current.value < best.value) best = current;
    }
  return best;
}

// The isolated strata: face normals and the common perpendicular of the axes (exact minimisers of
// the face-X and skew side-side contacts).
Direction minimum_over_isolated_points(const DepthFunction& depth) {
  const Cylinder &i = depth.i, &j = depth.j;
  Direction best{i.axis, depth(i.axis)};
  const auto consider = [&](const Vec3& m) {
    if (const double g = depth(m); g < best.value) best = {m, g};
  };
  consider(-1.0 * i.axis);
  consider(j.axis);
  consider(-1.0 * j.axis);
  const Vec3 common = cross(i.axis, j.axis);
  if (norm(common) > 1e-12) {
    consider(unit(common));
    consider(-1.0 * unit(common));
  }
  return best;
}

}  // namespace

// The contact record for the minimising direction.
ShapeContact cylinder_depth::contact_along(const Cylinder& i, const Cylinder& j, const Direction& best) {
  const Vec3 m = best.m;
  const CylinderFeature f_i = cylinder_support_feature(i, -1.0 * m), f_j = cylinder_support_feature(j, m);
  ShapeContact contact;
  contact.overlap = best.value;
  contact.touching = best.value > 0.0;
  contact.normal = m;
  contact.point = contact_point(f_i, f_j, m);
  contact.feature_i = f_i.kind;
  contact.feature_j = f_j.kind;
  contact.r_eff = hertz_equivalent_radius(cylinder_feature_curvature(i, f_i.kind, -1.0 * m),
                                          cylinder_feature_curvature(j, f_j.kind, m));
  return contact;
}

ShapeContact cylinder_cylinder_contact(const Cylinder& i, const Cylinder& j) {
  const DepthFunction depth{i, j};
  const double size = size_of(depth);
  // Exact strata first: face normals, the common perpendicular of the axes, the two side circles.
  Direction best = minimum_over_isolated_points(depth);
  for (const bool around_i : {true, false})
    if (const Direction on_circle = minimum_on_great_circle(depth, around_i); on_circle.value < best.value)
      best = on_circle;
  // The smooth interior wins only if it is clearly lower, so that a minimiser on a stratum keeps its
  // exact direction rather than a Newton approximation of it.
  if (const Direction interior = minimum_in_smooth_region(depth, size, best.m); interior.value < best.value - 1e-13 * size)
    best = interior;
  return cylinder_depth::contact_along(i, j, best);
}

ShapeContact cylinder_cylinder_contact(const Cylinder& i, const Cylinder& j, const Vec3& previous) {
  const DepthFunction depth{i, j};
  const double size = size_of(depth);
  Direction best = minimum_over_isolated_points(depth);
  for (const bool around_i : {true, false})
    if (const Direction on_circle = local_minimum_on_great_circle(depth, around_i, previous); on_circle.value < best.value)
      best = on_circle;
  if (const Direction interior = local_minimum_in_smooth_region(depth, size, previous);
      interior.value < best.value - 1e-13 * size)
    best = interior;
  return cylinder_depth::contact_along(i, j, best);
}

}  // namespace bagnold::dem::shapes
