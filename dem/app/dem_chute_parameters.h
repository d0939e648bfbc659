#pragma once
// Parameters of `bagnold dem` (Scene/Preset = chute): declarations with defaults, units, ranges and
// documentation, and their translation into DemChuteSettings.
#include "bagnold/cli/parameter_handler.h"
#include "dem_chute.h"

namespace bagnold::app {

void declare_dem_parameters(cli::ParameterHandler& prm);

// Throws cli::ParameterError naming the parameter for values the ranges cannot express (a box
// too narrow for a unique nearest image, an averaging window longer than the flow).
DemChuteSettings parse_dem_chute_parameters(const cli::ParameterHandler& prm);

}  // namespace bagnold::app
