#include "bagnold/dem/shapes/superquadric_superquadric.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bagnold/dem/shapes/contact_curvature.h"
#include "bagnold/dem/shapes/oriented_boxes.h"

namespace bagnold::dem::shapes {
namespace {

constexpr double tolerance = 1e-10;  // on |grad g_i + lambda grad g_j| / |grad g_i| and |g_i - g_j|
constexpr int max_iterations = 60;

// The gauge g of a body at x with its world-frame gradient and (optionally) Hessian.
struct Gauge {
  double value = 0.0;
  Vec3 gradient;
  Tensor3 hessian;
};

// t^(n-1) and s^(1/n) by multiplications and square roots where n is 2, 4 or 8 (the blockiness
// of ellipsoids and of the usual rounded boxes): the same values to round-off, without the pow
// calls that took most of the contact's time.
double power_n_minus_1(double t, double n, int integer_n) {
  switch (integer_n) {
    case 2: return t;
    case 4: return t * t * t;
    case 8: { const double t2 = t * t, t4 = t2 * t2; return t4 * t2 * t; }
    default: return std::pow(t, n - 1.0);
  }
}
double root_n(double s, double n, int integer_n) {
  switch (integer_n) {
    case 2: return std::sqrt(s);
    case 4: return std::sqrt(std::sqrt(s));
    case 8: return std::sqrt(std::sqrt(std::sqrt(s)));
    default: return std::pow(s, 1.0 / n);
  }
}

// The support function's powers: |y|^m and s^(1/m) for the dual exponent m = n / (n - 1), by a
// cube root and square roots where n is 2 or 4 (m = 2, 4/3).
double power_dual(double y, double n, int integer_n) {
  switch (integer_n) {
    case 2: return y * y;
    case 4: return y * std::cbrt(y);
    default: return std::pow(y, n / (n - 1.0));
  }
}
double root_dual(double s, double n, int integer_n) {
  switch (integer_n) {
    case 2: return std::sqrt(s);
    case 4: { const double r = std::sqrt(s); return r * std::sqrt(r); }
    default: return std::pow(s, (n - 1.0) / n);
  }
}

// Columns of the rotation matrix of q (body axes in the world frame).
void rotation_columns(const Quaternion& q, Vec3 r[3]) {
  const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z, xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z,
               wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  r[0] = {1.0 - 2.0 * (yy + zz), 2.0 * (xy + wz), 2.0 * (xz - wy)};
  r[1] = {2.0 * (xy - wz), 1.0 - 2.0 * (xx + zz), 2.0 * (yz + wx)};
  r[2] = {2.0 * (xz + wy), 2.0 * (yz - wx), 1.0 - 2.0 * (xx + yy)};
}

Gauge gauge(const Superquadric& b, const Vec3& x, bool with_hessian) {
  Vec3 r[3];
  rotation_columns(b.orientation, r);
  const Vec3 d = x - b.centre;
  const Vec3 u{dot(r[0], d), dot(r[1], d), dot(r[2], d)};
  const double n = b.blockiness;
  const int integer_n = (n == 2.0 || n == 4.0 || n == 8.0) ? int(n) : 0;
  const double t[3] = {std::abs(u.x) / b.half_axes.x, std::abs(u.y) / b.half_axes.y, std::abs(u.z) / b.half_axes.z};
  const double sign[3] = {u.x < 0 ? -1.0 : 1.0, u.y < 0 ? -1.0 : 1.0, u.z < 0 ? -1.0 : 1.0};
  const double axis[3] = {b.half_axes.x, b.half_axes.y, b.half_axes.z};
  double tn1[3], s = 0.0;  // t^(n-1), s = sum t^n
  for (int k = 0; k < 3; ++k) {
    tn1[k] = power_n_minus_1(t[k], n, integer_n);
    s += tn1[k] * t[k];
  }
  Gauge g;
  if (!(s > 0.0)) return g;  // the centre: g = 0, no gradient
  g.value = root_n(s, n, integer_n);
  // dg/du_k = s^(1/n - 1) e_k with e_k = t_k^(n-1) sign_k / a_k (body frame)
  const double s1 = g.value / s;
  double e[3];
  for (int k = 0; k < 3; ++k) e[k] = tn1[k] * sign[k] / axis[k];
  g.gradient = s1 * (e[0] * r[0] + e[1] * r[1] + e[2] * r[2]);
  if (!with_hessian) return g;
  // d2g/du_k du_l = (1 - n) s^(1/n - 2) e_k e_l + (n - 1) s^(1/n - 1) delta_kl t_k^(n-2) / a_k^2; in
  // the world frame, since sum_k e_k r_k = grad g / s1 (s1 = s^(1/n - 1)), the first term is
  // (1 - n) / (s1 s) grad g grad g^T: one outer product and three along the body axes.
  g.hessian.add_outer(((1.0 - n) / (s1 * s)) * g.gradient, g.gradient);
  for (int k = 0; k < 3; ++k) {
    const double h = (n - 1.0) * s1 * (t[k] > 0.0 ? tn1[k] / t[k] : (n == 2.0 ? 1.0 : 0.0)) / (axis[k] * axis[k]);
    g.hessian.add_outer(h * r[k], r[k]);
  }
  return g;
}

// The support function h(w) = max over the body of w.(x - centre) for a body-frame direction w.
// The gauge is the weighted n-norm g = ||D^-1 u||_n of the body-frame offset u (D = diag(a, b, c)),
// so by Hoelder's inequality w.u = (D w).(D^-1 u) <= ||D w||_m g(u), with equality at one surface
// point: h(w) = ||D w||_m, the dual norm, 1/n + 1/m = 1.
double support(const Superquadric& b, const Vec3& w) {
  const double n = b.blockiness;
  const int integer_n = (n == 2.0 || n == 4.0) ? int(n) : 0;
  const double s = power_dual(std::abs(w.x) * b.half_axes.x, n, integer_n) +
                   power_dual(std::abs(w.y) * b.half_axes.y, n, integer_n) +
                   power_dual(std::abs(w.z) * b.half_axes.z, n, integer_n);
  return root_dual(s, n, integer_n);
}

// The tangent plane of i's gauge at the previous midway point X (kept in `state`, in i's frame),
// with its normal, from j to i, and its clearance. Convex bodies symmetric about their centres lie
// on opposite sides of a plane of unit normal d exactly when d.(c_i - c_j) > h_i(d) + h_j(d), and
// the difference is the plane's clearance, a lower bound of their distance. At a midway point with
// mu > 1 it is (mu - 1)(h_i + h_j) (the bodies scaled by mu touch in that plane), so a pair that was
// apart at its last solve stays provably apart, without iteration, until it has closed that margin.
struct Plane {
  Vec3 normal;
  double clearance = -std::numeric_limits<double>::infinity();  // no previous point: no plane
};
Plane previous_plane(const Superquadric& i, const Superquadric& j, const double* state) {
  Plane p;
  if (!(state[3] > 0.0)) return p;
  // i's outward normal at X, body frame: the direction of grad g_i, e_k = sign_k t_k^(n-1) / a_k.
  const double n = i.blockiness;
  const int integer_n = (n == 2.0 || n == 4.0 || n == 8.0) ? int(n) : 0;
  const double axis[3] = {i.half_axes.x, i.half_axes.y, i.half_axes.z};
  double e[3];
  for (int k = 0; k < 3; ++k)
    e[k] = std::copysign(power_n_minus_1(std::abs(state[k]) / axis[k], n, integer_n), state[k]) / axis[k];
  const double length2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
  if (!(length2 > 0.0)) return p;
  const Vec3 w = (1.0 / std::sqrt(length2)) * Vec3{e[0], e[1], e[2]};
  p.normal = -rotate(i.orientation, w);
  p.clearance = dot(p.normal, i.centre - j.centre) - support(i, w) - support(j, rotate_inverse(j.orientation, p.normal));
  return p;
}

// Whether that plane still separates the pair. Exact: a touching pair is never rejected (the slack
// keeps round-off from doing so).
bool separated_by_previous_plane(const Superquadric& i, const Superquadric& j, const double* state, Vec3& normal) {
  const Plane p = previous_plane(i, j, state);
  normal = p.normal;
  const Vec3 sizes = i.half_axes + j.half_axes;
  return p.clearance > 1e-12 * (sizes.x + sizes.y + sizes.z);
}

// Solves the 4x4 system A z = b by Gaussian elimination with partial pivoting; false if singular.
bool solve4(double a[4][5], double z[4]) {
  for (int c = 0; c < 4; ++c) {
    int p = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(a[r][c]) > std::abs(a[p][c])) p = r;
    if (!(std::abs(a[p][c]) > 1e-300)) return false;
    for (int k = 0; k < 5; ++k) std::swap(a[c][k], a[p][k]);
    for (int r = c + 1; r < 4; ++r) {
      const double f = a[r][c] / a[c][c];
      for (int k = c; k < 5; ++k) a[r][k] -= f * a[c][k];
    }
  }
  for (int r = 3; r >= 0; --r) {
    double v = a[r][4];
    for (int k = r + 1; k < 4; ++k) v -= a[r][k] * z[k];
    z[r] = v / a[r][r];
  }
  return true;
}

// Residual of the midway-point equations, scaled to be dimensionless.
double residual(const Gauge& gi, const Gauge& gj, double lambda) {
  const double scale = norm2(gi.gradient);
  const Vec3 r = gi.gradient + lambda * gj.gradient;
  const double d = gi.value - gj.value;
  return std::sqrt(norm2(r) / scale + d * d);
}

struct Midway {
  Vec3 point;
  double lambda;
};

// Newton's iteration from (x, lambda); false when it does not converge. The gauges of an accepted
// step, Hessians included, are those of the next iteration.
bool find_midway_point(const Superquadric& i, const Superquadric& j, Midway& m) {
  Gauge gi = gauge(i, m.point, true), gj = gauge(j, m.point, true);
  for (int it = 0; it < max_iterations; ++it) {
    if (!(norm2(gi.gradient) > 0.0) || !(norm2(gj.gradient) > 0.0)) return false;  // at a centre
    if (!(gi.value < 1e3)) return false;  // running away: far outside both bodies
    const double res = residual(gi, gj, m.lambda);
    if (res < tolerance) return true;
    // Bordered Jacobian [[H_i + lambda H_j + mu I, grad g_j], [(grad g_i - grad g_j)^T, 0]]; mu
    // (Levenberg-Marquardt) keeps it regular where both faces are flat (high blockiness).
    const double mu = 1e-9 * norm2(gi.gradient);
    double a[4][5];
    const Vec3 r1 = gi.gradient + m.lambda * gj.gradient, dg = gi.gradient - gj.gradient;
    for (int p = 0; p < 3; ++p) {
      for (int q = 0; q < 3; ++q) a[p][q] = gi.hessian.a[p][q] + m.lambda * gj.hessian.a[p][q] + (p == q ? mu : 0.0);
      a[p][3] = gj.gradient[p];
      a[p][4] = -r1[p];
      a[3][p] = dg[p];
    }
    a[3][3] = 0.0;
    a[3][4] = -(gi.value - gj.value);
    double z[4];
    if (!solve4(a, z)) return false;
    // Backtracking: halve the step until the residual decreases and lambda stays positive. Where
    // none does (round-off on flat faces) the smallest step is taken and the iteration goes on.
    double step = 1.0;
    Midway next = m;
    Gauge ni, nj;
    for (int halving = 0; halving < 30; ++halving, step *= 0.5) {
      next = {m.point + step * Vec3{z[0], z[1], z[2]}, m.lambda + step * z[3]};
      if (next.lambda <= 0.0) continue;
      ni = gauge(i, next.point, true), nj = gauge(j, next.point, true);
      if (residual(ni, nj, next.lambda) < res) break;
    }
    if (next.lambda <= 0.0) return false;
    m = next, gi = ni, gj = nj;
  }
  return false;
}

// The robust route to the midway point (after Perram and Wertheim's contact function for
// ellipsoids): for a weight w in (0, 1) the convex function phi_w = w g_i^2 + (1 - w) g_j^2 has one
// minimiser X(w), found by damped Newton steps that never increase phi_w; h(w) = g_i^2 - g_j^2 at
// X(w) is the derivative of the concave max-min value and falls from g_i(c_j)^2 > 0 at w = 0 to
// -g_j(c_i)^2 < 0 at w = 1, so its root (bracketed, Illinois regula falsi) is the midway point,
// where Newton's lambda = (1 - w) / w. Some ten times the cost of the Newton iteration; used for
// new contacts and when the warm start fails.
bool minimise_weighted(const Superquadric& i, const Superquadric& j, double w, Vec3& x) {
  const double size = norm(i.half_axes) + norm(j.half_axes);
  const auto phi = [&](const Vec3& y) {
    const double a = gauge(i, y, false).value, b = gauge(j, y, false).value;
    return w * a * a + (1.0 - w) * b * b;
  };
  for (int it = 0; it < max_iterations; ++it) {
    const Gauge gi = gauge(i, x, true), gj = gauge(j, x, true);
    const Vec3 grad = (2.0 * w * gi.value) * gi.gradient + (2.0 * (1.0 - w) * gj.value) * gj.gradient;
    double a[4][5] = {};
    for (int p = 0; p < 3; ++p) {
      for (int q = 0; q < 3; ++q)
        a[p][q] = 2.0 * w * (gi.gradient[p] * gi.gradient[q] + gi.value * gi.hessian.a[p][q]) +
                  2.0 * (1.0 - w) * (gj.gradient[p] * gj.gradient[q] + gj.value * gj.hessian.a[p][q]);
      a[p][4] = -grad[p];
    }
    // Levenberg-Marquardt term: on an axis of a body with n > 2 the Hessian has no curvature
    // across the axis, and the system would be singular there.
    const double mu = 1e-10 * (a[0][0] + a[1][1] + a[2][2]);
    for (int p = 0; p < 3; ++p) a[p][p] += mu;
    a[3][3] = 1.0;  // the fourth unknown is idle
    double z[4];
    if (!solve4(a, z)) return false;
    const Vec3 step{z[0], z[1], z[2]};
    // Converged when the step is small or the decrease it predicts, -grad.step / 2, is below the
    // round-off of phi: where the Hessian is nearly singular (flat faces) round-off keeps the step
    // itself from shrinking. Newton's polish (find_midway_point) sharpens the point afterwards.
    const double here = phi(x);
    if (norm(step) < 1e-10 * size || -dot(grad, step) < 1e-13 * here) return true;
    double t = 1.0;
    while (t > 1e-10 && !(phi(x + t * step) <= here)) t *= 0.5;
    if (t <= 1e-10) return false;
    x += t * step;
  }
  return false;
}

bool bracket_midway_point(const Superquadric& i, const Superquadric& j, Midway& m) {
  const double gi_at_j = gauge(i, j.centre, false).value, gj_at_i = gauge(j, i.centre, false).value;
  double w_lo = 0.0, h_lo = gi_at_j * gi_at_j, w_hi = 1.0, h_hi = -gj_at_i * gj_at_i;
  // first guess: the point of the line of centres where g_i = g_j (g is linear along rays from its
  // centre), and the weight that makes it stationary there
  Vec3 x = i.centre + (gj_at_i / (gi_at_j + gj_at_i)) * (j.centre - i.centre);
  const double ni = norm(gauge(i, x, false).gradient), nj = norm(gauge(j, x, false).gradient);
  double w = nj / (ni + nj);
  int side = 0;
  for (int it = 0; it < 100; ++it) {
    if (!minimise_weighted(i, j, w, x)) return false;
    const double a = gauge(i, x, false).value, b = gauge(j, x, false).value, h = a * a - b * b;
    if (std::abs(h) < 1e-8 * (a * a + b * b) || w_hi - w_lo < 1e-15) {  // to the inner search's accuracy
      m = {x, (1.0 - w) / w};
      return true;
    }
    if (h > 0.0) {
      w_lo = w, h_lo = h;
      if (side == -1) h_hi *= 0.5;  // Illinois: halve the stale end
      side = -1;
    } else {
      w_hi = w, h_hi = h;
      if (side == 1) h_lo *= 0.5;
      side = 1;
    }
    w = (w_lo * h_hi - w_hi * h_lo) / (h_hi - h_lo);
  }
  return false;
}

// Distance s along `direction` from x to the surface g = 1 of b (one-dimensional Newton: g is
// convex along the line, so the iterates converge monotonically after the first); NaN on failure.
double distance_to_surface(const Superquadric& b, const Vec3& x, const Vec3& direction) {
  double s = 0.0;
  for (int it = 0; it < 60; ++it) {
    const Gauge g = gauge(b, x + s * direction, false);
    const double slope = dot(g.gradient, direction);
    if (!(slope > 0.0)) return std::nan("");
    const double ds = (g.value - 1.0) / slope;
    s -= ds;
    if (std::abs(ds) < 1e-13 * (1.0 + std::abs(s)) * norm(b.half_axes)) return s;
  }
  return std::nan("");
}

// Curvature tensor P H P / |grad g| of the surface of b at x, P = I - n n projecting on the plane
// normal to n: with v = H n, P H P = H - n v^T - v n^T + (n.v) n n^T.
Tensor3 surface_curvature(const Superquadric& b, const Vec3& x, const Vec3& n) {
  const Gauge g = gauge(b, x, true);
  const Tensor3& h = g.hessian;
  const Vec3 v{h.a[0][0] * n.x + h.a[0][1] * n.y + h.a[0][2] * n.z, h.a[1][0] * n.x + h.a[1][1] * n.y + h.a[1][2] * n.z,
               h.a[2][0] * n.x + h.a[2][1] * n.y + h.a[2][2] * n.z};
  Tensor3 k = h;
  k.add_outer(-1.0 * n, v);
  k.add_outer(-1.0 * v, n);
  k.add_outer(dot(n, v) * n, n);
  k *= 1.0 / norm(g.gradient);
  return k;
}

}  // namespace

