#pragma once
// A finite planar patch: the rectangle centre + s a + t b, |s|, |t| <= 1, with orthogonal half-edge
// vectors a and b. It is a two-sided sheet: the point of the rectangle nearest to a sphere centre x
// is the projection onto the plane clamped to the rectangle,
//   q = centre + clamp((x - centre).a / |a|^2, -1, 1) a + clamp((x - centre).b / |b|^2, -1, 1) b,
// and the sphere touches it when |x - q| < r, with normal (x - q) / |x - q|. Over the face that is
// the face normal; past an edge or a corner it turns continuously towards the centre, so a sphere
// rolls over an edge without a jump in force. (A centre exactly on the sheet takes the side a x b.)
#include <algorithm>
#include <cmath>

#include "bagnold/dem/walls/wall_touch.h"

namespace bagnold::dem {

struct RectangleWall {
  Vec3 centre;           // m
  Vec3 half_edge_a;      // a, m
  Vec3 half_edge_b;      // b, orthogonal to a, m

  Vec3 nearest_point(const Vec3& x) const {
    const Vec3 d = x - centre;
    const double s = std::clamp(dot(d, half_edge_a) / norm2(half_edge_a), -1.0, 1.0);
    const double t = std::clamp(dot(d, half_edge_b) / norm2(half_edge_b), -1.0, 1.0);
    return centre + s * half_edge_a + t * half_edge_b;
  }

  WallTouch touch(const Vec3& x, double r) const {
    const Vec3 gap = x - nearest_point(x);
    const double dist2 = norm2(gap);
    if (dist2 >= r * r) return {};
    if (dist2 == 0.0) {
      const Vec3 n = cross(half_edge_a, half_edge_b);
      return {true, (1.0 / norm(n)) * n, r};
    }
    const double dist = std::sqrt(dist2);
    return {true, (1.0 / dist) * gap, r - dist};
  }
};

}  // namespace bagnold::dem
