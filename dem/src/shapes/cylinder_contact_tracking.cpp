// The tracked cylinder narrow phase (cylinder_cylinder.h, track_cylinder_contact): cheap rejections,
// then a certified local search from the last step's minimiser, then the slower searches.
//
// Certificates. G(m) = -m.d + sum_b (h_b |m.a_b| + r_b |P_b m|) is smooth away from its kinks, so a
// local minimum is one of four kinds, each with a closed-form optimality test (first order at the
// kinks, where G grows linearly off the stratum; first and second order where G is smooth). With
// R the sum of the terms that are smooth at m and g_T its gradient on the tangent plane at m:
//   * interior (edge-edge): g_T = 0 and the Riemannian Hessian positive definite;
//   * side circle of b, m.a_b = 0 (side-edge, parallel side-side): minimum along the circle
//     (dG/dtheta = 0, d2G/dtheta2 > 0) and |dR/da_b| < h_b, the slope of the kink h_b |m.a_b|;
//   * face point m = +-a_b (face-side, face-edge): |g_T| < r_b, the slope of the cone r_b |P_b m|;
//   * skew point m = +-(a_i x a_j)/|a_i x a_j| (side-side, crossing): g_T = alpha a_i + beta a_j with
//     |alpha| < h_i, |beta| < h_j (the segment-segment closest points lie inside both segments).
// A certified local minimum that is also the lowest value of G seen (the isolated points are always
// evaluated) is accepted; as for every warm start, a missed exchange of two local minima would
// overestimate the overlap, never underestimate it. Degenerate poses (parallel or perpendicular axes
// within 1e-9, where two kinds of kink meet) certify nothing and go to the slower searches.
#include <algorithm>
#include <cmath>
#include <limits>

#include "bagnold/dem/shapes/cylinder_cylinder.h"
#include "bagnold/dem/shapes/segment_closest_points.h"
#include "cylinder_depth_function.h"

