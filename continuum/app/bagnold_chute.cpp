// bagnold-chute: `bagnold chute ARGS...` and `bagnold params chute` (as `bagnold-chute --params`).
// `bagnold` hands these over to this executable so that only the continuum solver's process loads
// deal.II and its solver libraries.
#include <string>
#include <vector>

#include "bagnold/cli/command_line.h"
#include "chute_command.h"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  // The command line as the user typed it, for the provenance attributes.
  std::string command_line = "bagnold chute";
  for (const std::string& a : args) command_line += " " + a;
  return bagnold::cli::run_with_exit_codes("bagnold", "usage: bagnold chute FILE.prm [--set \"Section/Key=value\"]... [--output DIR]\n", [&] {
    if (args.size() == 1 && args[0] == "--params") return bagnold::app::print_chute_parameters();
    return bagnold::app::chute_command(args, command_line);
  });
}
