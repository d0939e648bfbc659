#pragma once
// The contacts of a rigid body with a wall's straight edge (a rectangle's or a mesh's free edge, a
// mesh's convex crease: walls/rigid_wall_touches.h), for every shape: where the one contact of
// edge_contact.h would jump.
//
// edge_contact's contact is exact, but it is one point, the body's support point in -u* (u* the
// direction of least separation delta(u) = h_B(-u) + v0 . u over the edge's normal cone). A rod
// lying along the edge has a segment or a face for its support set there; support() picks one end
// of it by the sign of axis . u*, which flips as the rod rocks by round-off, and the contact jumps
// from end to end: its torque flips and its tangential spring moves the rod's length (a rod wedged
// between a hopper's gate and the edge of its orifice crept into the wedge that way).
//
// Instead a rod (a cylinder or a spherocylinder, axis x(s) = c + s a, |s| <= h) is carried along
// the edge as a plane carries it lying flat (half_space_contacts.h) and as the convex side of a
// cone does (walls/rigid_convex_side_touches.h, whose tent this is; an edge is a convex side of
// radius 0):
//  * each end piece, the face disk of a cylinder at s = +-h or the end sphere of a spherocylinder,
//    touches the edge as a body of its own: edge_contact of the piece, exact, with its own depth
//    D(+-h), where the edge carries the piece (its deepest point past the edge, inside the edge's
//    length). A rod lying along the edge, pitched so that the edge cuts deeper into one end than
//    the other, has these two contacts alone, the depths of its ends, as the plane's two rim
//    contacts of a rod lying on it (their sum is the linear-spring line contact's load, k L times
//    the mean depth; their moment is that of the plane's two rims, 3 times the line's);
//  * the body's own exact contact Delta = delta(u*) at its point x(s*) (below), less the chord of
//    the ends' depths at s*, the tent
//      E = Delta - [D+(-h) (h - s*) + D+(h) (h + s*)] / (2h),   D+ = max(D, 0),
//    each end's D+ its least separation over the whole cone, whichever of the face, the edge or
//    the far face carries it (so that an end crossing from the face to the edge leaves E as it
//    was). A rod crossing the edge (ends clear) has the tent alone, with the exact depth at the
//    exact point. E >= 0: each end piece is a part of the body, so D(+-h) <= Delta. It vanishes
//    where the support point is an end whose piece has the body's depth (a rod lying along the
//    edge), so that as the deeper end changes sides the tent is not there to jump; a tent below
//    1e-12 r (round-off of the depths) is no contact.
// s*: where the support set in -u* is one point (an end's rim or sphere) its axial offset, +-h;
// where it is a generator (u* perpendicular to the axis to 1e-9, the minimiser of delta sitting on
// its kink there), the point of that generator nearest to the edge's line, where the line crosses
// under it, clamped to the rod (the middle of the overlap if they are parallel, where E = 0). The
// two agree where the minimum leaves the kink: the crossing then reaches the end.
// The face holds the whole body (edge_contact's test) where its deepest point lies over the face:
// no tent, and each end piece is carried by the face or by the edge as its own deepest point lies.
// A body wholly on its side of the face's plane (which holds the edge), or apart from the edge
// where the face does not hold it, has no contacts and costs one support, or edge_contact's scan:
// its end pieces are parts of it. Features: 0 the tent, 1 + f end f (f = 0 at +h).
//
// A glued-sphere rod is its spheres: one exact edge contact per sphere, as on a plane (feature k
// for sphere k). A sphere and a superquadric (strictly convex: its support point moves
// continuously with the pose) keep edge_contact's one contact, feature 0.
#include <cmath>
#include <optional>
#include <type_traits>

#include "bagnold/dem/shapes/edge_contact.h"
#include "bagnold/dem/shapes/segment_closest_points.h"

