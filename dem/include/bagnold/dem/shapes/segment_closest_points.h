#pragma once
// Closest points of two segments x_i(s) = c_i + s a_i, |s| <= h_i and x_j(t) = c_j + t a_j, |t| <= h_j
// (a_i, a_j unit): the core of every spherocylinder contact and of the cylinder side-side contact.
#include "bagnold/dem/vec3.h"

namespace bagnold::dem::shapes {

struct SegmentParameters {
  double s;  // on segment i
  double t;  // on segment j
};

// Exact minimiser of |x_i(s) - x_j(t)|. When the segments are parallel (to 1e-12 in sin^2 of the
// angle) the minimisers form an interval; the middle of the overlap of the two segments, seen along
// their common direction, is returned, so that a parallel contact sits at the centre of its line of
// contact.
SegmentParameters segment_closest_points(const Vec3& c_i, const Vec3& a_i, double h_i, const Vec3& c_j, const Vec3& a_j,
                                         double h_j);

}  // namespace bagnold::dem::shapes
