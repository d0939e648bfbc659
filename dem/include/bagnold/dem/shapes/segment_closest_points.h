#pragma once
// Closest points of two segments x_i(s) = c_i + s a_i, |s| <= h_i and x_j(t) = c_j + t a_j, |t| <= h_j
// (a_i, a_j unit): the core of every spherocylinder contact and of the cylinder side-side contact.
#include <algorithm>

#include "bagnold/dem/vec3.h"

namespace bagnold::dem::shapes {

struct SegmentParameters {
  double s;  // on segment i
  double t;  // on segment j
};

// Exact minimiser of |x_i(s) - x_j(t)|. When the segments are parallel (to 1e-12 in sin^2 of the
// angle) the minimisers form an interval; the middle of the overlap of the two segments, seen along
// their common direction, is returned, so that a parallel contact sits at the centre of its line of
// contact. Inline: every pair of the glued and cylinder loops calls it first.
//
// With d = c_i - c_j, e = a_i . a_j, f = d . a_i, g = d . a_j, the squared distance
// |d + s a_i - t a_j|^2 is a convex quadratic in (s, t) whose partial minimisers are
//   s*(t) = e t - f,   t*(s) = e s + g,
// and whose free minimum is s = (e g - f) / (1 - e^2). On the box |s| <= h_i, |t| <= h_j the
// minimiser is found by clamping: s from the free minimum, t = clamp(t*(s)), then s = clamp(s*(t))
// (if t was not clamped, s*(t) is s again; if it was, the optimum lies on that edge of the box and
// s*(t) is its minimiser there).
inline SegmentParameters segment_closest_points(const Vec3& c_i, const Vec3& a_i, double h_i, const Vec3& c_j,
                                                const Vec3& a_j, double h_j) {
  const Vec3 d = c_i - c_j;
  const double e = dot(a_i, a_j), f = dot(d, a_i), g = dot(d, a_j);
  const double sin2 = 1.0 - e * e;
  if (sin2 > 1e-12) {
    const double s = std::clamp((e * g - f) / sin2, -h_i, h_i);
    const double t = std::clamp(e * s + g, -h_j, h_j);
    return {std::clamp(e * t - f, -h_i, h_i), t};
  }
  // Parallel: s*(t) = e t - f with e = +-1 pairs every t with one s. The t whose partner lies on
  // segment i form the interval e([-h_i, h_i] + f); take the middle of its overlap with [-h_j, h_j],
  // or, if they do not overlap, the end of [-h_j, h_j] nearest to it.
  const double lo = std::min(e * (f - h_i), e * (f + h_i)), hi = std::max(e * (f - h_i), e * (f + h_i));
  const double t = std::clamp(0.5 * (std::max(lo, -h_j) + std::min(hi, h_j)), -h_j, h_j);
  return {std::clamp(e * t - f, -h_i, h_i), t};
}


}  // namespace bagnold::dem::shapes
