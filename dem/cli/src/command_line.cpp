#include "bagnold/cli/command_line.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "bagnold/cli/parameter_handler.h"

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

int run_with_exit_codes(const std::string& program, const std::string& usage, const std::function<int()>& command) {
  try {
    return command();
  } catch (const UsageError& e) {
    std::cerr << program << ": " << e.what() << "\n" << usage;
    return bad_input;
  } catch (const ParameterError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return bad_input;
  } catch (const std::exception& e) {  // filesystem errors included
    std::cerr << program << ": " << e.what() << "\n";
    return io_failure;
  }
}

void exec_sibling(const std::string& name, const std::vector<std::string>& args) {
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe").parent_path() / name;
  std::vector<std::string> owned{exe.string()};
  owned.insert(owned.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : owned) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(exe.c_str(), argv.data());
  throw std::runtime_error("cannot run " + exe.string() + ": " + std::strerror(errno) +
                           " (it is built with the toolkit; rebuild, or run it from the build folder)");
}

}  // namespace bagnold::cli
