#pragma once
// What the narrow phase needs to know about a flat-ended cylinder: its support function, the part of
// its surface that is extreme in a given direction, and the curvature of that part.
#include <algorithm>
#include <cmath>

#include "bagnold/dem/shapes/contact_curvature.h"
#include "bagnold/dem/shapes/shape_contact.h"
#include "bagnold/dem/shapes/shapes.h"

namespace bagnold::dem::shapes {

// A face or a side is taken as exactly facing the direction u when the angle between them is below
// this (in radians; the height difference across the feature is then below 1e-6 of its size).
inline constexpr double flat_feature_tolerance = 1e-6;

// h(u) = max over the cylinder of x . u = c.u + h |u.a| + r |u - (u.a) a| for unit u: the cylinder is
// the Minkowski sum of its axis segment and a disk, and support functions add. The radial part is
// the norm of the vector u - (u.a) a, not sqrt(1 - (u.a)^2), which cancels catastrophically near the
// axis (an error of r 1e-8 at 1e-8 rad from a face normal).
inline double cylinder_support(const Cylinder& c, const Vec3& u) {
  const double ua = dot(u, c.axis);
  return dot(c.centre, u) + c.half_length * std::abs(ua) + c.radius * norm(u - ua * c.axis);
}

// The set of points where x . u is maximal: a face (disk), a side generator (segment) or a point of
// an edge.
struct CylinderFeature {
  SurfaceFeature kind;
  Vec3 centre;     // disk centre, segment midpoint, or the edge point
  Vec3 direction;  // segment direction (the axis) for a side; disk normal (the axis) for a face
  double extent;   // disk radius or segment half-length; 0 for an edge point
};

inline CylinderFeature cylinder_support_feature(const Cylinder& c, const Vec3& u) {
  const double ua = dot(u, c.axis);
  const Vec3 radial = u - ua * c.axis;
  const double radial_norm = norm(radial);
  const Vec3 end = c.centre + std::copysign(c.half_length, ua) * c.axis;
  if (radial_norm <= flat_feature_tolerance) return {SurfaceFeature::face, end, c.axis, c.radius};
  const Vec3 rim = (c.radius / radial_norm) * radial;
  if (std::abs(ua) <= flat_feature_tolerance) return {SurfaceFeature::side, c.centre + rim, c.axis, c.half_length};
  return {SurfaceFeature::edge, end + rim, c.axis, 0.0};
}

// Curvature of the feature at outward normal n: a face is flat, a side is curved around the axis,
// and an edge gets the convention of contact_curvature.h (a sphere of the cylinder's radius).
inline Tensor3 cylinder_feature_curvature(const Cylinder& c, SurfaceFeature kind, const Vec3& n) {
  switch (kind) {
    case SurfaceFeature::face: return Tensor3{};
    case SurfaceFeature::side: return cylinder_side_curvature(n, c.axis, c.radius);
    default: return sphere_curvature(n, c.radius);
  }
}

}  // namespace bagnold::dem::shapes
