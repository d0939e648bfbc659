#pragma once
// Contact of a convex rigid body with a straight edge of a wall: the free edge of a rectangle or of
// a mesh, or a mesh's convex crease (walls/rigid_wall_touches.h), where the face contacts of
// half_space_contacts.h stop. Exact for every convex shape, from its support function alone.
//
// For convex bodies B and E the shortest translation of B along a unit u that separates them is
//   delta(u) = h_B(-u) + h_E(u),   h the support function (max over the body of x . u),
// and the penetration depth is its minimum over u (the pair tests' reference,
// test_pair_contacts_brute_force.cpp). Near an edge through v with direction e the directions that
// matter are those of the edge's normal cone, u(theta) = cos(theta) n + sin(theta) m, perpendicular
// to e, from the face normal n (towards the body) over the in-plane outward normal m, for theta in
// [0, theta_max] (pi for a free edge of a two-sided sheet, the turn from one face's normal to the
// other's for a crease); there h_E(u) = v . u. The minimum over theta is found by a scan of 32
// directions and golden-section refinement around the best to 1e-10 rad.
//
// The edge carries the contact only where the minimum lies inside the cone: while the body's
// deepest point s lies over the face, d delta / d theta = (v - s) . m > 0 at theta = 0, the
// minimum is there and the face contact holds the body; as that point crosses the edge the
// minimum leaves theta = 0 continuously, with the face contact's overlap. The contact point is the middle of the
// overlap along u from the body's support point; it must lie within the edge's length (a body past
// an end of the edge is a vertex contact, which is not made).
//
// The body's points are one: a flat face or a side lying across an edge touches it through its
// single support point, so a flat-lying rod crossing a free edge is held over the face by its rim
// point there and, once tilted over the edge, at the edge; between the two its support at the edge
// appears with the face contact's overlap (the documented discontinuity of a flat body on an edge).
// Rods (cylinders, spherocylinders, glued rods) do not go through it: they touch an edge at each end
// piece, continuously (rod_edge_contacts.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "bagnold/dem/shapes/half_space_contacts.h"