namespace bagnold::dem::shapes {
using cylinder_depth::DepthFunction;
using cylinder_depth::Direction;
using cylinder_depth::size_of;
using cylinder_depth::unit;
namespace {

using Stratum = CylinderStratum;
using enum CylinderStratum;
constexpr CylinderStratum circle_i = side_circle_i, circle_j = side_circle_j;

constexpr double infinity = std::numeric_limits<double>::infinity();
// A direction is taken to lie on a kink (|m.a| or |P m| below this) and certifies nothing there.
constexpr double kink_tolerance = 1e-9;
// Newton stops when its step is below this (in radians): the error left is of its square.
constexpr double converged_step = 1e-10;

struct Certified {
  Direction direction{{}, infinity};
  Stratum stratum = witness;
};

// Gradient of the terms of G that are smooth at m, the kinks named by `skip_*` left out
// (the 1-homogeneous extension's gradient; its tangent part is the sphere gradient).
struct SmoothGradient {
  Vec3 gradient;
  bool smooth = true;  // false if m lies on a kink not skipped
};

SmoothGradient smooth_gradient(const DepthFunction& depth, const Vec3& m, bool skip_side_i, bool skip_face_i,
                               bool skip_side_j, bool skip_face_j) {
  SmoothGradient out{-1.0 * depth.d};
  const auto add = [&](const Cylinder& c, bool skip_side, bool skip_face) {
    const double ma = dot(m, c.axis);
    const Vec3 radial_part = m - ma * c.axis;
    const double radial = norm(radial_part);
    if (!skip_side) {
      if (std::abs(ma) < kink_tolerance) out.smooth = false;
      out.gradient += std::copysign(c.half_length, ma) * c.axis;
    }
    if (!skip_face) {
      if (radial < kink_tolerance) out.smooth = false;
      else out.gradient += (c.radius / radial) * radial_part;
    }
  };
  add(depth.i, skip_side_i, skip_face_i);
  add(depth.j, skip_side_j, skip_face_j);
  return out;
}

// Face point m = sign a_b (b = i or j): certified if the smooth rest's tangent gradient is inside the
// cone's subdifferential, the disk of radius r_b.
Certified certify_face_point(const DepthFunction& depth, bool of_i, double sign) {
  const Cylinder& c = of_i ? depth.i : depth.j;
  const Vec3 m = sign * c.axis;
  const SmoothGradient g = smooth_gradient(depth, m, of_i, of_i, !of_i, !of_i);
  const double value = depth(m);
  Certified out;
  out.direction = {m, value};
  const Vec3 tangent = g.gradient - dot(g.gradient, m) * m;
  if (g.smooth && norm(tangent) < c.radius) out.stratum = point;
  return out;
}

// Skew point m = sign (a_i x a_j)/|.|: both side kinks meet there and span its tangent plane.
Certified certify_skew_point(const DepthFunction& depth, const Vec3& m) {
  Certified out;
  out.direction = {m, depth(m)};
  const SmoothGradient g = smooth_gradient(depth, m, true, false, true, false);
  const double c = dot(depth.i.axis, depth.j.axis), sin2 = 1.0 - c * c;
  if (!g.smooth || sin2 < kink_tolerance) return out;
  const double gi = dot(g.gradient, depth.i.axis), gj = dot(g.gradient, depth.j.axis);
  const double alpha = (gi - c * gj) / sin2, beta = (gj - c * gi) / sin2;
  if (std::abs(alpha) < depth.i.half_length && std::abs(beta) < depth.j.half_length) out.stratum = point;
  return out;
}

// Newton along the side circle of i (or j) from the point nearest to `start`; no trigonometry: a step
// of theta turns m about the axis, m <- unit(m + theta (a x m)).
Certified certify_circle(const DepthFunction& depth, bool around_i, const Vec3& start) {
  const Cylinder& c = around_i ? depth.i : depth.j;
  Vec3 m = start - dot(start, c.axis) * c.axis;
  Certified out;
  if (norm(m) < 1e-3) return out;
  m = unit(m);
  for (int iteration = 0; iteration < 8; ++iteration) {
    const auto [slope, curvature] = depth.derivatives_on_circle(m, around_i);
    if (!(curvature > 0.0)) return out;  // not convex here, or on a kink of the other body
    const double step = -slope / curvature;
    if (std::abs(step) > 0.2) return out;
    m = unit(m + step * cross(c.axis, m));
    if (std::abs(step) < converged_step) {
      out.direction = {m, depth(m)};
      const SmoothGradient g = smooth_gradient(depth, m, around_i, false, !around_i, false);
      if (g.smooth && std::abs(dot(g.gradient, c.axis)) < c.half_length)
        out.stratum = around_i ? circle_i : circle_j;
      return out;
    }
  }
  return out;
}

// Newton in the smooth region from `start` (Riemannian gradient and Hessian as in
// DepthFunction::newton_step, full steps): certified where it converges with a positive definite
// Hessian away from every kink.
Certified certify_interior(const DepthFunction& depth, Vec3 m) {
  Certified out;
  for (int iteration = 0; iteration < 8; ++iteration) {
    const auto [t1, t2] = cylinder_depth::perpendicular_basis(m);
    Vec3 gradient = -1.0 * depth.d;
    double value = -dot(m, depth.d), h11 = 0.0, h12 = 0.0, h22 = 0.0;
    for (const Cylinder* c : {&depth.i, &depth.j}) {
      const double ma = dot(m, c->axis);
      const Vec3 radial_part = m - ma * c->axis;
      const double radial = norm(radial_part);
      if (radial < kink_tolerance || std::abs(ma) < kink_tolerance) return out;
      const Vec3 w = (1.0 / radial) * radial_part;
      gradient += std::copysign(c->half_length, ma) * c->axis + c->radius * w;
      value += c->half_length * std::abs(ma) + c->radius * radial;
      const double k = c->radius / radial;
      const double a1 = dot(t1, c->axis), a2 = dot(t2, c->axis), w1 = dot(t1, w), w2 = dot(t2, w);
      h11 += k * (1.0 - a1 * a1 - w1 * w1);
      h12 += k * (-a1 * a2 - w1 * w2);
      h22 += k * (1.0 - a2 * a2 - w2 * w2);
    }
    h11 -= value;
    h22 -= value;
    const double det = h11 * h22 - h12 * h12;
    if (!(h11 > 0.0 && det > 0.0)) return out;
    const double g1 = dot(t1, gradient), g2 = dot(t2, gradient);
    const double x1 = -(h22 * g1 - h12 * g2) / det, x2 = -(h11 * g2 - h12 * g1) / det;
    const double length = std::sqrt(x1 * x1 + x2 * x2);
    if (length > 0.2) return out;
    m = unit(m + x1 * t1 + x2 * t2);
    if (length < converged_step) {
      out.direction = {m, depth(m)};
      out.stratum = interior;
      return out;
    }
  }
  return out;
}

// The stratum a minimiser lies on, from its direction (for minimisers found by the slower searches).
Stratum stratum_of(const DepthFunction& depth, const Vec3& m) {
  const double tolerance = 1e-7;
  const double mi = dot(m, depth.i.axis), mj = dot(m, depth.j.axis);
  const bool on_circle_i = std::abs(mi) < tolerance, on_circle_j = std::abs(mj) < tolerance;
  if (std::abs(mi) > 1.0 - tolerance || std::abs(mj) > 1.0 - tolerance || (on_circle_i && on_circle_j)) return point;
  if (on_circle_i) return circle_i;
  if (on_circle_j) return circle_j;
  return interior;
}

// The certified local search from the minimiser `previous` of stratum `was`. Returns an uncertified
// result (stratum witness) when the previous stratum's continuation is not certified (the minimiser
// changed kind; no continuation is asked of a witness) or some evaluated direction lies below the
// best certified minimum.
Certified certified_local_search(const DepthFunction& depth, const Vec3& previous, Stratum was) {
  Certified candidates[9];
  int count = 0;
  for (const double sign : {1.0, -1.0}) {
    candidates[count++] = certify_face_point(depth, true, sign);
    candidates[count++] = certify_face_point(depth, false, sign);
  }
  if (const Vec3 common = cross(depth.i.axis, depth.j.axis); norm2(common) > kink_tolerance)
    for (const double sign : {1.0, -1.0}) candidates[count++] = certify_skew_point(depth, sign * unit(common));
  candidates[count++] = certify_circle(depth, true, previous);
  candidates[count++] = certify_circle(depth, false, previous);
  const Certified inside = certify_interior(depth, previous);
  // The lowest certified minimum on a kink; the interior replaces it only if clearly lower, so that a
  // minimiser on a stratum keeps its exact direction rather than a Newton approximation of it.
  Certified best;
  double lowest_seen = inside.direction.value;
  bool continued = was == witness || (was == interior && inside.stratum == interior);
  for (int k = 0; k < count; ++k) {
    const Certified& c = candidates[k];
    lowest_seen = std::min(lowest_seen, c.direction.value);
    if (c.stratum == witness) continue;
    continued = continued || (c.stratum == was && (was != point || dot(c.direction.m, previous) > 0.99));
    if (c.direction.value < best.direction.value) best = c;
  }
  if (inside.stratum == interior && inside.direction.value < best.direction.value - 1e-13 * size_of(depth))
    best = inside;
  if (!continued || best.direction.value > lowest_seen + 1e-13 * size_of(depth)) return {};
  return best;
}

bool inside(const Cylinder& c, const Vec3& x) {
  const Vec3 e = x - c.centre;
  const double along = dot(e, c.axis);
  return std::abs(along) <= c.half_length && norm2(e - along * c.axis) <= c.radius * c.radius;
}

// Nearest point of the cylinder to x: the cylinder is the product of an interval along the axis and
// a disk across it, so its projection clamps the two coordinates separately.
Vec3 projection(const Cylinder& c, const Vec3& x) {
  const Vec3 e = x - c.centre;
  const double along = dot(e, c.axis);
  Vec3 radial = e - along * c.axis;
  if (const double r2 = norm2(radial); r2 > c.radius * c.radius) radial *= c.radius / std::sqrt(r2);
  return c.centre + std::clamp(along, -c.half_length, c.half_length) * c.axis + radial;
}

}  // namespace

bool cylinders_intersect(const Cylinder& i, const Cylinder& j) {
  // Alternating projections from the middle of the closest points of the axes onto the two bodies
  // shrunk by a margin: they approach a common point of the shrunk bodies when those intersect, and
  // once within the margin of it the point is inside both bodies. For bodies apart the line from one
  // projection to the other becomes a separating axis.
  const double margin = 1e-3 * std::min({i.radius, i.half_length, j.radius, j.half_length});
  const Cylinder inner_i{i.centre, i.axis, i.half_length - margin, i.radius - margin};
  const Cylinder inner_j{j.centre, j.axis, j.half_length - margin, j.radius - margin};
  const SegmentParameters st = segment_closest_points(i.centre, i.axis, i.half_length, j.centre, j.axis, j.half_length);
  Vec3 x = 0.5 * ((i.centre + st.s * i.axis) + (j.centre + st.t * j.axis));
  const DepthFunction depth{i, j};
  for (int iteration = 0; iteration < 30; ++iteration) {
    const Vec3 on_i = projection(inner_i, x);
    x = projection(inner_j, on_i);  // in j
    if (inside(i, x)) return true;
    if (const Vec3 gap = on_i - x; depth(unit(gap)) < 0.0) return false;
  }
  double state[cylinder_tracking_state_size] = {};
  return track_cylinder_contact(i, j, state).touching;
}

ShapeContact track_cylinder_contact(const Cylinder& i, const Cylinder& j, double* state, bool recheck_deep) {
  const Vec3 previous{state[0], state[1], state[2]};
  const Stratum was = Stratum(int(state[3]));  // 0 (witness) for a pair not yet seen
  const DepthFunction depth{i, j};
  const auto apart = [state](const Vec3& m, double value, Stratum stratum) {
    state[0] = m.x;
    state[1] = m.y;
    state[2] = m.z;
    state[3] = double(stratum);
    ShapeContact c;
    c.overlap = value;
    c.normal = m;
    return c;
  };
  // 1. The stored direction: G(m) < 0 for any m proves that the slabs of the two bodies along m are
  //    disjoint. A stored minimiser is kept as it is, to warm-start the search when the pair closes.
  const bool has_previous = norm2(previous) > 0.0;
  if (has_previous)
    if (const double g = depth(previous); g < 0.0) {
      ShapeContact c;
      c.overlap = g;
      c.normal = previous;
      return c;
    }
  // 2. The bounding spherocylinders (the axis segments swept by the radii) contain the cylinders: if
  //    their axis segments are further apart than r_i + r_j, so are the cylinders, and the line of
  //    the closest points is a separating direction. Else that line, the centre line and the two
  //    axes are tried as separating axes. The separating direction found replaces the stored one,
  //    so that step 1 decides the next steps of a pair that stays apart.
  const SegmentParameters st = segment_closest_points(i.centre, i.axis, i.half_length, j.centre, j.axis, j.half_length);
  const Vec3 between = (i.centre + st.s * i.axis) - (j.centre + st.t * j.axis);
  const double distance = norm(between);
  if (distance > i.radius + j.radius) return apart((1.0 / distance) * between, i.radius + j.radius - distance, witness);
  Direction lowest = has_previous ? Direction{previous, depth(previous)} : Direction{{}, infinity};
  const auto try_axis = [&](const Vec3& m) {
    if (const double g = depth(m); g < lowest.value) lowest = {m, g};
  };
  if (distance > 0.0) try_axis((1.0 / distance) * between);
  if (norm2(depth.d) > 0.0) try_axis(unit(depth.d));
  for (const Cylinder* c : {&i, &j}) try_axis(dot(c->axis, depth.d) > 0.0 ? -1.0 * c->axis : c->axis);
  if (lowest.value < 0.0) return apart(lowest.m, lowest.value, witness);
  // 3. Without a stored minimiser, the certified search from the lowest of those directions, with no
  //    stratum to continue. A certified G < 0 proves separation (any G(m) < 0 does) and is kept with
  //    its stratum, so that the pair's tracking continues from it (step 4) when it closes; a
  //    certified G >= 0 is the contact, accepted as a warm step's is. Only a pair whose local search
  //    certifies nothing (touching or nearly, in a degenerate pose or a changing contact type) starts
  //    its tracking with the global search. (Before, every new contact did: the global search was
  //    the largest item of a cylinder step at nu = 0.5.)
  ShapeContact contact;
  Stratum stratum = witness;
  bool warm = false;
  if (!has_previous || was == witness) {
    if (const Certified c = certified_local_search(depth, lowest.m, witness); c.stratum != witness) {
      if (c.direction.value < 0.0) return apart(c.direction.m, c.direction.value, c.stratum);
      contact = cylinder_depth::contact_along(i, j, c.direction);
      stratum = c.stratum;
      warm = true;
    } else {
      contact = cylinder_cylinder_contact(i, j);
    }
  } else {
    // 4. The certified local search from a stored minimiser; the slower warm search when it
    //    certifies nothing.
    if (const Certified c = certified_local_search(depth, previous, was); c.stratum != witness) {
      contact = cylinder_depth::contact_along(i, j, c.direction);
      stratum = c.stratum;
    } else {
      contact = cylinder_cylinder_contact(i, j, previous);
    }
    warm = true;
  }
  // A local search can only overestimate the overlap (every G(m) is above the minimum); an overlap
  // beyond what a resolved contact reaches is checked by the global search.
  const double plausible = 0.02 * std::min({2.0 * i.radius, 2.0 * i.half_length, 2.0 * j.radius, 2.0 * j.half_length});
  if (recheck_deep && warm && contact.overlap > plausible) {
    contact = cylinder_cylinder_contact(i, j);
    stratum = witness;
  }
  // The slower searches report no stratum: it is read off the direction.
  if (stratum == witness) stratum = stratum_of(depth, contact.normal);
  state[0] = contact.normal.x;
  state[1] = contact.normal.y;
  state[2] = contact.normal.z;
  state[3] = double(stratum);
  return contact;
}

}  // namespace bagnold::dem::shapes

