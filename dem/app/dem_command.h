#pragma once
// `bagnold dem FILE.prm [--set "Section/Key=value"]... [--output DIR]`: a DEM scene assembled from
// walls, gravity and fixed particles, chosen by Scene/Preset (chute for now); writes DIR/results.h5.
#include <string>
#include <vector>

namespace bagnold::app {

// Returns the exit code; throws cli::UsageError, cli::ParameterError, NumericalInstability or
// std::filesystem::filesystem_error like the other subcommands.
int run_dem_command(const std::vector<std::string>& args, const std::string& command_line);

}  // namespace bagnold::app
