// What every `bagnold` subcommand shares: its exit codes, the `FILE.prm [--set ...] [--output DIR]`
// arguments, and the timestamps and host name of the provenance attributes.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace bagnold::cli {

/// Exit codes of every subcommand (documented in `bagnold --help` and the README).
enum ExitCode : int { ok = 0, bad_input = 2, numerical_failure = 3, io_failure = 4 };

/// A malformed command line (unknown option, missing or extra parameter file).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CommandArguments {
  std::string prm_file, output;        // output empty: the caller's default
  std::vector<std::string> overrides;  // "Section/Key=value" from --set, in order
  bool help = false;                   // --help or -h given: print the usage and do nothing else
  bool resume = false;                 // --resume given (commands that can continue a run)
};

/// Parses `FILE.prm [--set "Section/Key=value"]... [--output DIR] [--help]` for the named command;
/// throws UsageError naming what is wrong (unless --help is given). `--resume` is accepted when
/// `resumable` is true.
CommandArguments parse_command_arguments(const std::string& command, const std::vector<std::string>& args,
                                         bool resumable = false);

/// Current UTC time as ISO 8601, e.g. 2026-12-13T21:40:00Z.
std::string now_iso();

std::string hostname();

}  // namespace bagnold::cli
