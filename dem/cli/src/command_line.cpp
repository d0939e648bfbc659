#include "bagnold/cli/command_line.h"

#include <unistd.h>

#include <ctime>

namespace bagnold::cli {

CommandArguments parse_command_arguments(const std::string& command, const std::vector<std::string>& args,
                                         bool resumable) {
  CommandArguments a;
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--help" || args[k] == "-h") a.help = true;
    else if (args[k] == "--set" && k + 1 < args.size()) a.overrides.push_back(args[++k]);
    else if (args[k] == "--output" && k + 1 < args.size()) a.output = args[++k];
    else if (args[k] == "--resume" && resumable) a.resume = true;
    else if (args[k].rfind("--", 0) == 0) throw UsageError("unknown or incomplete option \"" + args[k] + "\"");
    else if (a.prm_file.empty()) a.prm_file = args[k];
    else throw UsageError("more than one parameter file given (\"" + a.prm_file + "\", \"" + args[k] + "\")");
  }
  if (a.prm_file.empty() && !a.help) throw UsageError(command + " needs a parameter file");
  return a;
}

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string hostname() {
  char buf[256] = {};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

}  // namespace bagnold::cli
