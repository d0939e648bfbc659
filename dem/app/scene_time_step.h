#pragma once
// The time step of a DEM run (the shear cell, shear_cell.h; the chute, dem_chute.h; the assembled
// scenes, dem_scene.h) from its shortest contact, and the contact law: for the Hertz model the Hertz contact time of the
// effective mass m* and radius R* at the impact speed scale; for the linear model pi sqrt(m*/k_n),
// k_n imposed or the Hertz-equivalent stiffness at that speed. Run/Time step, where set, wins over
// Run/Time step factor times the contact time.
#include <cmath>

#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/time_step.h"

namespace bagnold::app {

// `s`: the run's settings (material, normal_model, normal_stiffness, time_step, time_step_factor);
// `r`: its result, whose impact_speed_scale is set and whose contact_time, time_step and
// contact_law this fills, and its normal_stiffness where it has one (the linear model's k_n, 0 for
// Hertz).
template <class Settings, class Result>
dem::contact::PresetLaw choose_time_step_and_law(const Settings& s, double m_eff, double r_eff, Result& r) {
  const double e_star = dem::contact::effective_modulus(s.material);
  double k_n = 0.0;
  if (s.normal_model == dem::contact::NormalModel::hertz) {
    r.contact_time = dem::hertz_contact_time(m_eff, r_eff, e_star, r.impact_speed_scale);
  } else {
    k_n = s.normal_stiffness > 0.0 ? s.normal_stiffness
                                   : dem::hertz_equivalent_stiffness(m_eff, r_eff, e_star, r.impact_speed_scale);
    r.contact_time = dem::linear_contact_time(m_eff, k_n);
  }
  if constexpr (requires { r.normal_stiffness; }) r.normal_stiffness = k_n;
  r.time_step = s.time_step > 0.0 ? s.time_step : s.time_step_factor * r.contact_time;
  const dem::contact::PresetLaw law = dem::contact::make_contact_law(s.normal_model, s.material, k_n);
  r.contact_law = dem::contact::describe(law);
  return law;
}

}  // namespace bagnold::app
