#pragma once
// `bagnold homogenize SOURCE [--set "Section/Key=value"]... [--output DIR]`: the homogenization of
// a shear-cell run's saved particle snapshots (SOURCE: the run folder, its particles.h5 or one
// snapshot file), with what the run computes on the fly from its samples: the same sampler
// (shear_cell_microstructure.h) on every snapshot, the same window and blocking statistics
// (shear_cell_averages.h), the same DIR/results.h5 layout (/summary, /distributions, /fields,
// /timeseries) and DIR/fields.xmf. The scene's facts (diameter, material, shear rate, shape) come
// from the run's parameter text in the snapshots' provenance; Output/... (g(r) range, coarse
// graining) default to the run's and may be changed. The snapshots must carry their contacts
// (Output/Snapshot contacts = true in the run): the collisional stress, fabric and coordination
// need the forces, whose tangential part is not recoverable from positions.
#include <string>
#include <vector>

#include "bagnold/cli/parameter_handler.h"

namespace bagnold::app {

void declare_homogenize_parameters(cli::ParameterHandler& prm);

int run_homogenize_command(const std::vector<std::string>& args, const std::string& command_line);

}  // namespace bagnold::app
