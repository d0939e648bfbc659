#pragma once
// The depth function of a pair of cylinders, shared by the global search (cylinder_cylinder.cpp)
// and the tracked narrow phase (cylinder_contact_tracking.cpp):
//     G(m) = h_i(-m) + h_j(m) = -m.d + sum over b = i, j of ( h_b |m.a_b| + r_b |P_b m| ),
// d = c_i - c_j, P_b the projector across axis a_b. Its minimum over unit m is the overlap (minus
// the gap when apart) and the minimiser the contact normal (cylinder_cylinder.h).
#include <array>
#include <cmath>
#include <utility>

#include "bagnold/dem/shapes/cylinder_geometry.h"
#include "bagnold/dem/shapes/shape_contact.h"
#include "bagnold/dem/shapes/shapes.h"

namespace bagnold::dem::shapes::cylinder_depth {

inline Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

// Two unit vectors completing the unit vector a to an orthonormal basis.
inline std::array<Vec3, 2> perpendicular_basis(const Vec3& a) {
  const Vec3 helper = std::abs(a.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = unit(cross(a, helper));
  return {u, cross(a, u)};
}

// G(m) = h_i(-m) + h_j(m) and its derivatives on the unit sphere.
struct DepthFunction {
  const Cylinder& i;
  const Cylinder& j;
  Vec3 d = i.centre - j.centre;

  double operator()(const Vec3& m) const { return cylinder_support(i, -m) + cylinder_support(j, m); }

  // First and second derivative of G along the great circle perpendicular to the axis of i (or of
  // j), at m, with respect to the angle. On that circle the terms of the body whose axis it is
  // are constant, and the other body's terms phi (1-homogeneous, smooth away from its own kinks)
  // give phi'' = m'.phi''(m) m' - phi(m), since m'' = -m.
  std::pair<double, double> derivatives_on_circle(const Vec3& m, bool around_i) const {
    const Vec3& axis = around_i ? i.axis : j.axis;
    const Cylinder& other = around_i ? j : i;
    const double sign = around_i ? 1.0 : -1.0;  // G has h_j(m) and h_i(-m)
    const Vec3 tangent = cross(axis, m);
    const Vec3 n = sign * m, n_tangent = sign * tangent;
    const double na = dot(n, other.axis);
    const Vec3 radial_part = n - na * other.axis;
    const double radial = norm(radial_part);
    if (radial < 1e-12 || na == 0.0) return {0.0, 0.0};
    const Vec3 w = (1.0 / radial) * radial_part;
    // phi(n) = h_other(n) in the body's own sign convention; -m.d splits as -m.c_i + m.c_j.
    const Vec3 gradient_other = std::copysign(other.half_length, na) * other.axis + other.radius * w;
    const double phi = other.half_length * std::abs(na) + other.radius * radial;
    const double ta = dot(n_tangent, other.axis), tw = dot(n_tangent, w);
    const double second = other.radius / radial * (1.0 - ta * ta - tw * tw) - phi;
    // The centre term -m.d is linear: derivative -d.m', second derivative +d.m.
    return {dot(gradient_other, n_tangent) - dot(d, tangent), second + dot(d, m)};
  }

  // One damped Newton step on the sphere; returns false when no step decreases G. On the sphere
  // the gradient of the 1-homogeneous extension F of G is projected on the tangent plane, and the
  // Riemannian Hessian is P F'' P - (m . F') P = P F'' P - F(m) P (Euler's relation).
  bool newton_step(Vec3& m, double& value, double size) const {
    const auto [t1, t2] = perpendicular_basis(m);
    Vec3 gradient = -1.0 * d;
    double h11 = -value, h12 = 0.0, h22 = -value;
    for (const Cylinder* c : {&i, &j}) {
      const double ma = dot(m, c->axis);
      const Vec3 radial_part = m - ma * c->axis;
      const double radial = norm(radial_part);
      if (radial < 1e-12 || ma == 0.0) return false;  // on a kink: left to the exact strata
      const Vec3 w = (1.0 / radial) * radial_part;
      gradient += std::copysign(c->half_length, ma) * c->axis + c->radius * w;
      // r (P_a - w w) / |P_a m| in the tangent basis.
      const double k = c->radius / radial;
      const double a1 = dot(t1, c->axis), a2 = dot(t2, c->axis), w1 = dot(t1, w), w2 = dot(t2, w);
      h11 += k * (1.0 - a1 * a1 - w1 * w1);
      h12 += k * (-a1 * a2 - w1 * w2);
      h22 += k * (1.0 - a2 * a2 - w2 * w2);
    }
    const double g1 = dot(t1, gradient), g2 = dot(t2, gradient);
    if (std::sqrt(g1 * g1 + g2 * g2) < 1e-13 * size) return false;
    const double det = h11 * h22 - h12 * h12;
    double x1, x2;
    if (h11 > 0.0 && det > 0.0) {
      x1 = -(h22 * g1 - h12 * g2) / det;
      x2 = -(h11 * g2 - h12 * g1) / det;
    } else {  // not convex here: steepest descent
      x1 = -g1 / size;
      x2 = -g2 / size;
    }
    const double length = std::sqrt(x1 * x1 + x2 * x2);
    if (length > 0.3) { x1 *= 0.3 / length; x2 *= 0.3 / length; }
    for (int halving = 0; halving < 40; ++halving, x1 *= 0.5, x2 *= 0.5) {
      const Vec3 trial = unit(m + x1 * t1 + x2 * t2);
      const double trial_value = (*this)(trial);
      if (trial_value < value) {
        m = trial;
        value = trial_value;
        return true;
      }
    }
    return false;
  }
};

// A direction and the value of G there.
struct Direction {
  Vec3 m;
  double value;
};

// Length scale of the pair: centre distance plus both bodies' half-length and radius.
inline double size_of(const DepthFunction& depth) {
  return norm(depth.d) + depth.i.half_length + depth.i.radius + depth.j.half_length + depth.j.radius;
}

// The contact record for the minimising direction (features, contact point, curvature).
ShapeContact contact_along(const Cylinder& i, const Cylinder& j, const Direction& best);

}  // namespace bagnold::dem::shapes::cylinder_depth
