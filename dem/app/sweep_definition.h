#pragma once
// What `bagnold sweep` runs: a base shear-cell parameter file and the list of points, each a set of
// overrides of its entries. Points come from a cartesian product of axes and/or an explicit list:
//
//   subsection Sweep
//     set Base   = base.prm
//     set Axes   = Shear cell/Solid fraction = 0.1, 0.3, 0.5; Material/Friction = 0, 0.5
//     set Points = Shear cell/Solid fraction = 0.55 & Material/Friction = 0.5
//   end
//
// gives 2 x 3 grid points (the last axis varies fastest) followed by one explicit point.
#include <string>
#include <utility>
#include <vector>

#include "bagnold/cli/parameter_handler.h"

namespace bagnold::app {

using Assignment = std::pair<std::string, std::string>;  // parameter path, value

struct SweepDefinition {
  std::string base_file;                     // shear-cell parameter file (resolved path)
  std::vector<std::string> swept;            // parameter paths that vary, in order of first mention
  std::vector<std::vector<Assignment>> points;
  int workers = 1;                           // points run at once
  int threads_per_worker = 1;
  bool retry_failed = false;
};

void declare_sweep_parameters(cli::ParameterHandler& prm);

/// Builds the point list and checks every point against the shear-cell declarations before anything
/// runs: a bad axis value throws cli::ParameterError naming the point, the parameter and the range.
/// Relative base paths are taken relative to the sweep file's folder.
SweepDefinition parse_sweep_parameters(const cli::ParameterHandler& prm, const std::string& sweep_file);

/// Overrides of one point as --set arguments, with the thread count appended.
std::vector<std::string> point_overrides(const SweepDefinition& sweep, std::size_t point);

}  // namespace bagnold::app
