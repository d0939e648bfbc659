#pragma once
// The chute command's parameters (`bagnold chute FILE.prm`, `bagnold params chute`): declared here with
// defaults, units, ranges and documentation, and translated into ChuteSettings and a rheology. Free of deal.II
// (the library bagnold_continuum_parameters), so that the parameter fuzzer runs them in process.
#include <optional>

#include "bagnold/cli/parameter_handler.h"
#include "bagnold/continuum/chute_flow.h"
#include "bagnold/continuum/chute_stability.h"
#include "bagnold/continuum/rheology.h"

namespace bagnold::app {

struct ChuteRun {
  continuum::ChuteSettings settings;
  std::optional<continuum::MuOfIRheology> rheology;
  std::optional<continuum::PerturbationSettings> perturbation;  ///< set: the perturbation-growth study
};

void declare_chute_parameters(cli::ParameterHandler& prm);

/// Reads the declared entries, builds the rheology and checks what involves several entries (a steady flow
/// must exist at Chute/Inclination); throws cli::ParameterError naming the parameter, its value and what is
/// allowed.
ChuteRun parse_chute_parameters(const cli::ParameterHandler& prm);

}  // namespace bagnold::app
