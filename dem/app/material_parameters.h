#pragma once
// The `Material` section shared by every scene (shear cell, chute): contact model and material
// constants, declared and parsed in one place so the scenes keep the same names and ranges.
#include "bagnold/cli/parameter_handler.h"
#include "bagnold/dem/contact/presets.h"

namespace bagnold::app {

struct MaterialSettings {
  dem::contact::Material material;  // density is read by the scene (Particles/Density)
  dem::contact::NormalModel normal_model = dem::contact::NormalModel::hertz;
  double normal_stiffness = 0.0;    // linear model only, N/m; 0: the scene's Hertz-equivalent choice
};

void declare_material_parameters(cli::ParameterHandler& prm);

// Throws cli::ParameterError for rolling friction without sliding friction.
MaterialSettings parse_material_parameters(const cli::ParameterHandler& prm);

}  // namespace bagnold::app
