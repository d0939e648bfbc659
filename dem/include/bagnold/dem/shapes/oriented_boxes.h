#pragma once
// Whether two oriented boxes overlap, by the separating-axis theorem (Gottschalk, Lin and Manocha
// 1996): two convex boxes are disjoint exactly when their projections on one of 15 axes (the 3 + 3
// face normals and the 9 cross products of an edge of each) are disjoint. A cheap exact pre-check
// before an iterative narrow phase for bodies that fill their box (superquadrics), as Podlozhnyuk
// et al. 2017 use it. The gap between the projections on a unit axis is a lower bound of the
// distance of the boxes, hence of any bodies inside them: the boxes' clearance, the largest such
// gap, is what the pair loop's separation margins keep for a pair proven apart by its boxes
// (rigid/separation_margins.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include "bagnold/dem/quaternion.h"

namespace bagnold::dem::shapes {

// Calls axis(distance, reach, length2) for each of the 15 axes L (unnormalised, |L|^2 = length2):
// the projection |t.L| of the offset t of the centres and the sum of the boxes' projected
// half-widths, until it returns true.
template <class F>
void for_each_separating_axis(const Vec3& centre_a, const Quaternion& q_a, const Vec3& half_a, const Vec3& centre_b,
                              const Quaternion& q_b, const Vec3& half_b, F&& axis) {
  // In a's frame: b's axes are the columns of R = R_a^T R_b, its centre t.
  const Vec3 t = rotate_inverse(q_a, centre_b - centre_a);
  const Vec3 b_axes[3] = {rotate_inverse(q_a, rotate(q_b, {1, 0, 0})), rotate_inverse(q_a, rotate(q_b, {0, 1, 0})),
                          rotate_inverse(q_a, rotate(q_b, {0, 0, 1}))};
  double r[3][3], abs_r[3][3];  // r[i][j] = e_i . b_j
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      r[i][j] = b_axes[j][i];
      abs_r[i][j] = std::abs(r[i][j]) + 1e-12;  // near-parallel edges make the cross axes ~0
    }
  const double ea[3] = {half_a.x, half_a.y, half_a.z}, eb[3] = {half_b.x, half_b.y, half_b.z};
  const double tt[3] = {t.x, t.y, t.z};
  for (int i = 0; i < 3; ++i)  // a's face normals
    if (axis(std::abs(tt[i]), ea[i] + eb[0] * abs_r[i][0] + eb[1] * abs_r[i][1] + eb[2] * abs_r[i][2], 1.0)) return;
  for (int j = 0; j < 3; ++j) {  // b's face normals
    const double proj = tt[0] * r[0][j] + tt[1] * r[1][j] + tt[2] * r[2][j];
    if (axis(std::abs(proj), eb[j] + ea[0] * abs_r[0][j] + ea[1] * abs_r[1][j] + ea[2] * abs_r[2][j], 1.0)) return;
  }
  for (int i = 0; i < 3; ++i)  // e_i x b_j, of length |b_j across e_i|
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ea[i1] * abs_r[i2][j] + ea[i2] * abs_r[i1][j];
      const double rb = eb[j1] * abs_r[i][j2] + eb[j2] * abs_r[i][j1];
      if (axis(std::abs(tt[i2] * r[i1][j] - tt[i1] * r[i2][j]), ra + rb, r[i1][j] * r[i1][j] + r[i2][j] * r[i2][j])) return;
    }
}

inline bool oriented_boxes_overlap(const Vec3& centre_a, const Quaternion& q_a, const Vec3& half_a,
                                   const Vec3& centre_b, const Quaternion& q_b, const Vec3& half_b) {
  bool separated = false;
  for_each_separating_axis(centre_a, q_a, half_a, centre_b, q_b, half_b, [&](double distance, double reach, double) {
    return separated = distance > reach;
  });
  return !separated;
}

// The largest gap of the projections on the unit axes, <= 0 where the boxes overlap. Cross axes
// shorter than 1e-6 (nearly parallel edges, where round-off in t.L would be magnified) are left
// out: their gap is nearly that of a face normal's.
inline double oriented_boxes_clearance(const Vec3& centre_a, const Quaternion& q_a, const Vec3& half_a,
                                       const Vec3& centre_b, const Quaternion& q_b, const Vec3& half_b) {
  double clearance = -std::numeric_limits<double>::infinity();
  for_each_separating_axis(centre_a, q_a, half_a, centre_b, q_b, half_b,
                           [&](double distance, double reach, double length2) {
                             if (length2 > 1e-12) clearance = std::max(clearance, (distance - reach) / std::sqrt(length2));
                             return false;
                           });
  return clearance;
}

}  // namespace bagnold::dem::shapes
