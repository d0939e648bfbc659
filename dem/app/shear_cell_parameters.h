#pragma once
// The shear-cell command's parameters: declared here with defaults, units, ranges and documentation
// (the single source for `bagnold params shear-cell`), and turned into ShearCellSettings.
#include "bagnold/cli/parameter_handler.h"
#include "shear_cell.h"

namespace bagnold::app {

void declare_shear_cell_parameters(cli::ParameterHandler& prm);

// Reads the declared entries and checks the constraints that involve several of them; throws
// cli::ParameterError naming the parameter, its value and the allowed range.
ShearCellSettings parse_shear_cell_parameters(const cli::ParameterHandler& prm);

}  // namespace bagnold::app