namespace bagnold::dem::shapes {

// The support function h(u) of the body and a point attaining it, for a unit u.
struct Support {
  double value;
  Vec3 point;
};

inline Support support(const Sphere& s, const Vec3& u) { return {dot(s.centre, u) + s.radius, s.centre + s.radius * u}; }

inline Support support(const Spherocylinder& s, const Vec3& u) {
  const Vec3 end = s.centre + (dot(s.axis, u) >= 0.0 ? s.half_length : -s.half_length) * s.axis;
  return {dot(end, u) + s.radius, end + s.radius * u};
}

inline Support support(const Cylinder& c, const Vec3& u) {
  const double along = dot(c.axis, u);
  const Vec3 radial = u - along * c.axis;
  const double rn = norm(radial);
  // Along the axis (rn below 1e-12, round-off with no direction) the face's centre: h(u) is then
  // missed by r rn < 1e-12 r.
  const Vec3 x = c.centre + (along >= 0.0 ? c.half_length : -c.half_length) * c.axis +
                 (rn > 1e-12 ? c.radius / rn : 0.0) * radial;
  return {dot(x, u), x};
}

inline Support support(const SphereChain& c, const Vec3& u) {
  // The support is linear along the chain: its end sphere in the direction of u.
  const Vec3 end = c.sphere_centre(dot(c.axis, u) >= 0.0 ? c.count - 1 : 0);
  return {dot(end, u) + c.radius, end + c.radius * u};
}

inline Support support(const Superquadric& s, const Vec3& u) {
  const Vec3 x = s.centre + rotate(s.orientation, superquadric_support_point(s.half_axes, s.blockiness,
                                                                              rotate_inverse(s.orientation, u)));
  return {dot(x, u), x};
}

// The contact of a body with a wall's sharp edge or corner along u, the body's support point s in
// -u lying `overlap` behind it: the point in the middle of the overlap.
inline ShapeContact sharp_feature_contact(const Support& s, const Vec3& u, double overlap) {
  ShapeContact c;
  c.touching = true;
  c.overlap = overlap;
  c.normal = u;
  c.point = s.point + (0.5 * overlap) * u;
  c.r_eff = std::numeric_limits<double>::infinity();  // sharp: capped by the caller
  c.feature_i = SurfaceFeature::side;
  c.feature_j = SurfaceFeature::edge;
  return c;
}

// The least separation delta(u) = h_B(-u) + v0 . u of `body` from the edge through v0 over its
// normals u(theta) = cos(theta) n + sin(theta) m, theta in [0, theta_max]: the direction u, the
// body's support point in -u (its point nearest to the edge's line, or deepest behind it), delta
// there (< 0 apart), and whether the scan found it at theta_max (the other face's normal).
struct EdgeSeparation {
  Vec3 direction;
  Support support;
  double delta;
  bool at_far_face;
};

// With `touching_only`, a scan that finds the body apart or at the far face is not refined (the
// contact's caller has no use for it: edge_contact's cost on every body near an edge), and stops at
// the first direction that separates them (its delta <= 0 is returned: apart is all the caller
// needs to know).
template <class Posed>
EdgeSeparation least_edge_separation(const Posed& body, const Vec3& v0, const Vec3& n, const Vec3& m, double theta_max,
                                     bool touching_only = false) {
  const auto direction = [&](double theta) { return std::cos(theta) * n + std::sin(theta) * m; };
  const auto overlap = [&](double theta) {
    const Vec3 u = direction(theta);
    return support(body, -1.0 * u).value + dot(v0, u);
  };
  constexpr int scan = 32;
  int best = 0;
  double best_overlap = overlap(0.0);
  for (int k = 1; k <= scan && !(touching_only && best_overlap <= 0.0); ++k) {
    const double o = overlap(theta_max * k / scan);
    if (o < best_overlap) best = k, best_overlap = o;
  }
  if (touching_only && (best == scan || best_overlap <= 0.0)) return {{}, {}, best_overlap, best == scan};
  // Golden section on the scan's bracket around the best direction.
  constexpr double golden = 0.61803398874989485;
  double lo = theta_max * std::max(best - 1, 0) / scan, hi = theta_max * std::min(best + 1, scan) / scan;
  double a = hi - golden * (hi - lo), b = lo + golden * (hi - lo), fa = overlap(a), fb = overlap(b);
  while (hi - lo > 1e-10) {
    if (fa < fb) {
      hi = b, b = a, fb = fa, a = hi - golden * (hi - lo), fa = overlap(a);
    } else {
      lo = a, a = b, fa = fb, b = lo + golden * (hi - lo), fb = overlap(b);
    }
  }
  const Vec3 u = direction(0.5 * (lo + hi));
  const Support s = support(body, -1.0 * u);
  return {u, s, s.value + dot(v0, u), best == scan};
}

// Whether the face holds the body at the edge through v0 (face normal n, in-plane outward normal
// m): unless its deepest point lies beyond the edge, d delta / d theta < 0 at theta = 0+; the
// support point just inside the cone breaks a tie (a side or a face lying parallel to the face)
// towards the face, which then carries it.
template <class Posed>
bool face_holds_across_edge(const Posed& body, const Vec3& v0, const Vec3& n, const Vec3& m) {
  const Vec3 just_inside = std::cos(1e-9) * n + std::sin(1e-9) * m;
  return dot(support(body, -1.0 * just_inside).point - v0, m) <= 0.0;
}

// The contact of `body` with the edge from v0 to v1 of a wall whose face has unit normal n (towards
// the body) and whose unit in-plane normal m points out of the face across the edge; the cone
// spans theta in [0, theta_max]. Empty when apart or when the face or a vertex carries the contact.
template <class Posed>
std::optional<ShapeContact> edge_contact(const Posed& body, const Vec3& v0, const Vec3& v1, const Vec3& n,
                                         const Vec3& m, double theta_max) {
  if (face_holds_across_edge(body, v0, n, m)) return {};
  const EdgeSeparation least = least_edge_separation(body, v0, n, m, theta_max, true);
  if (least.at_far_face || !(least.delta > 0.0)) return {};  // the other face carries it, or apart
  const Vec3 e = v1 - v0;
  const double t = dot(least.support.point - v0, e) / norm2(e);
  if (t < 0.0 || t > 1.0) return {};  // beyond an end: a vertex's contact
  return sharp_feature_contact(least.support, least.direction, least.delta);
}

// The side of a two-sided sheet's free edge through v0 on which a body lies, for a face of unit
// normal n with the unit in-plane normal m pointing out of the face across the edge: the sign of
// n . u at the direction u of least separation delta(u) = h_B(-u) + v0 . u (edge_contact's) over
// the edge's normals u(theta) = cos(theta) n + sin(theta) m, theta in [0, pi], from a scan pi / 64
// apart. That direction points from the edge to the body's nearest part whether the body touches
// the edge or not; 0 where it lies in the plane (a tie).
template <class Posed>
double side_across_edge(const Posed& body, const Vec3& v0, const Vec3& n, const Vec3& m) {
  constexpr int scan = 64;
  double best = std::numeric_limits<double>::infinity(), side = 0.0;
  for (int k = 0; k <= scan; ++k) {
    const double theta = std::numbers::pi * k / scan;
    const Vec3 u = std::cos(theta) * n + std::sin(theta) * m;
    const double delta = support(body, -1.0 * u).value + dot(v0, u);
    if (delta < best) best = delta, side = 2 * k < scan ? 1.0 : (2 * k > scan ? -1.0 : 0.0);
  }
  return side;
}

}  // namespace bagnold::dem::shapes
