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
// is convex (the signed distance from the convex solid of the wall) and 1-Lipschitz. The depth of
// the body's slice at s (the sphere of radius r about x(s), or the cylinder's disk there),
//   D(s) = max over the slice of -g,
// is then concave in s (a maximum of concave functions of s). It is greatest where g'(s) = n . u
// changes sign, s*, or at an end. Every point of the slice is within r of x(s), so D(s) <= r - g(x(s));
// where s* lies inside the segment, n . u = 0 there, the surface normal n under x(s*) is
// perpendicular to the axis, and the body's point x(s*) - r n reaches that bound: it is the body's
// deepest point, exactly. At an end D is the end sphere's depth r - g(x(+-h)), or the least g over
// the face's rim (the wall is a developable surface: g is constant along its generators' offsets,
// so over a face's plane it is least along a line or nowhere inside, and over the face disk on
// the rim), found by a scan and bisection on its slope along the rim (deepest_rim_point).
//
// The contacts. One point would not do: a rod lying along a generator (down the slope of a
// hopper's insert, along a pillar) has a flat D, and its deepest point would lie wherever the
// search stopped on it, at either end by round-off, the contact's spring history restarting as it
// flipped. Instead the depth profile D+ = max(D, 0) is carried as a plane's is by a rod lying on it:
//  * the two ends, each with its own depth D(+h), D(-h), exact (a sphere's or a rim point's
//    contact); lying along a generator these are the plane's two end contacts, and D is linear
//    along a generator's plane (a rod pitched in it), so they carry a rod in every pose in it;
//  * the deepest point x(s*) - r n where s* lies inside, with the depth it adds over the ends'
//    chord, the tent
//      E = D(s*) - [D+(-h) (h - s*) + D+(h) (h + s*)] / (2h) >= 0   (D concave),
//    its point half of E above the body's point. A rod crossing the pillar (ends clear) has it
//    alone, with the exact depth; as it turns onto a generator E shrinks to nothing with the
//    curvature of D, so the contacts change continuously from one to the two of the line (E below
//    1e-12 r, the depths' round-off where D is flat, is no contact).
// Past a rim the wall ends: the profile is that of the part of the axis over the face, whose end
// inside the body's length is the slice where the axis crosses the rim (for_each_convex_side_contact).
// The one jump left: as that part shrinks to nothing (a rod sliding off past the rim), its two end
// contacts meet and hand over to the rim's one, as a rod sliding off a rectangle's edge loses one of
// its two plane contacts.
// Features: `feature` for the tent, feature + 1 + f for end f (f = 0 at +h).
// A disk's face against the wall (its depth flat along a chord of the face) is still touched at one
// of the chord's ends, as the rim scan stops: an unstable pose on a convex wall (the disk tips off).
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

// The contact at body point y with overlap `overlap` along the surface normal under y.
template <class Side>
shapes::ShapeContact convex_side_contact_at(const Vec3& y, double overlap, const Side& side, double r_eff,
                                            shapes::SurfaceFeature feature) {
  const Vec3 n = side.foot(y).normal;
  return shapes::half_space_contact_at(y, shapes::HalfSpace{y + overlap * n, n}, r_eff, feature);
}

// The depth -g of body point y.
template <class Side>
double depth_at(const Vec3& y, const Side& side) { return -side.foot(y).gap; }

// End `at` (+-h): the end sphere's deepest point.
template <class Side>
shapes::ShapeContact convex_side_end_contact(const shapes::Spherocylinder& body, const Side& side, double at) {
  const Vec3 x = body.centre + at * body.axis, y = x - body.radius * side.foot(x).normal;
  return convex_side_contact_at(y, depth_at(y, side), side, body.radius, shapes::SurfaceFeature::cap);
}

// The deepest point of the slice at s* (inside the segment): x(s*) - r n.
template <class Side>
Vec3 convex_side_point(const shapes::Spherocylinder& body, const Side& side, double s) {
  const Vec3 x = body.centre + s * body.axis;
  return x - body.radius * side.foot(x).normal;
}
template <class Side>
Vec3 convex_side_point(const shapes::Cylinder& body, const Side& side, double s) {
  const Vec3 x = body.centre + s * body.axis, n = side.foot(x).normal;
  const Vec3 across = n - dot(n, body.axis) * body.axis;  // n itself but for round-off
  return x - (body.radius / norm(across)) * across;
}

// The point of least g on the rim of the face at axial offset `at`, rim(theta) = c + r (cos theta a
// + sin theta b): the best of a scan of 64 directions, then bisection on the sign of the slope
// dg/dtheta = n . rim'(theta) over the scan's bracket about it, to round-off in theta (a search on
// the values of g would stop at the square root of their round-off, 1e-8 rad, and the point and
// its lever arm with it: enough to roll a rod off the top of a pillar).
template <class Side>
Vec3 deepest_rim_point(const shapes::Cylinder& body, const Side& side, double at) {
  const Vec3 c = body.centre + at * body.axis, a = shapes::perpendicular_to(body.axis), b = cross(body.axis, a);
  const auto rim = [&](double theta) { return c + body.radius * (std::cos(theta) * a + std::sin(theta) * b); };
  const auto slope = [&](double theta) {
    return dot(side.foot(rim(theta)).normal, -std::sin(theta) * a + std::cos(theta) * b);
  };
  constexpr int scan = 64;
  constexpr double step = 2.0 * std::numbers::pi / scan;
  int at_best = 0;
  double best = side.foot(rim(0.0)).gap;
  for (int k = 1; k < scan; ++k)
    if (const double g = side.foot(rim(k * step)).gap; g < best) best = g, at_best = k;
  double lo = (at_best - 1) * step, hi = (at_best + 1) * step;
  if (!(slope(lo) < 0.0 && slope(hi) > 0.0)) return rim(at_best * step);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (slope(mid) < 0.0 ? lo : hi) = mid;
  }
  return rim(0.5 * (lo + hi));
}

