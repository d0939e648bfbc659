#pragma once
// `bagnold chute FILE.prm` and `bagnold params chute`: the chute command's parameters (declared here with
// defaults, units, ranges and documentation), their translation into ChuteSettings and a rheology, the run,
// and DIR/summary.h5 beside the VTU files.
#include <string>
#include <vector>

#include "bagnold/cli/parameter_handler.h"

namespace bagnold::app {

/// Prints every chute parameter (for `bagnold params chute`); returns the exit code 0.
int print_chute_parameters();

/// Runs `bagnold chute ARGS...` and returns the exit code: 0 ok, 2 bad input, 3 the nonlinear solver did not
/// converge (the message gives the residual history; nothing is written), 4 I/O failure. Bad parameters throw
/// cli::ParameterError, which the caller reports with exit code 2.
int chute_command(const std::vector<std::string>& args, const std::string& command_line);

}  // namespace bagnold::app