namespace bagnold::dem::shapes {

// The features an edge gives the body's contacts.
constexpr int edge_contact_slots(const Sphere&) { return 1; }
constexpr int edge_contact_slots(const Superquadric&) { return 1; }
constexpr int edge_contact_slots(const Cylinder&) { return 3; }
constexpr int edge_contact_slots(const Spherocylinder&) { return 3; }
constexpr int edge_contact_slots(const SphereChain& c) { return c.count; }

// The end piece at axial offset `at`.
inline Cylinder rod_end_piece(const Cylinder& c, double at) { return {c.centre + at * c.axis, c.axis, 0.0, c.radius}; }
inline Sphere rod_end_piece(const Spherocylinder& s, double at) { return {s.centre + at * s.axis, s.radius}; }

// An end piece's least separation from the edge over the cone (D above; exact where positive, the
// first separating sample's where the piece is apart: only max(D, 0) is used) and its contact where
// the edge carries it.
struct EndAtEdge {
  double depth;
  std::optional<ShapeContact> contact;
};

template <class Piece>
EndAtEdge end_at_edge(const Piece& piece, const Vec3& v0, const Vec3& e, const Vec3& n, const Vec3& m,
                      double theta_max) {
  // Held by the face: its least separation is its depth behind the face's plane.
  if (face_holds_across_edge(piece, v0, n, m)) return {support(piece, -1.0 * n).value + dot(v0, n), {}};
  const EdgeSeparation least = least_edge_separation(piece, v0, n, m, theta_max, true);
  if (least.at_far_face || !(least.delta > 0.0)) return {least.delta, {}};
  const double t = dot(least.support.point - v0, e) / norm2(e);
  if (t < 0.0 || t > 1.0) return {least.delta, {}};  // beyond an end of the edge: the corner's
  return {least.delta, sharp_feature_contact(least.support, least.direction, least.delta)};
}

// Whether the body lies wholly on its side of the face's plane, which holds the edge: it touches
// no part of the edge (the common case of a body near an edge, at no cost beyond one support).
template <class Posed>
bool clear_of_edge_plane(const Posed& body, const Vec3& v0, const Vec3& n) {
  return !(support(body, -1.0 * n).value + dot(v0, n) > 0.0);
}

// touching(j, contact) for the contacts (above) of `body` with the edge from v0 to v1 of a face of
// unit normal n (towards the body), m the unit in-plane normal out of the face across the edge,
// the cone spanning theta in [0, theta_max].
template <class Rod, class F>
  requires(std::is_same_v<Rod, Cylinder> || std::is_same_v<Rod, Spherocylinder>)
void for_each_edge_contact(const Rod& body, const Vec3& v0, const Vec3& v1, const Vec3& n, const Vec3& m,
                           double theta_max, F&& touching) {
  if (clear_of_edge_plane(body, v0, n)) return;
  // Where the face does not hold the body, its least separation; apart, so are its end pieces.
  std::optional<EdgeSeparation> least;
  if (!face_holds_across_edge(body, v0, n, m)) {
    least = least_edge_separation(body, v0, n, m, theta_max, true);
    if (!(least->delta > 0.0)) return;
  }
  const Vec3 e = v1 - v0;
  const double h = body.half_length;
  const EndAtEdge end[2] = {end_at_edge(rod_end_piece(body, h), v0, e, n, m, theta_max),
                            end_at_edge(rod_end_piece(body, -h), v0, e, n, m, theta_max)};
  std::optional<ShapeContact> tent;
  if (least && !least->at_far_face) {
    const Vec3& p = least->support.point;
    const double at_p = dot(p - body.centre, body.axis);
    double s = at_p;
    if (std::abs(dot(body.axis, least->direction)) <= 1e-9) {
      const double length = norm(e);
      s = segment_closest_points(p - at_p * body.axis, body.axis, h, v0 + 0.5 * e, (1.0 / length) * e,
                                 0.5 * length).s;
    }
    const double chord = (std::max(end[1].depth, 0.0) * (h - s) + std::max(end[0].depth, 0.0) * (h + s)) / (2.0 * h);
    const Vec3 x = p + (s - at_p) * body.axis;
    const double t = dot(x - v0, e) / norm2(e);
    if (const double excess = least->delta - chord; excess > 1e-12 * body.radius && t >= 0.0 && t <= 1.0)
      tent = sharp_feature_contact({least->support.value, x}, least->direction, excess);
  }
  if (tent) touching(0, *tent);
  for (int f = 0; f < 2; ++f)
    if (end[f].contact) touching(1 + f, *end[f].contact);
}

template <class F>
void for_each_edge_contact(const SphereChain& body, const Vec3& v0, const Vec3& v1, const Vec3& n, const Vec3& m,
                           double theta_max, F&& touching) {
  if (clear_of_edge_plane(body, v0, n)) return;  // (its support function is its spheres' hull's)
  for (int k = 0; k < body.count; ++k)
    if (const auto c = edge_contact(Sphere{body.sphere_centre(k), body.radius}, v0, v1, n, m, theta_max)) touching(k, *c);
}

template <class Posed, class F>
  requires(std::is_same_v<Posed, Sphere> || std::is_same_v<Posed, Superquadric>)
void for_each_edge_contact(const Posed& body, const Vec3& v0, const Vec3& v1, const Vec3& n, const Vec3& m,
                           double theta_max, F&& touching) {
  if (const auto c = edge_contact(body, v0, v1, n, m, theta_max)) touching(0, *c);
}

}  // namespace bagnold::dem::shapes