// End `at` (+-h): the face's deepest rim point, searched for only where the face may reach the
// wall (D(at) <= r - g(x(at))).
template <class Side>
shapes::ShapeContact convex_side_end_contact(const shapes::Cylinder& body, const Side& side, double at) {
  const Vec3 x = body.centre + at * body.axis;
  if (!(body.radius - side.foot(x).gap > 0.0)) return {};  // clear of the wall: no overlap, not touching
  const Vec3 y = deepest_rim_point(body, side, at);
  return convex_side_contact_at(y, depth_at(y, side), side, body.radius, shapes::SurfaceFeature::edge);
}

// Whether body point y lies over the face (its foot on the meridian segment, as the caller keeps
// contacts: rigid_cone_touches.h).
template <class Side>
bool over_face_at(const Vec3& y, const Side& side) {
  const double t = side.foot(y).t;
  return t >= 0.0 && t <= 1.0;
}

// Where the axis leaves the face between s_in (its slice's point over the face) and s_out (not):
// bisection to round-off in s, the last point over the face.
template <class Posed, class Side>
double face_crossing(const Posed& body, const Side& side, double s_in, double s_out) {
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (s_in + s_out);
    if (mid == s_in || mid == s_out) break;
    (over_face_at(convex_side_point(body, side, mid), side) ? s_in : s_out) = mid;
  }
  return s_in;
}

// touching(feature, contact) for the contacts (above) from the convex `side`, the tent's feature
// `feature`. Past a rim there is no wall, so the profile is carried over the part of the axis whose
// slices lie over the face, [s_lo, s_hi]: an end of it that is no end of the body is the slice
// where the axis leaves the face, touched at its deepest point as an end is (feature of the end
// beyond it, whose place it takes continuously as that end crosses the rim), and the tent is over
// that part's chord (vanishing as s* reaches its end). A rod lying along a pillar shorter than it
// is held at both rims as on a plane; an end past the rim no longer takes its share off the tent.
template <class Posed, class Side, class F>
void for_each_convex_side_contact(const Posed& body, const Side& side, int feature, F&& touching) {
  const double h = body.half_length, at[2] = {h, -h};
  const double s = deepest_axis_point(body, side);
  const auto over = [&](double q) { return over_face_at(convex_side_point(body, side, q), side); };
  // An axis point whose slice lies over the face: s*, an end, the centre, or the point whose foot
  // is midway between the rims, t = 1/2, from the feet of the ends (t is affine in s along a
  // generator, nearly so off it): a pillar shorter than the rod under neither its centre nor its
  // ends lies under that point alone (s* is an end there: the depth is level).
  double inside = 0.0;
  const double t_lo = side.foot(convex_side_point(body, side, -h)).t;
  const double t_hi = side.foot(convex_side_point(body, side, h)).t;
  const double midway = t_hi != t_lo ? std::clamp(-h + 2.0 * h * (0.5 - t_lo) / (t_hi - t_lo), -h, h) : 0.0;
  const double candidates[5] = {s, h, -h, 0.0, midway};
  const double* found = std::find_if(candidates, candidates + 5, over);
  if (found == candidates + 5) return;  // nothing over the face: the rims' contacts alone
  inside = *found;
  shapes::ShapeContact end[2];
  double bound[2];
  for (int f = 0; f < 2; ++f) {
    if (over(at[f])) {
      bound[f] = at[f];
      end[f] = convex_side_end_contact(body, side, at[f]);
    } else {
      bound[f] = face_crossing(body, side, inside, at[f]);
      const Vec3 y = convex_side_point(body, side, bound[f]);
      end[f] = convex_side_contact_at(y, depth_at(y, side), side, body.radius, shapes::SurfaceFeature::side);
    }
  }
  const double hi = bound[0], lo = bound[1];
  if (s > lo && s < hi) {
    const Vec3 y = convex_side_point(body, side, s);
    const double chord = (std::max(end[1].overlap, 0.0) * (hi - s) + std::max(end[0].overlap, 0.0) * (s - lo)) / (hi - lo);
    if (const double tent = depth_at(y, side) - chord; tent > 1e-12 * body.radius)
      touching(feature, convex_side_contact_at(y, tent, side, body.radius, shapes::SurfaceFeature::side));
  }
  for (int f = 0; f < 2; ++f)
    if (end[f].touching) touching(feature + 1 + f, end[f]);
}

}  // namespace bagnold::dem
