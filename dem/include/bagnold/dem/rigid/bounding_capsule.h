#pragma once
// The bounding capsule of a rigid body: the points within `radius` of the segment centre + s axis,
// |s| <= half_length, that contains the body. For an elongated body it is much tighter than the
// bounding sphere: two cylinders of AR 2 side by side have overlapping bounding spheres (R = 2.24 r)
// up to a centre distance of 4.5 r, but overlapping capsules only up to 2 r. The pair loop's
// candidate list is built on it (capsule_candidates.h): two bodies whose capsules are apart are
// apart.
#include <algorithm>
#include <cmath>

#include "bagnold/dem/rigid/body_shape.h"

namespace bagnold::dem {

struct BoundingCapsule {
  double half_length;  // of the axis segment, m
  double radius;       // m
};

// Spherocylinder and glued-sphere rod: the shape itself, and the spherocylinder of the sphere centres.
inline BoundingCapsule bounding_capsule(const SpherocylinderBody& b) { return {b.half_length, b.radius}; }
inline BoundingCapsule bounding_capsule(const GluedSphereRodBody& b) { return {b.half_length, b.radius}; }

// A cylinder lies inside the capsule of its axis segment and radius. For a disk (h < r) that capsule
// reaches further than the bounding sphere (h + r > sqrt(h^2 + r^2)) and across the axis no less,
// so a disk keeps its bounding sphere (a capsule of zero length).
inline BoundingCapsule bounding_capsule(const CylinderBody& b) {
  return b.half_length >= b.radius ? BoundingCapsule{b.half_length, b.radius} : BoundingCapsule{0.0, b.bounding_radius()};
}

// (|x|^n + |y|^n) / r^n + |z / h|^n <= 1 implies |z| <= h and |x|^n + |y|^n <= r^n, whose farthest
// point from the axis lies on the diagonal |x| = |y| = r 2^(-1/n) for n > 2, at r 2^(1/2 - 1/n)
// (1.19 r at n = 4, 1.32 r at n = 10), and on an axis (r) for n <= 2: the superquadric lies inside
// the cylinder of that radius and half-length h, hence inside its capsule; disk-like ones keep the
// bounding sphere, as disks do.
inline BoundingCapsule bounding_capsule(const SuperquadricBody& b) {
  const double across = b.radius * std::max(1.0, std::pow(2.0, 0.5 - 1.0 / b.blockiness));
  return b.half_length >= across ? BoundingCapsule{b.half_length, across} : BoundingCapsule{0.0, b.bounding_radius()};
}

}  // namespace bagnold::dem
