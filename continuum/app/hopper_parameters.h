#pragma once
// The hopper command's parameters (`bagnold hopper FILE.prm`, `bagnold params hopper`): declared here with
// defaults, units, ranges and documentation, and translated into HopperSettings and a rheology. Free of
// deal.II (the library bagnold_continuum_parameters), so that the parameter fuzzer runs them in process.
#include <optional>

#include "bagnold/cli/parameter_handler.h"
#include "bagnold/continuum/hopper_flow.h"
#include "bagnold/continuum/rheology.h"

namespace bagnold::app {

struct HopperRun {
  continuum::HopperSettings settings;
  std::optional<continuum::MuOfIRheology> rheology;
};

void declare_hopper_parameters(cli::ParameterHandler& prm);

/// Reads the declared entries, builds the rheology and checks what involves several entries (the orifice
/// inside the silo, the wedge below the top); throws cli::ParameterError naming the parameter, its value and
/// what is allowed.
HopperRun parse_hopper_flow_parameters(const cli::ParameterHandler& prm);

}  // namespace bagnold::app
