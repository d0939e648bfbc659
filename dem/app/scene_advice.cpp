#include "scene_advice.h"

#include <cmath>
#include <numbers>
#include <sstream>

#include "bagnold/dem/contact/presets.h"
#include "bagnold/fitting/kinetic_theory.h"
#include "shape_advice.h"

namespace bagnold::app {

namespace kt = bagnold::fitting::kinetic_theory;

namespace {

std::string format(const char* pattern, double a, double b = 0.0) {
  char buf[512];
  std::snprintf(buf, sizeof buf, pattern, a, b);
  return buf;
}

}  // namespace

SceneAdvice advise_shear_cell(const ShearCellSettings& s) {
  SceneAdvice out;
  const double d = s.diameter, rho = s.material.density, e = s.material.restitution;
  const double stress_unit = rho * d * d * s.shear_rate * s.shear_rate;

  // Pressure: imposed, or estimated from smooth-sphere kinetic theory (Lun et al. 1984, Carnahan-
  // Starling g0), which holds for nu up to ~0.5 and underestimates it towards jamming.
  double p = s.pressure;
  std::string p_origin = "imposed";
  if (s.control == ShearControl::fixed_solid_fraction) {
    const double nu = s.solid_fraction;
    const auto c = kt::lun_1984(nu, e, kt::g0_carnahan_starling(nu));
    p = kt::simple_shear(c).pressure * stress_unit;
    p_origin = nu > 0.5 ? "kinetic-theory estimate (a lower bound this dense)" : "kinetic-theory estimate";
  }

  // Inertial number: the ratio of the microscopic rearrangement time d/sqrt(p/rho) to the shear time.
  const double I = s.shear_rate * d / std::sqrt(p / rho);
  std::string regime = I < 1e-3   ? "quasi-static: rate-independent friction, long correlation times"
                       : I < 0.1  ? "dense flow: mu(I) and phi(I) apply"
                       : I < 0.5  ? "dense inertial flow: mu(I) applies, stress grows with I"
                                  : "collisional (gas-like) flow: kinetic theory rather than mu(I)";
  out.groups.push_back({"inertial number I = gamma d / sqrt(p/rho)", I, regime + " (p " + p_origin + ")"});

  // Stiffness number: how far grains interpenetrate under the stress, kappa ~ (d / delta)^(3/2)
  // for Hertz. The rigid-grain limit is reached for kappa >~ 1e4 (da Cruz et al. 2005; Roux &
  // Chevoir): beyond it, stiffer grains change stresses by well under 1% but shorten the step.
  const double e_star = dem::contact::effective_modulus(s.material);
  double kappa = 0.0;
  if (s.normal_model == dem::contact::NormalModel::hertz) {
    kappa = std::pow(e_star / p, 2.0 / 3.0);
    out.groups.push_back({"stiffness number kappa = (E*/p)^(2/3)", kappa,
                          format("overlaps of about %.2g%% of a diameter", 100.0 / kappa)});
  } else if (s.normal_stiffness > 0.0) {
    kappa = s.normal_stiffness / (p * d);
    out.groups.push_back({"stiffness number kappa = k_n/(p d)", kappa,
                          format("overlaps of about %.2g%% of a diameter", 100.0 / kappa)});
  }
  if (kappa > 3e4) {
    // Hertz contact time scales as E^(-2/5): softening to kappa = 1e4 saves that factor in steps.
    const double softer = s.material.young_modulus * std::pow(1e4 / kappa, 1.5);
    const double saving = std::pow(s.material.young_modulus / softer, 0.4);
    out.advice.push_back(format("Grains are stiffer than the rigid limit needs: Material/Young modulus = %.3g Pa "
                                "(kappa = 1e4) gives the same stresses to about 1%% in %.3g times fewer steps.",
                                softer, saving));
  } else if (kappa > 0.0 && kappa < 1e3) {
    out.advice.push_back("Grains are soft for this stress (kappa < 1e3): stresses depend on stiffness; raise "
                         "Material/Young modulus (or lower the pressure) for rigid-grain results.");
  }

  // Kinetic share of the stress (kinetic theory): the streaming part dominates in dilute flow.
  const double nu = s.solid_fraction;
  const double kinetic_share = 1.0 / (1.0 + 2.0 * (1.0 + e) * nu * kt::g0_carnahan_starling(nu));
  out.groups.push_back({"kinetic share of the pressure (kinetic theory)", kinetic_share,
                        kinetic_share > 0.5 ? "dilute: streaming dominates, collisions are binary"
                                            : "dense: contacts carry the stress"});
  if (s.control == ShearControl::fixed_solid_fraction && nu < 0.3 && s.material.friction > 0.0)
    out.advice.push_back("Dilute frictional flow: friction changes the dissipation, keep it; rolling friction "
                         "has no effect in binary collisions and can be dropped.");

  out.groups.push_back({"particle friction mu_p", s.material.friction,
                        s.material.friction == 0.0 ? "frictionless: the tangential model is compiled out"
                                                   : "frictional: tangential history springs are kept"});
  out.groups.push_back({"restitution e", e,
                        e > 0.99 ? "nearly elastic: shear heats the flow, a steady state takes very long"
                                 : (e < 0.7 ? "strongly inelastic: kinetic theory (near-elastic) is inaccurate"
                                            : "moderately inelastic")});
  if (e > 0.99 && s.control == ShearControl::fixed_solid_fraction)
    out.advice.push_back("With e > 0.99 the steady temperature scales as 1/(1 - e^2): expect long transients "
                         "and a small time step (fast impacts).");
  if (s.material.rolling_friction > 0.0 && I > 0.1)
    out.advice.push_back("Rolling friction matters in quasi-static and dense slow flow; at I > 0.1 its effect "
                         "on stresses is small: consider Material/Rolling friction = 0.");

  // System size: box side in diameters. Below ~10 d, stresses show finite-size effects.
  const double volume = double(s.number) * std::numbers::pi / 6.0 * d * d * d / nu;
  const double side = std::cbrt(volume) / d;
  out.groups.push_back({"box side / d", side, side < 10 ? "small: check the stress against a larger N"
                                                        : "large enough for bulk stresses in most regimes"});
  if (side < 8)
    out.advice.push_back(format("The box is only %.3g diameters wide: use Particles/Number >= %.0f for a 10 d box.",
                                side, std::ceil(double(s.number) * std::pow(10.0 / side, 3))));
  if (I < 1e-3)
    out.advice.push_back("Quasi-static flow needs long runs (correlation strains of order 1): raise Run/Max "
                         "strain, or raise the shear rate while I stays below 1e-3 to save steps.");
  add_shape_advice(s, out);
  return out;
}

}  // namespace bagnold::app
