#pragma once
// The homogenization's own parameters, in a command's Output subsection: the range of g(r) and the
// coarse-grained fields' grid and kernel. Declared once for the commands that measure a shear
// cell's microstructure: `bagnold shear-cell` on the fly, `bagnold homogenize` from its snapshots.
#include "bagnold/cli/parameter_handler.h"
#include "shear_cell_microstructure.h"

namespace bagnold::app {

// Declares "Radial distribution range" and the subsection "Coarse graining" in the current
// subsection (Output).
void declare_microstructure_parameters(cli::ParameterHandler& prm);

// Reads them back from Output/...; the threads are left at 1.
MicrostructureSettings parse_microstructure_parameters(const cli::ParameterHandler& prm);

}  // namespace bagnold::app
