#pragma once
// Where a rigid body touches a cone wall (a cylinder, cone, frustum or flat ring: walls/cone_wall.h),
// the curved counterpart of the flat walls' rigid_touches (walls/rigid_wall_touches.h), with the same
// contact record and features.
//
// The face. For a body point x, in the meridian half-plane through x (axial coordinate a, distance
// rho from the axis, radial unit e), the wall is the meridian line through (a0, r0) and (a1, r1),
// and the point of the surface nearest to x is the foot of the perpendicular from (a, rho) on it:
//   q(x) = x - g(x) n(x),   n(x) = n_a axis + n_r e,   g(x) = (a - a0) n_a + (rho - r0) n_r,
// (n_a, n_r) the meridian's unit normal turned to the body's side and g the signed gap. The wall is
// curved, so no one half-space holds the body; but a contact is where a body point and a surface
// point face each other along both normals: the body point k of the half-space kernel
// (shapes/half_space_contacts.h) for the direction n, x_k(n), whose nearest surface point has that
// same normal, n(x_k(n)) = n. Each point is found by the fixed-point iteration
//   n <- n(x_k(n)),   started from the normal under the body's centre,
// which contracts at the ratio of the body's radius of curvature at x_k to the wall's (a sphere's
// point reaches its nearest surface point, the exact sphere-wall contact of cone_wall.h; a rod in a
// cylinder converges in a few steps, a rod's rim on a ring in one). The contact is then the
// kernel's at the tangent plane there: overlap -g(x_k), normal n, the point half the overlap
// above x_k, the kernel's r_eff (the wall's own curvature is left out, as for spheres: the wall is a
// body of infinite radius). On a plane (a flat ring) this is exactly the plane's contact. Kept,
// like a rectangle's, where the contact point's foot lies on the meridian segment (over the face),
// from the side the sheets' rule gives (sheet_touching_side.h: the centre's, or for a centre beyond
// a rim that touches over the face from there, the side of the body at that rim). Feature
// k * starts + j for point k reached from start j (cone_face_starts).
// Exact where the body's points of greatest depth are among the kernel's points: for glued-sphere
// rods and superquadrics everywhere, for cylinders and spherocylinders on the concave side of the
// wall (inside a cylinder or a cone) and on flat rings, where the depth, a convex function there,
// is greatest at a rim or an end. On the convex side (a rod lying across the outside of a
// cylinder) their sides touch mid-length, which the rims and ends do not: there their contact is
// rigid_convex_side_touches.h's, exact too, and continuous as a rod turns onto a generator (features
// slots * starts + 2 for the deepest point's, + 3 and + 4 for the ends'), the side rule seeing them
// too. A disk's
// face pressed against a concave wall is held by its deepest rim point and the two at +-120
// degrees, as on a plane.
//
// The rims. Past a rim the edge pokes into a body hanging over it: the contact of shapes/
// edge_contact.h with the rim's tangent line at the rim point v nearest to the body's support
// point, which the same kind of iteration finds from the rim point under the centre, followed
// whether the two touch there or not (the tangent line and the circle agree there to second order;
// elsewhere the line lies outside the circle and may miss a body the rim cuts into). Feature
// slots * starts + 0 for the rim at (a0, r0), + 1 for the one at (a1, r1). A cone's apex (a rim
// of radius 0) is a point and makes no contact.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "bagnold/dem/shapes/edge_contact.h"
#include "bagnold/dem/shapes/half_space_contacts.h"
#include "bagnold/dem/walls/cone_wall.h"
#include "bagnold/dem/walls/rigid_convex_side_touches.h"
#include "bagnold/dem/walls/sheet_touching_side.h"

namespace bagnold::dem {

// The cone wall's surface seen from one side: the meridian unit tangent (t_a, t_r) from (a0, r0)
// to (a1, r1) and the unit normal (n_a, n_r) on that side.
struct ConeSide {
  const ConeWall& w;
  double ta, tr, len, na, nr;

  ConeSide(const ConeWall& wall, double side) : w(wall) {
    const double sa = w.a1 - w.a0, sr = w.r1 - w.r0;
    len = std::sqrt(sa * sa + sr * sr);
    ta = sa / len, tr = sr / len;
    const double s = (w.side == ConeWall::Side::inside ? 1.0 : -1.0) * side;
    na = s * tr, nr = -s * ta;
  }

