// bagnold: the command-line front end of the toolkit.
//
//   bagnold shear-cell FILE.prm [--set "Section/Key=value"]... [--output DIR]
//   bagnold params shear-cell
//   bagnold version
//
// Exit codes: 0 success, 2 bad input (parameters, command line), 3 numerical failure (the run went
// unstable), 4 input/output failure.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "bagnold/cli/parameter_handler.h"
#include "bagnold/version.h"
#include "chute_command.h"
#include "shear_cell.h"
#include "shear_cell_output.h"
#include "shear_cell_parameters.h"

namespace {

using namespace bagnold;

enum ExitCode { ok = 0, bad_input = 2, numerical_failure = 3, io_failure = 4 };

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char* usage =
    "usage: bagnold COMMAND [ARGS]\n"
    "commands:\n"
    "  shear-cell FILE.prm [--set \"Section/Key=value\"]... [--output DIR]\n"
    "                      simple shear in a Lees-Edwards cell; writes DIR/results.h5 (DIR defaults to\n"
    "                      the parameter file's name without .prm)\n"
    "  chute FILE.prm [--set \"Section/Key=value\"]... [--output DIR]\n"
    "                      steady mu(I) chute flow (deal.II) against the Bagnold profile; writes DIR/summary.h5 and VTU\n"
    "  params shear-cell   every parameter with default, unit, allowed range and documentation\n"
    "  version             version and git hash\n"
    "exit codes: 0 ok, 2 bad input, 3 numerical failure, 4 I/O failure\n";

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

// Progress on stderr: one line every few seconds (a terminal shows it in place).
void report_progress(const app::ShearCellProgress& p, double stress_unit) {
  const double eta = p.strain > 0 ? p.elapsed_seconds * (p.max_strain - p.strain) / p.strain : 0.0;
  const bool tty = isatty(STDERR_FILENO);
  std::fprintf(stderr, "%sstep %llu  strain %.2f/%g  t %.4g s  p* %.4g  tau* %.4g  elapsed %.0f s  ETA <= %.0f s%s",
               tty ? "\r" : "", static_cast<unsigned long long>(p.step), p.strain, p.max_strain, p.time,
               p.pressure / stress_unit, p.shear_stress / stress_unit, p.elapsed_seconds, eta, tty ? "   " : "\n");
  std::fflush(stderr);
}

int shear_cell(const std::vector<std::string>& args, const std::string& command_line) {
  std::string prm_file, output;
  std::vector<std::string> overrides;
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--set" && k + 1 < args.size()) overrides.push_back(args[++k]);
    else if (args[k] == "--output" && k + 1 < args.size()) output = args[++k];
    else if (args[k] == "--help" || args[k] == "-h") { std::cout << usage; return ok; }
    else if (args[k].rfind("--", 0) == 0) throw UsageError("unknown or incomplete option \"" + args[k] + "\"");
    else if (prm_file.empty()) prm_file = args[k];
    else throw UsageError("more than one parameter file given (\"" + prm_file + "\", \"" + args[k] + "\")");
  }
  if (prm_file.empty()) throw UsageError("shear-cell needs a parameter file");

  // Everything is validated before anything is written.
  cli::ParameterHandler prm;
  app::declare_shear_cell_parameters(prm);
  prm.parse_file(prm_file);
  for (const std::string& o : overrides) prm.set_override(o);
  const app::ShearCellSettings settings = app::parse_shear_cell_parameters(prm);
  if (output.empty()) output = std::filesystem::path(prm_file).stem().string();

  // Fail on an unwritable output folder now, not after the run.
  std::error_code ec;
  std::filesystem::create_directories(output, ec);
  const std::string results = (std::filesystem::path(output) / "results.h5").string();
  {
    std::ofstream probe(results + ".tmp");
    if (ec || !probe) {
      std::cerr << "bagnold: cannot write to output folder \"" << output << "\""
                << (ec ? ": " + ec.message() : std::string()) << "\n";
      return io_failure;
    }
  }
  std::filesystem::remove(results + ".tmp");

