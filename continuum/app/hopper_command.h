#pragma once
// `bagnold hopper FILE.prm` and `bagnold params hopper`: the hopper command's parameters (declared here with
// defaults, units, ranges and documentation), their translation into HopperSettings and a rheology, the run,
// and DIR/summary.h5 beside the VTU files.
#include <string>
#include <vector>

#include "bagnold/cli/parameter_handler.h"

namespace bagnold::app {

/// Prints every hopper parameter (for `bagnold params hopper`); returns the exit code 0.
int print_hopper_parameters();

/// Runs `bagnold hopper ARGS...` and returns the exit code: 0 ok, 2 bad input, 3 the nonlinear solver did not
/// converge (the message gives the residual history; nothing is written), 4 I/O failure. Bad parameters throw
/// cli::ParameterError, which the caller reports with exit code 2.
int hopper_command(const std::vector<std::string>& args, const std::string& command_line);

}  // namespace bagnold::app
