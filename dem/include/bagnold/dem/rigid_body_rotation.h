#pragma once
// Rotation of a rigid non-spherical body: Euler's equations with the gyroscopic term,
//   I dω/dt + ω × (I ω) = T        (body frame, I = diag(I1, I2, I3) principal moments),
// integrated by the NO_SQUISH splitting of Miller, Eleftheriou, Pattnaik, Ndirango, Newns & Martyna,
// J. Chem. Phys. 116:8649 (2002), the scheme of LAMMPS's rigid/nve and fix nve/asphere.
//
// State: the orientation quaternion q (body -> world) and the angular momentum L in the WORLD frame.
// A step with torque T(q) is the velocity-Verlet-like composition
//     L += (dt/2) T;   rotate_freely(q, L, I, dt);   L += (dt/2) T(q new).
// The free rotation splits the rotor Hamiltonian H = sum_k L_k^2 / (2 I_k) (L_k body components)
// into its three terms and applies the exact flow of each, symmetrically:
//     R3(dt/2) R2(dt/2) R1(dt) R2(dt/2) R3(dt/2),
// where Rk(t) is the rotation about body axis k by the angle ω_k t, ω_k = L_k / I_k. Each Rk is the
// exact solution of H_k, so the composition is symplectic and time-reversible (Strang splitting):
// the energy error stays bounded, O(dt^2), with no secular drift over long runs. Each H_k is
// invariant under world rotations, so every sub-flow conserves the world-frame L exactly; we
// therefore keep L as the state (it is not touched by the free rotation, so |L| is conserved to
// round-off by construction), and q moves by exact rotations, so |q| = 1 up to round-off, which the
// final renormalization removes.
//
// Why NO_SQUISH rather than Omelyan's (Comput. Phys. 12:97, 1998) leapfrog: both are second order,
// symplectic and reversible; NO_SQUISH needs no implicit solve and no small-angle approximation
// of the sub-rotations (Omelyan's evaluates them by a Cayley-type rational formula), its
// sub-rotations are exact for rotation about a principal axis (that case stays put to round-off),
// and it is what LAMMPS uses, so results can be compared.
//
// Axisymmetric bodies (I1 = I2, every shape of the shear cell) take a cheaper and exact path: the
// free symmetric top (Landau & Lifshitz, Mechanics §33). With a the world symmetry axis and
// L3 = L.a (constant: the body-frame Euler equation for L3 reads I3 dω3/dt = (I1 - I2) ω1 ω2 = 0),
//   ω = L / I1 + Ω a,   Ω = L3 (1/I3 - 1/I1),
// and R(t) = exp(t [L/I1]x) R(0) exp(t Ω [e3]x) solves dR/dt = [ω]x R, since the body rotation about
// e3 turns a into R e3 = a: the body precesses rigidly about the fixed L at the rate |L|/I1 while
// spinning about its own axis at Ω. In quaternions q(t) = p(L, t/I1) q(0) (cos(Ωt/2), sin(Ωt/2) e3),
// two products instead of the splitting's five sub-rotations, and no splitting error: the energy
// and |L| of a torque-free top are conserved to round-off, at any time step.
//
// Spheres do not use this file: their inertia is isotropic, the gyroscopic term vanishes, and
// velocity_verlet.h integrates ω directly.
#include "bagnold/dem/quaternion.h"
#include "bagnold/dem/vec3.h"

