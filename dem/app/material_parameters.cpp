#include "material_parameters.h"

#include <limits>

namespace bagnold::app {

using cli::Pattern;

void declare_material_parameters(cli::ParameterHandler& prm) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  prm.enter_subsection("Material");
  prm.declare_entry("Contact model", "hertz-mindlin", Pattern::selection({"hertz-mindlin", "linear"}),
                    "Normal force law: Hertz with Mindlin's tangential stiffness, or linear springs. Both use the "
                    "damping that gives the restitution below for every impact speed, and a Coulomb slider.");
  prm.declare_entry("Young modulus", "8.7e9", Pattern::real(0, inf, true), "Young's modulus E.", "Pa");
  prm.declare_entry("Poisson ratio", "0.3", Pattern::real(-1, 0.5, true, true), "Poisson's ratio.");
  prm.declare_entry("Restitution", "0.95", Pattern::real(0, 1, true, false),
                    "Coefficient of normal restitution e of a head-on impact.");
  prm.declare_entry("Friction", "0.5", Pattern::real(0, inf), "Coulomb friction coefficient between particles.");
  prm.declare_entry("Rolling friction", "0", Pattern::real(0, inf),
                    "Rolling-resistance coefficient mu_r (torque limit mu_r R* F_n); 0 switches rolling "
                    "resistance off.");
  prm.declare_entry("Normal stiffness", "0", Pattern::real(0, inf),
                    "Spring constant k_n of the linear model; 0 chooses the stiffness that gives Hertz's largest "
                    "overlap at the impact speed scale. Ignored by hertz-mindlin.",
                    "N/m");
  prm.leave_subsection();
}

MaterialSettings parse_material_parameters(const cli::ParameterHandler& prm) {
  MaterialSettings s;
  s.normal_model = prm.get("Material/Contact model") == "linear" ? dem::contact::NormalModel::linear
                                                                   : dem::contact::NormalModel::hertz;
  s.material.young_modulus = prm.get_double("Material/Young modulus");
  s.material.poisson_ratio = prm.get_double("Material/Poisson ratio");
  s.material.restitution = prm.get_double("Material/Restitution");
  s.material.friction = prm.get_double("Material/Friction");
  s.material.rolling_friction = prm.get_double("Material/Rolling friction");
  s.normal_stiffness = prm.get_double("Material/Normal stiffness");
  if (s.material.rolling_friction > 0.0 && s.material.friction == 0.0)
    throw cli::ParameterError("Parameter \"Material/Rolling friction\" = \"" + prm.get("Material/Rolling friction") +
                              "\" needs Material/Friction > 0 (rolling resistance is only composed with frictional "
                              "contacts)");
  return s;
}

}  // namespace bagnold::app
