#include "bagnold/dem/contact/presets.h"

#include "bagnold/dem/contact/restitution.h"

namespace bagnold::dem::contact {

double effective_modulus(const Material& m) {
  return m.young_modulus / (2.0 * (1.0 - m.poisson_ratio * m.poisson_ratio));
}

double tangential_stiffness_ratio(const Material& m) {
  return 2.0 * (1.0 - m.poisson_ratio) / (2.0 - m.poisson_ratio);
}

namespace {

template <class Normal>
PresetLaw compose(const Normal& normal, const Material& m, double alpha) {
  const RestitutionDamping damping{alpha};
  if (m.friction == 0.0) return Frictionless<Normal>{normal, damping, {}, {}};
  const HistoryTangential tangential{tangential_stiffness_ratio(m), m.friction, alpha};
  if (m.rolling_friction == 0.0) return Frictional<Normal>{normal, damping, tangential, {}};
  // Rolling spring as stiff as the sliding one (LAMMPS's common choice k_roll = k_t).
  return FrictionalRolling<Normal>{normal, damping, tangential,
                                   {tangential_stiffness_ratio(m), m.rolling_friction, alpha}};
}

}  // namespace

PresetLaw make_contact_law(NormalModel model, const Material& m, double normal_stiffness) {
  if (model == NormalModel::hertz)
    return compose(HertzNormal{effective_modulus(m)}, m,
                   damping_for_restitution(m.restitution, ElasticExponent::hertz));
  return compose(HookeNormal{normal_stiffness}, m, damping_for_restitution(m.restitution, ElasticExponent::linear));
}

std::string describe(const PresetLaw& law) {
  return std::visit(
      [](const auto& l) {
        using L = std::decay_t<decltype(l)>;
        std::string s = L::normal_type::name;
        s += " normal + restitution damping";
        if constexpr (!std::is_same_v<typename L::tangential_type, NoTangential>) s += " + tangential history with Coulomb limit";
        if constexpr (!std::is_same_v<typename L::rolling_type, NoRolling>) s += " + spring-dashpot rolling resistance";
        return s;
      },
      law);
}

}  // namespace bagnold::dem::contact