namespace bagnold::dem {

// Principal moments of inertia (kg m^2), the diagonal of the inertia tensor in the body frame.
struct PrincipalInertia {
  Vec3 moments;
};

// Angular velocity in the body frame, ω_b = I^-1 (q* L q).
inline Vec3 body_angular_velocity(const Quaternion& q, const Vec3& angular_momentum, const PrincipalInertia& inertia) {
  const Vec3 l = rotate_inverse(q, angular_momentum);
  return {l.x / inertia.moments.x, l.y / inertia.moments.y, l.z / inertia.moments.z};
}

inline bool is_symmetric_top(const PrincipalInertia& inertia) { return inertia.moments.x == inertia.moments.y; }

// World symmetry axis q e3 q* (the third column of the rotation matrix).
constexpr Vec3 symmetry_axis(const Quaternion& q) {
  return {2.0 * (q.x * q.z + q.w * q.y), 2.0 * (q.y * q.z - q.w * q.x), 1.0 - 2.0 * (q.x * q.x + q.y * q.y)};
}

inline Vec3 world_angular_velocity(const Quaternion& q, const Vec3& angular_momentum, const PrincipalInertia& inertia) {
  if (is_symmetric_top(inertia)) {  // ω = L / I1 + L3 (1/I3 - 1/I1) a
    const Vec3 a = symmetry_axis(q);
    const double i1 = 1.0 / inertia.moments.x;
    return i1 * angular_momentum + (dot(angular_momentum, a) * (1.0 / inertia.moments.z - i1)) * a;
  }
  return rotate(q, body_angular_velocity(q, angular_momentum, inertia));
}

// Rotational kinetic energy sum_k L_k^2 / (2 I_k).
inline double rotational_kinetic_energy(const Quaternion& q, const Vec3& angular_momentum,
                                        const PrincipalInertia& inertia) {
  const Vec3 l = rotate_inverse(q, angular_momentum);
  return 0.5 * (l.x * l.x / inertia.moments.x + l.y * l.y / inertia.moments.y + l.z * l.z / inertia.moments.z);
}

namespace detail {
// cos x and sin x, by their Taylor series for |x| <= 0.01 (the half-angles of a resolved time step,
// ~1e-4), where the first omitted terms, x^10/10! and x^9/9!, are below 1e-21 of the result: the
// same values to round-off without the cost of the library calls, which dominated a rigid-body step.
inline void small_angle_cos_sin(double x, double& c, double& s) {
  if (std::abs(x) > 0.01) {
    c = std::cos(x);
    s = std::sin(x);
    return;
  }
  // Multiplications by the reciprocals, not divisions: the divisions by the constants (which the
  // compiler may not turn into multiplications) were the largest cost of a rigid body's step.
  constexpr double r2 = 1.0 / 2.0, r6 = 1.0 / 6.0, r12 = 1.0 / 12.0, r20 = 1.0 / 20.0, r30 = 1.0 / 30.0,
                   r42 = 1.0 / 42.0, r56 = 1.0 / 56.0;
  const double x2 = x * x;
  s = x * (1.0 - x2 * r6 * (1.0 - x2 * r20 * (1.0 - x2 * r42)));
  c = 1.0 - x2 * r2 * (1.0 - x2 * r12 * (1.0 - x2 * r30 * (1.0 - x2 * r56)));
}

// q <- q (cos(ω_k t / 2), sin(ω_k t / 2) e_k): the exact flow of H_k for time t. ω_k is read from
// the current q, since the earlier sub-rotations have turned the body under the fixed world L.
// `inverse_moments` = (1/I_x, 1/I_y, 1/I_z).
inline void rotate_about_body_axis(Quaternion& q, const Vec3& angular_momentum, const Vec3& inverse_moments, int axis,
                                   double t) {
  const Vec3 l = rotate_inverse(q, angular_momentum);
  const double omega = axis == 0 ? l.x * inverse_moments.x : (axis == 1 ? l.y * inverse_moments.y : l.z * inverse_moments.z);
  const double half_angle = 0.5 * omega * t;
  double c, s;
  small_angle_cos_sin(half_angle, c, s);
  const Quaternion turn{c, axis == 0 ? s : 0.0, axis == 1 ? s : 0.0, axis == 2 ? s : 0.0};
  q = q * turn;
}

// cos x and sin(x)/x from x^2, by their Taylor series for x^2 <= 1e-4 (as small_angle_cos_sin):
// the precession's half-angle |L| t / (2 I1) then needs neither |L| (a square root) nor a division
// by it, and L = 0 needs no special case.
inline void small_angle_cos_sinc(double x2, double& c, double& sinc) {
  if (x2 > 1e-4) {
    const double x = std::sqrt(x2);
    c = std::cos(x);
    sinc = std::sin(x) / x;
    return;
  }
  constexpr double r2 = 1.0 / 2.0, r6 = 1.0 / 6.0, r12 = 1.0 / 12.0, r20 = 1.0 / 20.0, r30 = 1.0 / 30.0,
                   r42 = 1.0 / 42.0, r56 = 1.0 / 56.0;
  sinc = 1.0 - x2 * r6 * (1.0 - x2 * r20 * (1.0 - x2 * r42));
  c = 1.0 - x2 * r2 * (1.0 - x2 * r12 * (1.0 - x2 * r30 * (1.0 - x2 * r56)));
}

// The free symmetric top over t (above): q <- p q (cos(Ωt/2), sin(Ωt/2) e3), p the rotation by
// |L| t / I1 about L.
inline void rotate_symmetric_top(Quaternion& q, const Vec3& angular_momentum, const PrincipalInertia& inertia,
                                 double t) {
  const double i1 = 1.0 / inertia.moments.x;
  const double spin_half_angle = 0.5 * t * dot(angular_momentum, symmetry_axis(q)) * (1.0 / inertia.moments.z - i1);
  double cs, ss;
  small_angle_cos_sin(spin_half_angle, cs, ss);
  const double k = 0.5 * t * i1;  // precession half-angle per unit |L|
  double cp, sincp;
  small_angle_cos_sinc(k * k * dot(angular_momentum, angular_momentum), cp, sincp);
  const Vec3 u = (k * sincp) * angular_momentum;
  q = Quaternion{cp, u.x, u.y, u.z} * (q * Quaternion{cs, 0.0, 0.0, ss});
}
}  // namespace detail

// Torque-free rotation of q over dt under the constant world angular momentum L: the exact
// symmetric top for I1 = I2, NO_SQUISH otherwise.
inline void rotate_freely(Quaternion& q, const Vec3& angular_momentum, const PrincipalInertia& inertia, double dt) {
  if (is_symmetric_top(inertia)) {
    detail::rotate_symmetric_top(q, angular_momentum, inertia, dt);
    q = normalized(q);
    return;
  }
  const double half = 0.5 * dt;
  const Vec3 inverse{1.0 / inertia.moments.x, 1.0 / inertia.moments.y, 1.0 / inertia.moments.z};
  detail::rotate_about_body_axis(q, angular_momentum, inverse, 2, half);
  detail::rotate_about_body_axis(q, angular_momentum, inverse, 1, half);
  detail::rotate_about_body_axis(q, angular_momentum, inverse, 0, dt);
  detail::rotate_about_body_axis(q, angular_momentum, inverse, 1, half);
  detail::rotate_about_body_axis(q, angular_momentum, inverse, 2, half);
  q = normalized(q);
}

}  // namespace bagnold::dem