ShapeContact superquadric_midway_contact(const Superquadric& i, const Superquadric& j, double* state) {
  Midway m{};
  bool found = false;
  if (state[3] > 0.0) {  // warm start from the previous step's midway point
    m = {i.centre + rotate(i.orientation, {state[0], state[1], state[2]}), state[3]};
    found = find_midway_point(i, j, m);
  }
  if (!found && bracket_midway_point(i, j, m)) {
    Midway polished = m;  // Newton's iteration sharpens the bracketed point to its tolerance
    if (find_midway_point(i, j, polished)) m = polished;
    found = true;
  }
  ShapeContact c;
  if (found) {
    const Gauge gi = gauge(i, m.point, false);
    c.normal = (-1.0 / norm(gi.gradient)) * gi.gradient;  // from j to i
    if (gi.value >= 1.0) {
      // Apart: the bodies scaled by mu = g(X) touch at X, so the gap is about the stretch of the
      // two rays from the centres through X that lies outside the bodies (an estimate).
      const double shrink = 1.0 - 1.0 / gi.value;
      c.overlap = -shrink * (norm(m.point - i.centre) + norm(m.point - j.centre));
      c.point = m.point;
    } else {
      const double s_i = distance_to_surface(i, m.point, -1.0 * c.normal);  // i's surface, towards j
      const double s_j = distance_to_surface(j, m.point, c.normal);         // j's surface, towards i
      found = std::isfinite(s_i) && std::isfinite(s_j);
      const Vec3 p_i = m.point - s_i * c.normal, p_j = m.point + s_j * c.normal;
      c.overlap = s_i + s_j;
      c.touching = found && c.overlap > 0.0;
      c.point = 0.5 * (p_i + p_j);
      if (c.touching)
        c.r_eff = hertz_equivalent_radius(surface_curvature(i, p_i, c.normal), surface_curvature(j, p_j, c.normal));
    }
  }
  if (!found) {
    std::fill_n(state, superquadric_state_size, 0.0);
    c = ShapeContact{};
    c.converged = false;
    return c;
  }
  const Vec3 local = rotate_inverse(i.orientation, m.point - i.centre);
  state[0] = local.x;
  state[1] = local.y;
  state[2] = local.z;
  state[3] = m.lambda;
  return c;
}

ShapeContact superquadric_superquadric_contact(const Superquadric& i, const Superquadric& j, double* state) {
  // Pairs proven apart, by the previous step's separating plane or by disjoint bounding boxes, get
  // no iteration (the warm start is kept for later). Their gap is then only bounded; -0 says
  // "apart, gap not computed".
  ShapeContact apart;
  apart.overlap = -0.0;
  if (separated_by_previous_plane(i, j, state, apart.normal)) return apart;
  if (!oriented_boxes_overlap(i.centre, i.orientation, i.half_axes, j.centre, j.orientation, j.half_axes)) {
    apart.normal = (1.0 / norm(i.centre - j.centre)) * (i.centre - j.centre);
    return apart;
  }
  return superquadric_midway_contact(i, j, state);
}

double superquadric_plane_clearance(const Superquadric& i, const Superquadric& j, const double* state) {
  return previous_plane(i, j, state).clearance;
}

}  // namespace bagnold::dem::shapes