  app::Provenance prov;
  prov.parameters = prm.print_parameters();
  prov.command_line = command_line;
  prov.host = hostname();
  prov.start_time = now_iso();
  prov.threads = settings.threads;
  prov.seed = settings.seed;
  const double stress_unit = settings.material.density * settings.diameter * settings.diameter *
                             settings.shear_rate * settings.shear_rate;
  std::cerr << "bagnold shear-cell: " << settings.number << " spheres, solid fraction " << settings.solid_fraction
            << ", shear rate " << settings.shear_rate << " 1/s, " << settings.threads << " thread(s)\n";
  const app::ShearCellResult r =
      app::run_shear_cell(settings, [&](const app::ShearCellProgress& p) { report_progress(p, stress_unit); });
  prov.end_time = now_iso();
  if (isatty(STDERR_FILENO)) std::cerr << "\n";
  write_shear_cell_results(results, r, prov);

  std::printf("contact law      %s\n", r.contact_law.c_str());
  std::printf("time step        %.4g s  (contact time %.4g s at %.3g m/s: %.1f steps; Rayleigh time %.4g s)\n",
              r.time_step, r.contact_time, r.impact_speed_scale, r.contact_time / r.time_step, r.rayleigh_time);
  std::printf("stopped          %s after %llu steps, strain %.2f (steady from %.2f)\n", r.stop_reason.c_str(),
              static_cast<unsigned long long>(r.steps), r.strain, r.steady_from_strain);
  std::printf("pressure         %.6g +- %.2g Pa   p/(rho d^2 g^2)    = %.5g +- %.2g\n", r.pressure.mean,
              r.pressure.standard_error, r.normalized_pressure.mean, r.normalized_pressure.standard_error);
  std::printf("shear stress     %.6g +- %.2g Pa   -s_xy/(rho d^2 g^2) = %.5g +- %.2g\n", r.shear_stress.mean,
              r.shear_stress.standard_error, r.normalized_shear_stress.mean, r.normalized_shear_stress.standard_error);
  std::printf("friction tau/p   %.4f +- %.4f   inertial number %.4g   solid fraction %.4f\n",
              r.friction_coefficient.mean, r.friction_coefficient.standard_error, r.inertial_number.mean,
              r.solid_fraction.mean);
  std::printf("coordination     %.3f   granular temperature %.4g m^2/s^2\n", r.coordination_number.mean,
              r.granular_temperature.mean);
  std::printf("speed            %.3g particle-steps/s (%llu neighbour builds)\n", r.particle_steps_per_second,
              static_cast<unsigned long long>(r.neighbor_builds));
  std::printf("results          %s\n", results.c_str());
  return ok;
}

int params(const std::vector<std::string>& args) {
  if (args.size() == 1 && args[0] == "chute") return app::print_chute_parameters();
  if (args.size() != 1 || args[0] != "shear-cell") throw UsageError("params takes one command name: shear-cell");
  cli::ParameterHandler prm;
  app::declare_shear_cell_parameters(prm);
  std::cout << prm.print_declarations();
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string command_line;
  for (int k = 0; k < argc; ++k) command_line += (k ? " " : "") + std::string(argv[k]);
  try {
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
      std::cout << usage;
      return args.empty() ? bad_input : ok;
    }
    const std::string command = args[0];
    args.erase(args.begin());
    if (command == "shear-cell") return shear_cell(args, command_line);
    if (command == "chute") return app::chute_command(args, command_line);
    if (command == "params") return params(args);
    if (command == "version") {
      std::cout << "bagnold " << bagnold::version << " (" << bagnold::git_hash << ")\n";
      return ok;
    }
    throw UsageError("unknown command \"" + command + "\"");
  } catch (const UsageError& e) {
    std::cerr << "bagnold: " << e.what() << "\n" << usage;
    return bad_input;
  } catch (const cli::ParameterError& e) {
    std::cerr << "bagnold: " << e.what() << "\n";
    return bad_input;
  } catch (const app::NumericalInstability& e) {
    std::cerr << "\nbagnold: " << e.what() << "\n";
    return numerical_failure;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "bagnold: " << e.what() << "\n";
    return io_failure;
  } catch (const std::exception& e) {
    std::cerr << "bagnold: " << e.what() << "\n";
    return io_failure;
  }
}
