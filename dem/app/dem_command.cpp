#include "dem_command.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>

#include "bagnold/cli/command_line.h"
#include "dem_chute_output.h"
#include "dem_chute_parameters.h"
#include "output_folder.h"

namespace bagnold::app {

int run_dem_command(const std::vector<std::string>& args, const std::string& command_line) {
  const cli::CommandArguments a = cli::parse_command_arguments("dem", args);
  if (a.help) {
    std::cout << "usage: bagnold dem FILE.prm [--set \"Section/Key=value\"]... [--output DIR]\n"
                 "  Scene/Preset = chute; `bagnold params dem` lists every parameter\n";
    return cli::ok;
  }
  cli::ParameterHandler prm;
  declare_dem_parameters(prm);
  prm.parse_file(a.prm_file);
  for (const std::string& o : a.overrides) prm.set_override(o);
  const DemChuteSettings settings = parse_dem_chute_parameters(prm);
  const std::filesystem::path output =
      a.output.empty() ? std::filesystem::path(a.prm_file).stem() : std::filesystem::path(a.output);
  const std::filesystem::path results = prepare_output_folder(output);

  Provenance prov;
  prov.parameters = prm.print_parameters();
  prov.command_line = command_line;
  prov.host = cli::hostname();
  prov.start_time = cli::now_iso();
  prov.threads = settings.threads;
  prov.seed = settings.seed;
  std::cerr << "bagnold dem: chute at " << settings.inclination * 180.0 / std::numbers::pi << " deg, depth " << settings.depth
            << " d, " << settings.threads << " thread(s)\n";
  const bool tty = isatty(STDERR_FILENO);
  const DemChuteResult r = run_dem_chute(settings, [&](const DemChuteProgress& p) {
    std::fprintf(stderr, "%s%-9s t %.1f/%.1f sqrt(d/g)  mean v_x %.4g m/s  elapsed %.0f s%s", tty ? "\r" : "",
                 p.phase, p.time, p.end_time, p.mean_velocity_x, p.elapsed_seconds, tty ? "   " : "\n");
    std::fflush(stderr);
  });
  if (tty) std::cerr << "\n";
  prov.end_time = cli::now_iso();
  write_dem_chute_results(results.string(), settings, r, prov);

  const double u_scale = std::sqrt(settings.gravity * settings.diameter);
  std::printf("contact law      %s\n", r.contact_law.c_str());
  std::printf("particles        %zu flowing on %zu fixed base spheres; lid %.1f d above the base\n", r.flowing, r.base,
              r.lid_height / settings.diameter);
  std::printf("time step        %.4g s  (contact time %.4g s at %.3g m/s: %.1f steps)\n", r.time_step, r.contact_time,
              r.impact_speed_scale, r.contact_time / r.time_step);
  std::printf("mean velocity    %.4g m/s = %.4g sqrt(g d)   kinetic energy change over the window %.3g\n",
              r.mean_velocity, r.mean_velocity / u_scale, r.kinetic_energy_relative_change);
  std::printf("speed            %.3g particle-steps/s, %llu steps, %llu neighbour builds\n",
              r.particle_steps_per_second, static_cast<unsigned long long>(r.steps),
              static_cast<unsigned long long>(r.neighbor_builds));
  std::printf("results          %s\n", results.string().c_str());
  return cli::ok;
}

}  // namespace bagnold::app
