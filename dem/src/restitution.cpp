#include "bagnold/dem/contact/restitution.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace bagnold::dem::contact {

double restitution_for_damping(double alpha, ElasticExponent kind) {
  // Dimensionless force x^p + alpha sqrt(dF/dx) v with p = 1 (linear) or 3/2 (Hertz); written with
  // sqrt instead of pow, which dominated the set-up time of short runs.
  const bool hertz = kind == ElasticExponent::hertz;
  const auto acceleration = [&](double x, double v) {
    if (x <= 0.0) return 0.0;
    const double root = std::sqrt(x);
    const double f = hertz ? x * root + alpha * std::sqrt(1.5 * root) * v : x + alpha * v;
    return f > 0.0 ? -f : 0.0;
  };
  // The elastic contact lasts 3.2 (linear: pi) time units; 2e4 RK4 steps per unit resolve the
  // delta^(1/4) onset of the Hertz dashpot to well below 1e-7 in e.
  const double h = 5e-5;
  double x = 0.0, v = 1.0;
  for (int step = 0; step < 10'000'000; ++step) {
    const double k1x = v, k1v = acceleration(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acceleration(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acceleration(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acceleration(x + h * k3x, v + h * k3v);
    const double x_new = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double v_new = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (step > 0 && x_new <= 0.0) {
      // Separation inside this step: the force is nearly zero here, so v is nearly constant.
      return -v_new;
    }
    // Once the clamp holds the force at zero, the bodies coast apart at constant speed.
    if (v_new < 0.0 && acceleration(x_new, v_new) == 0.0) return -v_new;
    x = x_new;
    v = v_new;
  }
  throw std::runtime_error("restitution_for_damping: impact did not end (alpha = " + std::to_string(alpha) + ")");
}

double damping_for_restitution(double e, ElasticExponent kind) {
  if (!(e > 0.0 && e <= 1.0))
    throw std::invalid_argument("coefficient of restitution " + std::to_string(e) + " is outside (0, 1]");
  if (e == 1.0) return 0.0;
  // e(alpha) decreases monotonically from 1: bracket, then regula falsi with the Illinois
  // modification (superlinear, about 8 evaluations where bisection took 40; each evaluation
  // integrates one impact, which made this the set-up cost of short runs).
  double lo = 0.0, hi = 1.0;
  double f_lo = 1.0 - e, f_hi = restitution_for_damping(hi, kind) - e;
  while (f_hi > 0.0) {
    lo = hi, f_lo = f_hi;
    hi *= 2.0;
    f_hi = restitution_for_damping(hi, kind) - e;
  }
  for (int it = 0; it < 100 && std::abs(hi - lo) > 1e-10 * hi && std::abs(f_hi) > 1e-14; ++it) {
    const double mid = hi - f_hi * (hi - lo) / (f_hi - f_lo);
    const double f_mid = restitution_for_damping(mid, kind) - e;
    if ((f_mid > 0.0) == (f_hi > 0.0)) {
      f_lo *= 0.5;  // the retained end point's weight halves, so that both ends move
    } else {
      lo = hi, f_lo = f_hi;
    }
    hi = mid, f_hi = f_mid;
  }
  return hi;
}

}  // namespace bagnold::dem::contact
