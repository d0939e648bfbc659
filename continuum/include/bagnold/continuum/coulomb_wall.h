/**
 * @file
 * @brief A Coulomb friction wall for the granular continuum: the material may slide along the wall, and the
 *        wall resists with a tangential traction mu_w times the normal traction, regularised at small slip as
 *        the rheology is at small strain rate.
 *
 * At a wall with outward normal n the material does not cross it, u . n = 0, and the tangential traction the
 * wall exerts on the material opposes the slip velocity u_t = u - (u . n) n:
 *   t = -mu_w N u_t / |u_t|    (Coulomb's law of sliding friction, |u_t| > 0),
 * with N the normal (compressive) traction. Two approximations make this usable in a Newton solver:
 *  - N is taken as the pressure p: the normal traction is p - 2 eta n . D n, and the normal strain rate
 *    D_nn = du_n/dn = -du_t/dt vanishes for flow parallel to a straight wall (the flow along a silo wall, the
 *    uniform chute exactly). A smooth positive part p_+ = (p + sqrt(p^2 + p_min^2)) / 2, the rheology's
 *    pressure floor, keeps the traction compressive where the solver's pressure dips below zero.
 *  - |u_t| is regularised as the strain rate is (Bercovier-Engelman): |u_t| -> s = sqrt(|u_t|^2 + u_r^2), so
 *    t = -beta u_t with the slip coefficient beta = mu_w p_+ / s, a Navier slip law whose coefficient depends on
 *    the state. Below the slip scale u_r the wall behaves as a Navier slip wall with beta = mu_w p_+ / u_r
 *    (it creeps); well above it the traction is the Coulomb mu_w p_+ in magnitude.
 * The slip scale u_r is the rheology's regularisation carried to the wall: the slip of one grain diameter per
 * 1/gamma_r, u_r = gamma_r d.
 *
 * A material whose internal friction at the wall exceeds mu_w slides there; one whose friction stays below it
 * sticks (to within the creep at u_r). mu_w = 0 is a free-slip wall, mu_w -> infinity approaches no slip.
 *
 * The weak form gains the boundary integral int_wall beta(u_t, p) u_t . v ds in the momentum residual. Its
 * derivative (for Newton's method) in the direction (w, q) of velocity and pressure is
 *   mu_w p_+ [ w_t / s - u_t (u_t . w_t) / s^3 ] + mu_w (dp_+/dp) q u_t / s,
 * whose velocity part is symmetric positive semi-definite (eigenvalues 1/s across and u_r^2 / s^3 along u_t),
 * so it keeps the velocity block definite; the pressure part makes it non-symmetric, as the pressure
 * dependence of the rheology does.
 */
#pragma once

#include <cmath>

namespace bagnold::continuum {

struct CoulombWall {
  double friction_coefficient = 0.0;  ///< mu_w, the ratio of tangential to normal traction when sliding
  double slip_velocity = 0.0;         ///< u_r > 0, the regularisation of |u_t|; m/s
  double pressure_floor = 0.0;        ///< p_min of the positive part p_+; Pa
};

/// The slip law at one point, from the slip speed |u_t| and the pressure.
struct CoulombWallResponse {
  double slip_coefficient = 0.0;           ///< beta = mu_w p_+ / s; t = -beta u_t; Pa s/m
  double regularised_slip_speed = 0.0;     ///< s = sqrt(|u_t|^2 + u_r^2); m/s
  double pressure_derivative = 0.0;        ///< d beta / d p = mu_w (dp_+/dp) / s; s/m
};

inline CoulombWallResponse coulomb_wall_response(const CoulombWall& wall, double slip_speed, double pressure) {
  const double root = std::sqrt(pressure * pressure + wall.pressure_floor * wall.pressure_floor);
  const double positive_pressure = 0.5 * (pressure + root);
  const double positive_pressure_slope = root > 0.0 ? 0.5 * (1.0 + pressure / root) : 0.5;
  CoulombWallResponse r;
  r.regularised_slip_speed = std::sqrt(slip_speed * slip_speed + wall.slip_velocity * wall.slip_velocity);
  r.slip_coefficient = wall.friction_coefficient * positive_pressure / r.regularised_slip_speed;
  r.pressure_derivative = wall.friction_coefficient * positive_pressure_slope / r.regularised_slip_speed;
  return r;
}

}  // namespace bagnold::continuum
