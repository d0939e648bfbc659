#pragma once
// Where a cylinder or a spherocylinder touches the convex side of a cone wall (the outside of a
// pillar or of a hopper's insert, walls/cone_wall.h), which the half-space kernel's points, the
// rims and ends (walls/rigid_cone_touches.h), miss: a rod lying across a pillar touches it
// mid-length.
//
// Both bodies are the points within their radius r of the axis segment x(s) = c + s u, |s| <= h
// (the cylinder cut by its end planes). On the convex side the gap of a point above the surface
// (measured along the meridian's normal, rigid_cone_touches.h's ConeSide),
//   g(x) = (a - a0) n_a + (rho - r0) n_r,   n_r > 0 (the normal points away from the axis),
// is convex (the signed distance from the convex solid of the wall) and 1-Lipschitz. Along the
// segment its minimum s* = argmin g(x(s)) is where g'(s) = n . u changes sign, or an end. Every point of the body is within r of the segment, so its depth is
// at most r - g(x(s*)); where s* lies inside the segment, g'(s*) = n . u = 0, the surface normal n
// under x(s*) is perpendicular to the axis, and the body's point x(s*) - r n reaches that bound:
// it is the deepest, exactly. This is the spherocylinder's one contact wherever s* lies (at an end,
// the end sphere's); the cylinder's where s* lies inside (its side against the surface).
//
// Where s* is an end of the cylinder's segment no side point is deepest (its normal would be
// perpendicular to the axis, and then g' = 0 at its axis point) but a point of a face. The wall is
// a developable surface: g is constant along its generators' offsets, so over a face's plane it is
// least along a line or nowhere inside, and over the face disk it is least on the rim. The rim's
// least g is found by a scan of 64 directions and golden section about the best (to 1e-10 rad),
// for each face, and the deeper of the two faces' points is the contact (the far face may be the
// deeper where the rod lies nearly along a generator). As s* reaches an end, the near face's rim
// point is the side's contact point x(s*) - r n, so the contact hands over continuously.
//
// One contact instead of the plane's two along a line: a rod lying along a generator (parallel to a
// pillar's axis), or a face against it, has a flat depth along that line, and the contact point
// lies wherever the search stops on it; these are unstable poses on a pillar (the body rolls or
// tips off), never resting ones as on a plane.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>

#include "bagnold/dem/shapes/half_space_contacts.h"

namespace bagnold::dem {

template <class Posed>
constexpr bool has_convex_side_contacts =
    std::is_same_v<Posed, shapes::Spherocylinder> || std::is_same_v<Posed, shapes::Cylinder>;

// `Side` is the wall seen from the body's side (ConeSide of rigid_cone_touches.h): foot(x) gives the
// surface normal under x, x's gap above it and where its foot lies on the meridian (t).

// s* of the axis segment (above), by bisection on the sign of g'(s) = n(x(s)) . u, which rises
// through the minimum (g is convex): to round-off in s, where a search on the values of g would
// stop at sqrt(round-off) (g is flat there to second order), and the contact's lever arm with it.
template <class Posed, class Side>
double deepest_axis_point(const Posed& body, const Side& side) {
  const auto slope = [&](double s) { return dot(side.foot(body.centre + s * body.axis).normal, body.axis); };
  const double h = body.half_length;
  if (!(slope(-h) < 0.0)) return -h;
  if (!(slope(h) > 0.0)) return h;
  double lo = -h, hi = h;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (slope(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The contact at body point y, its depth along the surface normal under it; `t` where its foot lies.
template <class Side>
shapes::ShapeContact convex_side_contact_at(const Vec3& y, const Side& side, double r_eff,
                                            shapes::SurfaceFeature feature, double& t) {
  const auto under = side.foot(y);
  t = under.t;
  return shapes::half_space_contact_at(y, shapes::HalfSpace{y - under.gap * under.normal, under.normal}, r_eff, feature);
}

// touching(feature, contact, t) for the contact from the convex `side`, its feature `feature`.
template <class Side, class F>
void for_each_convex_side_contact(const shapes::Spherocylinder& body, const Side& side, int feature, F&& touching) {
  const double s = deepest_axis_point(body, side);
  const Vec3 x = body.centre + s * body.axis;
  double t;
  const shapes::ShapeContact c = convex_side_contact_at(
      x - body.radius * side.foot(x).normal, side, body.radius,
      std::abs(s) < body.half_length ? shapes::SurfaceFeature::side : shapes::SurfaceFeature::cap, t);
  if (c.touching) touching(feature, c, t);
}

// The least g over the rim of the face at axial offset `at` (its point, and g there).
template <class Side>
Vec3 deepest_rim_point(const shapes::Cylinder& body, const Side& side, double at, double& least) {
  const Vec3 c = body.centre + at * body.axis, a = shapes::perpendicular_to(body.axis), b = cross(body.axis, a);
  const auto rim = [&](double theta) { return c + body.radius * (std::cos(theta) * a + std::sin(theta) * b); };
  const auto gap = [&](double theta) { return side.foot(rim(theta)).gap; };
  constexpr int scan = 64;
  constexpr double step = 2.0 * std::numbers::pi / scan, golden = 0.61803398874989485;
  int at_best = 0;
  double best = gap(0.0);
  for (int k = 1; k < scan; ++k)
    if (const double g = gap(k * step); g < best) best = g, at_best = k;
  double lo = (at_best - 1) * step, hi = (at_best + 1) * step, x1 = hi - golden * (hi - lo),
         x2 = lo + golden * (hi - lo), g1 = gap(x1), g2 = gap(x2);
  while (hi - lo > 1e-10) {
    if (g1 < g2) hi = x2, x2 = x1, g2 = g1, x1 = hi - golden * (hi - lo), g1 = gap(x1);
    else lo = x1, x1 = x2, g1 = g2, x2 = lo + golden * (hi - lo), g2 = gap(x2);
  }
  const double theta = g1 < g2 ? x1 : x2;
  least = std::min(g1, g2);
  if (best < least) return least = best, rim(at_best * step);
  return rim(theta);
}

// Features: `feature` for the side's contact, feature + 1 + f for the rim of face f (0 at +h).
template <class Side, class F>
void for_each_convex_side_contact(const shapes::Cylinder& body, const Side& side, int feature, F&& touching) {
  const double s = deepest_axis_point(body, side);
  double t;
  if (std::abs(s) == body.half_length) {
    double g0, g1;
    const Vec3 y0 = deepest_rim_point(body, side, body.half_length, g0);
    const Vec3 y1 = deepest_rim_point(body, side, -body.half_length, g1);
    const int face = g0 <= g1 ? 0 : 1;
    const shapes::ShapeContact c =
        convex_side_contact_at(face == 0 ? y0 : y1, side, body.radius, shapes::SurfaceFeature::edge, t);
    if (c.touching) touching(feature + 1 + face, c, t);
    return;
  }
  const Vec3 x = body.centre + s * body.axis, n = side.foot(x).normal;
  const Vec3 across = n - dot(n, body.axis) * body.axis;  // n itself but for round-off
  const shapes::ShapeContact c = convex_side_contact_at(x - (body.radius / norm(across)) * across, side, body.radius,
                                                        shapes::SurfaceFeature::side, t);
  if (c.touching) touching(feature, c, t);
}

}  // namespace bagnold::dem
