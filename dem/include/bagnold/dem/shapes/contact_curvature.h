#pragma once
// Curvature of the surfaces at a contact and the Hertz equivalent radius it implies.
//
// Near the contact the gap between two convex surfaces is, to second order, g(x) = x.K x / 2 for x in
// the tangent plane, with K = K_i + K_j the sum of the two surfaces' curvature tensors (each a
// symmetric tensor acting on the tangent plane, zero along the normal). Hertz's solution depends on K
// only through det K (and the ellipticity, which we neglect): it is that of a sphere of radius
//   R_eff = 1 / sqrt(det K)          (det over the tangent plane),
// which gives R_i R_j / (R_i + R_j) for two spheres and sqrt(R_i R_j) for crossed cylinders. det K = 0
// (parallel cylinders, flat on flat, a side on a face) is a conformal line or area contact that
// Hertz's point-contact law does not describe: R_eff = +infinity there.
//
// A cylinder's sharp edge has no finite curvature across it. By convention (documented, not
// derived) it is given the isotropic curvature 1/r of a sphere of the cylinder's radius r, so that
// an edge contact is treated like that sphere touching the other surface.
#include <cmath>
#include <limits>

#include "bagnold/dem/vec3.h"

namespace bagnold::dem::shapes {

// Curvature tensor of a sphere of radius r at the point with outward normal n: (I - n n) / r.
inline Tensor3 sphere_curvature(const Vec3& n, double r) {
  Tensor3 k;
  for (int a = 0; a < 3; ++a) k.a[a][a] = 1.0 / r;
  k.add_outer((-1.0 / r) * n, n);
  return k;
}

// Curvature of a cylinder's lateral surface (radius r, axis direction `axis`) at outward normal n:
// 1/r around the axis, zero along it: (I - n n - t t) / r with t the axis projected on the tangent plane.
inline Tensor3 cylinder_side_curvature(const Vec3& n, const Vec3& axis, double r) {
  Tensor3 k = sphere_curvature(n, r);
  Vec3 t = axis - dot(axis, n) * n;
  t *= 1.0 / norm(t);
  k.add_outer((-1.0 / r) * t, t);
  return k;
}

// 1 / sqrt(det K) on the tangent plane of the symmetric K = k_i + k_j (both zero along the normal):
// the tangent-plane determinant is K's second invariant (tr(K)^2 - tr(K^2)) / 2.
inline double hertz_equivalent_radius(const Tensor3& k_i, const Tensor3& k_j) {
  Tensor3 k = k_i;
  k += k_j;
  double trace_of_square = 0.0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) trace_of_square += k.a[a][b] * k.a[b][a];
  const double det = 0.5 * (k.trace() * k.trace() - trace_of_square);
  // det K is a sum of products of curvatures; below 1e-12 of tr(K)^2 the contact is conformal.
  if (!(det > 1e-12 * k.trace() * k.trace())) return std::numeric_limits<double>::infinity();
  return 1.0 / std::sqrt(det);
}

}  // namespace bagnold::dem::shapes
