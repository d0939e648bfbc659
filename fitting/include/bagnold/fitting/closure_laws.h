/**
 * @file
 * @brief From closure.json to the templated forms: the parameter structs of a fitted closure, for
 *        the continuum solver. Each checks the law (and form) and names what is missing.
 *
 *   const Closure c = read_closure("closure.json");
 *   const auto p = mu_of_I_parameters(c);       // throws ClosureFileError unless law is mu-of-I
 *   double mu = mu_of_I(I, p);
 */
#pragma once

#include "bagnold/fitting/closure_file.h"
#include "bagnold/fitting/closure_forms.h"
#include "bagnold/fitting/granular_rheology.h"

namespace bagnold::fitting {

namespace detail {
inline void require_law(const Closure& c, const std::string& law, const std::string& form = "") {
  if (c.law != law) throw ClosureFileError("closure law is '" + c.law + "', expected '" + law + "'");
  if (!form.empty()) {
    const auto it = c.options.find("form");
    if (it == c.options.end() || it->second != form)
      throw ClosureFileError("closure " + law + " has form '" + (it == c.options.end() ? "" : it->second) +
                             "', expected '" + form + "'");
  }
}
}  // namespace detail

inline MuOfIParameters<double> mu_of_I_parameters(const Closure& c) {
  detail::require_law(c, "mu-of-I");
  return {c.value("mu_s"), c.value("mu_2"), c.value("I_0")};
}

inline PhiOfIParameters<double> phi_of_I_parameters(const Closure& c) {
  detail::require_law(c, "phi-of-I");
  return {c.value("phi_c"), c.value("a")};
}

inline DiluteAeffParameters<double> dilute_aeff_parameters(const Closure& c) {
  detail::require_law(c, "aeff-dilute");
  return {c.value("c"), c.value("n")};
}

inline KineticTheoryCorrectionParameters<double> kinetic_theory_correction_parameters(const Closure& c) {
  detail::require_law(c, "stress-solid-fraction", "kinetic-theory");
  return {c.value("c"), c.value("b")};
}

inline JammingParameters<double> jamming_parameters(const Closure& c) {
  detail::require_law(c, "stress-solid-fraction", "jamming");
  return {c.value("k"), c.value("nu_c"), c.value("alpha")};
}

inline ChialvoSunSundaresanParameters<double> chialvo_sun_sundaresan_parameters(const Closure& c) {
  detail::require_law(c, "stress-solid-fraction", "chialvo-sun-sundaresan");
  return {c.value("b"), c.value("phi_c"), c.value("a_int")};
}

/// The stress a stress closure was fitted to (options.response).
inline StressComponent stress_component(const Closure& c) {
  const auto it = c.options.find("response");
  if (it != c.options.end() && it->second == "normalized_pressure") return StressComponent::pressure;
  if (it != c.options.end() && it->second == "normalized_shear_stress") return StressComponent::shear_stress;
  throw ClosureFileError("closure " + c.law + " does not say which stress it gives (options.response)");
}

/// The kinetic-theory baseline of aeff-dilute and the kinetic-theory form (options.kinetic_theory).
inline KineticTheory kinetic_theory_of(const Closure& c) {
  const auto it = c.options.find("kinetic_theory");
  if (it != c.options.end() && it->second == "lun") return KineticTheory::lun_1984;
  if (it != c.options.end() && it->second == "garzo-dufty") return KineticTheory::garzo_dufty_1999;
  throw ClosureFileError("closure " + c.law + " does not name its kinetic theory (options.kinetic_theory)");
}

/// The g0 of the kinetic-theory baseline (options.radial_distribution, packing_limit); closures
/// that do not name one use Carnahan-Starling.
inline RadialDistributionChoice radial_distribution_of(const Closure& c) {
  using kinetic_theory::RadialDistribution;
  RadialDistributionChoice g;
  const auto it = c.options.find("radial_distribution");
  const std::string name = it == c.options.end() ? "carnahan-starling" : it->second;
  if (name == "lun-savage") g.model = RadialDistribution::lun_savage;
  else if (name == "chialvo-sundaresan") g.model = RadialDistribution::chialvo_sundaresan;
  else if (name != "carnahan-starling")
    throw ClosureFileError("closure " + c.law + " has an unknown radial distribution '" + name + "'");
  if (const auto limit = c.options.find("packing_limit"); limit != c.options.end())
    g.packing_limit = std::stod(limit->second);
  return g;
}

}  // namespace bagnold::fitting
