#pragma once
// The contact laws the engine is compiled for, and their construction from material properties.
//
// Selection happens once per run (std::visit outside the time loop); each alternative has its own
// instantiation of the pair loop, so a frictionless scene does not carry tangential history and a
// scene without rolling resistance does not evaluate it.
#include <string>
#include <variant>

#include "bagnold/dem/contact/law.h"

namespace bagnold::dem::contact {

template <class Normal>
using Frictionless = ContactLaw<Normal, RestitutionDamping, NoTangential, NoRolling>;
template <class Normal>
using Frictional = ContactLaw<Normal, RestitutionDamping, HistoryTangential, NoRolling>;
template <class Normal>
using FrictionalRolling = ContactLaw<Normal, RestitutionDamping, HistoryTangential, SpringDashpotRolling>;

using HertzMindlin = Frictional<HertzNormal>;
using LinearSpringDashpot = Frictional<HookeNormal>;

using PresetLaw = std::variant<Frictionless<HertzNormal>, Frictional<HertzNormal>, FrictionalRolling<HertzNormal>,
                               Frictionless<HookeNormal>, Frictional<HookeNormal>, FrictionalRolling<HookeNormal>>;

enum class NormalModel { hertz, linear };

// One material for all particles.
struct Material {
  double young_modulus = 8.7e9;   // E, Pa
  double poisson_ratio = 0.3;     // nu, in (-1, 0.5)
  double restitution = 0.95;      // e, in (0, 1]
  double friction = 0.5;          // Coulomb mu >= 0
  double rolling_friction = 0.0;  // mu_r >= 0 (0: no rolling resistance)
  double density = 2500;          // kg/m^3
};

// E* = E / (2 (1 - nu^2)) for two bodies of the same material.
double effective_modulus(const Material& m);
// kappa = k_t / S_n = 4 G*/E* = 2 (1 - nu) / (2 - nu) (Mindlin's ratio, for both normal models).
double tangential_stiffness_ratio(const Material& m);

// normal_stiffness: k_n for the linear model, N/m (ignored for Hertz).
PresetLaw make_contact_law(NormalModel model, const Material& m, double normal_stiffness);

// Human-readable name of the law a variant holds, for logs ("hertz + tangential history + ...").
std::string describe(const PresetLaw& law);

}  // namespace bagnold::dem::contact
