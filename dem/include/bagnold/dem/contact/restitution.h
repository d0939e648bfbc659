#pragma once
// The damping coefficient alpha that gives a prescribed coefficient of normal restitution e.
//
// With eta_n = alpha sqrt(m* S_n) and an elastic force F = k delta^p (p = 1 linear, p = 3/2 Hertz),
// the head-on impact m* delta'' = -max(0, k delta^p + eta_n delta') becomes, in units where
// m* = k = v_impact = 1,
//     x'' = -max(0, x^p + alpha sqrt(p x^(p-1)) x'),   x(0) = 0, x'(0) = 1,
// and e = -x'(t_end) at the instant x returns to 0. No velocity scale is left in it, so e(alpha) is
// velocity-independent; it is computed by integrating this equation (RK4) and inverted by bisection.
// Unlike closed-form fits (Tsuji's polynomial, Antypov & Elliott's approximation) this matches the
// force law actually used, including the no-tension clamp, to the accuracy of the integration.
namespace bagnold::dem::contact {

enum class ElasticExponent { linear, hertz };

// Restitution coefficient of the head-on impact for a damping coefficient alpha >= 0.
double restitution_for_damping(double alpha, ElasticExponent kind);

// Inverse: alpha for e in (0, 1]; alpha = 0 for e = 1. Accurate to about 1e-7 in e.
double damping_for_restitution(double e, ElasticExponent kind);

}  // namespace bagnold::dem::contact