  // The radial unit through x (fixed by the axis on it) and x's meridian coordinates.
  Vec3 radial(const Vec3& x, double& a, double& rho) const {
    const Vec3 d = x - w.base;
    a = dot(d, w.axis);
    const Vec3 r = d - a * w.axis;
    rho = norm(r);
    return rho > 0.0 ? (1.0 / rho) * r : w.any_perpendicular();
  }

  // The surface under x: its unit normal, the signed gap of x above it and where its foot lies on
  // the meridian segment (0 and 1 at its ends).
  struct Foot {
    Vec3 normal;
    double gap, t;
  };
  Foot foot(const Vec3& x) const {
    double a, rho;
    const Vec3 e = radial(x, a, rho);
    return {na * w.axis + nr * e, (a - w.a0) * na + (rho - w.r0) * nr, ((a - w.a0) * ta + (rho - w.r0) * tr) / len};
  }
};

// Where the iteration starts: under the body's centre; for a superquadric also under the ends of
// its three half-axes, since on a curved wall it may touch at several places (an ellipsoid lying
// along a cylinder's axis, by both ends) where a plane touches it at one.
template <class Posed>
constexpr int cone_face_starts(const Posed&) { return 1; }
constexpr int cone_face_starts(const shapes::Superquadric&) { return 7; }

template <class Posed>
Vec3 cone_face_start(const Posed& body, int) { return body.centre; }
inline Vec3 cone_face_start(const shapes::Superquadric& body, int j) {
  if (j == 0) return body.centre;
  const int axis = (j - 1) / 2;
  const double sign = j % 2 == 0 ? -1.0 : 1.0;
  const Vec3 e = axis == 0 ? Vec3{body.half_axes.x, 0, 0} : (axis == 1 ? Vec3{0, body.half_axes.y, 0} : Vec3{0, 0, body.half_axes.z});
  return body.centre + rotate(body.orientation, sign * e);
}

// Body point k of the half-space kernel for the direction n, with its r_eff and feature.
template <class Posed>
Vec3 half_space_point(const Posed& body, const Vec3& n, int k, double& r_eff, shapes::SurfaceFeature& feature) {
  Vec3 x;
  shapes::for_each_half_space_point(body, n, [&](int j, const Vec3& y, double r, shapes::SurfaceFeature f) {
    if (j == k) x = y, r_eff = r, feature = f;
  });
  return x;
}

// The slot whose direction body point k follows: a cylinder's points at +-120 degrees on a rim
// follow its deepest rim point (they only steady a disk on its face, as on a plane); every other
// point is found for itself.
template <class Posed>
constexpr int cone_face_anchor(const Posed&, int k) { return k; }
constexpr int cone_face_anchor(const shapes::Cylinder&, int k) { return k - k % 3; }

// Where the fixed-point iteration does not settle (below): the body's last direction n.
template <class Posed>
Vec3 unsettled_cone_face_direction(const Posed&, const ConeSide&, const Vec3& n, double) { return n; }

// A blocky superquadric's flat face, whose support point jumps across it as n turns, does not
// settle against a wall curved more tightly than it. Its point of greatest depth is then found
// over the surface itself, parametrised by the body-frame direction d from the centre,
// p(d) = d / (sum_i |d_i / a_i|^n)^(1/n) (smooth where the support point is not), by a compass
// search in gnomonic coordinates about the last point's direction down to steps of 1e-12 (a step
// taken only for a gain above 1e-13 of the reach, the depth's round-off); n is then minus the
// surface normal there.
inline Vec3 unsettled_cone_face_direction(const shapes::Superquadric& body, const ConeSide& side, const Vec3& n,
                                          double reach) {
  const Vec3& h = body.half_axes;
  const double e = body.blockiness;
  const Vec3 start = shapes::superquadric_support_point(h, e, rotate_inverse(body.orientation, -1.0 * n));
  const Vec3 d0 = (1.0 / norm(start)) * start, t1 = shapes::perpendicular_to(d0), t2 = cross(d0, t1);
  const auto surface = [&](double a, double b) {
    const Vec3 d = d0 + a * t1 + b * t2;
    const double g = std::pow(std::pow(std::abs(d.x / h.x), e) + std::pow(std::abs(d.y / h.y), e) +
                                  std::pow(std::abs(d.z / h.z), e),
                              1.0 / e);
    return (1.0 / g) * d;
  };
  const auto depth = [&](double a, double b) { return -side.foot(body.centre + rotate(body.orientation, surface(a, b))).gap; };
  double a = 0.0, b = 0.0, best = depth(0.0, 0.0);
  for (double step = 0.1; step > 1e-12;) {
    bool moved = false;
    const double da[4] = {step, -step, 0.0, 0.0}, db[4] = {0.0, 0.0, step, -step};
    for (int m = 0; m < 4; ++m)
      if (const double d = depth(a + da[m], b + db[m]); d > best + 1e-13 * reach) best = d, a += da[m], b += db[m], moved = true;
    if (!moved) step *= 0.5;
  }
  const Vec3 p = surface(a, b);
  const auto gradient = [e](double x, double ax) { return std::copysign(std::pow(std::abs(x), e - 1.0) / std::pow(ax, e), x); };
  const Vec3 outward = rotate(body.orientation, Vec3{gradient(p.x, h.x), gradient(p.y, h.y), gradient(p.z, h.z)});
  return (-1.0 / norm(outward)) * outward;
}

// The direction of body point k's contact with the face seen from `side`: the fixed point of
// n <- n(x_k(n)), started under `start`, within 1e-13 (30 steps at most).
template <class Posed>
Vec3 cone_face_direction(const Posed& body, const ConeSide& side, int k, const Vec3& start, double reach) {
  double r_eff = 0.0;  // set by half_space_point
  shapes::SurfaceFeature feature;
  Vec3 n = side.foot(start).normal;
  for (int it = 0; it < 30; ++it) {
    const Vec3 next = side.foot(half_space_point(body, n, k, r_eff, feature)).normal;
    const bool converged = norm(next - n) < 1e-13;
    n = next;
    if (converged) return n;
  }
  return unsettled_cone_face_direction(body, side, n, reach);
}

// The contact of body point k for the direction n: its depth behind the surface under it, along
// the normal there.
template <class Posed>
shapes::ShapeContact cone_face_contact(const Posed& body, const ConeSide& side, int k, const Vec3& n) {
  double r_eff = 0.0;  // set by half_space_point
  shapes::SurfaceFeature feature;
  const Vec3 x = half_space_point(body, n, k, r_eff, feature);
  const ConeSide::Foot under = side.foot(x);
  return shapes::half_space_contact_at(x, shapes::HalfSpace{x - under.gap * under.normal, under.normal}, r_eff, feature);
}

// The kernel's face contacts from `side`: touching(feature, contact) for each, feature k * starts + j
// for body point k reached from start j. A point reached from an earlier start is kept once: within
// a quarter of the bounding radius of it, it is the same place of contact (where the body's surface
// matches the wall's curvature, the depth is flat there to round-off, and the starts stop at
// different points of the plateau; distinct places are the body's ends, farther apart).
template <class Posed, class F>
void for_each_cone_face_contact(const Posed& body, const ConeSide& side, double reach, F&& touching) {
  const int slots = shapes::half_space_contact_slots(body), starts = cone_face_starts(body);
  Vec3 found[7], anchor_direction;
  for (int k = 0; k < slots; ++k)
    for (int j = 0; j < starts; ++j) {
      const int anchor = cone_face_anchor(body, k);
      if (anchor == k) anchor_direction = cone_face_direction(body, side, k, cone_face_start(body, j), reach);
      const shapes::ShapeContact c = cone_face_contact(body, side, k, anchor_direction);
      const Vec3 x = c.point - (0.5 * c.overlap) * c.normal;
      found[j] = x;
      if (std::any_of(found, found + j, [&](const Vec3& y) { return norm(y - x) < 0.25 * reach; })) continue;
      if (c.touching) touching(k * starts + j, c);
    }
}

// Every face contact from `side`, over the face or not: the convex side's of a cylinder or a
// spherocylinder (rigid_convex_side_touches.h, its features from rim_feature + 2), the kernel's
// otherwise. `rim_feature`: the first feature past the kernel's.
template <class Posed, class F>
void for_each_cone_face_contact_from(const Posed& body, const ConeSide& side, double reach, int rim_feature, F&& touching) {
  if constexpr (has_convex_side_contacts<Posed>)
    if (side.nr > 0.0) return for_each_convex_side_contact(body, side, rim_feature + 2, touching);
  for_each_cone_face_contact(body, side, reach, touching);
}

// `reach`: the body's bounding radius.
template <class Posed, class F>
void rigid_touches(const ConeWall& w, const Posed& body, double reach, F&& touching) {
  if (!w.touch(body.centre, reach).touching) return;  // out of reach: the common case
  const int rim_feature = shapes::half_space_contact_slots(body) * cone_face_starts(body);
  // The side (sheet_touching_side.h, the rule of the flat sheets): at a rim, the side of the body at
  // the rim's tangent line nearest to its centre (a rod leaning over an orifice's rim, its centre
  // already below the face's level, reaches over the face from above and is held by the rim); a
  // cone's apex (a rim of radius 0) has none.
  const ConeSide up(w, 1.0);
  const auto over_face = [&](const Vec3& x) {
    const double t = up.foot(x).t;
    return t >= 0.0 && t <= 1.0;
  };
  const auto contacts_from = [&](double side, auto&& f) {
    for_each_cone_face_contact_from(body, ConeSide(w, side), reach, rim_feature, f);
  };
  const auto rim_side = [&] {
    const int rim = up.foot(body.centre).t < 0.0 ? 0 : 1;
    const double rr = rim == 0 ? w.r0 : w.r1;
    if (!(rr > 0.0)) return 0.0;
    double a, rho;
    const Vec3 e = up.radial(body.centre, a, rho);
    const Vec3 at = w.base + (rim == 0 ? w.a0 : w.a1) * w.axis + rr * e;
    const double out = rim == 0 ? -1.0 : 1.0;
    return shapes::side_across_edge(body, at, up.na * w.axis + up.nr * e, out * (up.ta * w.axis + up.tr * e));
  };
  const ConeSide s(w, sheet_touching_side(body.centre, up.foot(body.centre).gap >= 0.0 ? 1.0 : -1.0, over_face,
                                          contacts_from, rim_side));
  for_each_cone_face_contact_from(body, s, reach, rim_feature, [&](int feature, const shapes::ShapeContact& c) {
    if (over_face(c.point)) touching(feature, c);
  });
  for (int rim = 0; rim < 2; ++rim) {
    const double ra = rim == 0 ? w.a0 : w.a1, rr = rim == 0 ? w.r0 : w.r1;
    if (rr <= 0.0) continue;
    const double beyond = rim == 0 ? -1.0 : 1.0;  // along the meridian, out past this rim
    // The rim point v and the edge there: its tangent line, the sheet's normal and the meridian's
    // outward tangent, in the meridian through x.
    const auto rim_edge = [&](const Vec3& x, Vec3& v, Vec3& along, Vec3& n, Vec3& out) {
      double a, rho;
      const Vec3 e = s.radial(x, a, rho);
      v = w.base + ra * w.axis + rr * e;
      along = cross(w.axis, e), n = s.na * w.axis + s.nr * e, out = beyond * (s.ta * w.axis + s.tr * e);
    };
    Vec3 v, along, n, out;
    rim_edge(body.centre, v, along, n, out);
    if (norm(body.centre - v) >= reach) continue;  // the rim's nearest point is out of reach
    // Where the face holds the body under its centre (edge_contact's test), the face's contact
    // carries it: the body's point deepest towards the face lies over it, and its meridian is no
    // rim contact's (on a pillar's convex side the tangent line there would rise into a rod lying
    // on the face).
    if (shapes::face_holds_across_edge(body, v, n, out)) continue;
    // The rim point whose meridian holds the body's point nearest to the rim, or deepest past it:
    // the fixed point of v <- the rim point under the support point of least separation from the
    // tangent line at v, followed whether the two touch there or not (a tangent line lies outside
    // the circle, so the one under the centre may miss a body the rim cuts into elsewhere). To
    // 1e-6 of the reach: the tangent line then misses the circle at the contact by the sagitta,
    // 1e-12 of the reach squared over the rim's radius, and the support point's round-off (the
    // refined direction's 1e-10 rad) moves v by 1e-9 of the reach, where a tighter test stalls.
    for (int it = 0; it < 20; ++it) {
      const Vec3 previous = v;
      rim_edge(shapes::least_edge_separation(body, v, n, out, std::numbers::pi).support.point, v, along, n, out);
      if (norm(v - previous) < 1e-6 * reach) break;
    }
    if (const auto contact = shapes::edge_contact(body, v - (2.0 * reach) * along, v + (2.0 * reach) * along, n, out,
                                                  std::numbers::pi))
      touching(rim_feature + rim, *contact);
  }
}

}  // namespace bagnold::dem
