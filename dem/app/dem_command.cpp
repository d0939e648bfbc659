#include "dem_command.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <numbers>

#include "bagnold/cli/command_line.h"
#include "dem_chute_output.h"
#include "dem_chute_parameters.h"
#include "dem_scene_output.h"
#include "dem_scene_parameters.h"
#include "output_folder.h"

namespace bagnold::app {

namespace {

// The output folder (DIR, or the parameter file's stem), prepared, and the results file in it.
std::filesystem::path results_file(const cli::CommandArguments& a) {
  return prepare_output_folder(a.output.empty() ? std::filesystem::path(a.prm_file).stem()
                                                : std::filesystem::path(a.output));
}

Provenance provenance(const cli::ParameterHandler& prm, const std::string& command_line, int threads) {
  Provenance prov;
  prov.parameters = prm.print_parameters();
  prov.command_line = command_line;
  prov.host = cli::hostname();
  prov.start_time = cli::now_iso();
  prov.threads = threads;
  prov.seed = static_cast<unsigned long long>(prm.get_integer("Run/Seed"));
  return prov;
}

// Seconds left at the mean rate so far, from the simulated time done of the total (both in sqrt(d/g)).
double seconds_left(double elapsed, double done, double total) {
  return done > 0.0 ? elapsed * std::max(0.0, total - done) / done : 0.0;
}

// Scene/Preset = hopper or none: fill, settle, discharge (dem_scene.h).
int run_scene(const cli::ParameterHandler& prm, const cli::CommandArguments& a, const std::string& command_line) {
  const bool hopper = prm.get("Scene/Preset") == "hopper";
  const DemScene scene =
      hopper ? hopper_scene(parse_hopper_parameters(prm))
             : parse_scene_parts(prm, std::filesystem::absolute(a.prm_file).parent_path());
  const DemSceneRun run = parse_scene_run(prm);
  const std::filesystem::path results = results_file(a);
  Provenance prov = provenance(prm, command_line, run.threads);
  std::cerr << "bagnold dem: " << scene.name << " scene, " << scene.insertions.front().count << " spheres to pour, "
            << run.threads << " thread(s)\n";
  const bool tty = isatty(STDERR_FILENO);
  // The fill and the settling end early once the spheres are in and at rest: the ETA is an upper bound.
  const double longest = run.fill_time + run.settle_time + run.discharge_time;
  const DemSceneResult r = run_dem_scene(scene, run, [&](const DemSceneProgress& p) {
    std::fprintf(stderr, "%s%-9s t %.1f/%.1f sqrt(d/g)  %zu particles  discharged %.4g kg  elapsed %.0f s  ETA <= %.0f s%s",
                 tty ? "\r" : "", p.phase, p.time, longest, p.particles, p.discharged_mass, p.elapsed_seconds,
                 seconds_left(p.elapsed_seconds, p.time, longest), tty ? "   " : "\n");
    std::fflush(stderr);
  });
  if (tty) std::cerr << "\n";
  prov.end_time = cli::now_iso();
  write_dem_scene_results(results.string(), scene, r, prov);
  std::printf("contact law      %s\n", r.contact_law.c_str());
  std::printf("fill             %zu particles, %.4g kg, bulk density %.4g kg/m^3 (poured %zu)\n", r.filled_particles,
              r.fill_mass, r.bulk_density, r.inserted);
  std::printf("time step        %.4g s  (contact time %.4g s at %.3g m/s: %.1f steps)\n", r.time_step, r.contact_time,
              r.impact_speed_scale, r.contact_time / r.time_step);
  std::printf("discharge rate   %.5g +- %.2g kg/s over [%.3g, %.3g] s%s\n", r.discharge_rate, r.discharge_rate_stderr,
              r.window_start, r.window_end, r.steady ? "" : "  (not steady: longer Discharge/Discharge time)");
  std::printf("mass balance     inserted %.6g kg = in the scene %.6g + removed %.6g (difference %.2g)\n",
              r.inserted_mass, r.mass_in_scene, r.removed_mass, r.inserted_mass - r.mass_in_scene - r.removed_mass);
  std::printf("speed            %.3g particle-steps/s, %llu steps\n", r.particle_steps_per_second,
              static_cast<unsigned long long>(r.steps));
  std::printf("results          %s\n", results.string().c_str());
  return cli::ok;
}

}  // namespace

int run_dem_command(const std::vector<std::string>& args, const std::string& command_line) {
  const cli::CommandArguments a = cli::parse_command_arguments("dem", args);
  if (a.help) {
    std::cout << "usage: bagnold dem FILE.prm [--set \"Section/Key=value\"]... [--output DIR]\n"
                 "  Scene/Preset = chute | hopper | none; `bagnold params dem` lists every parameter\n";
    return cli::ok;
  }
  cli::ParameterHandler prm;
  declare_dem_parameters(prm);
  declare_scene_parameters(prm);
  prm.parse_file(a.prm_file);
  for (const std::string& o : a.overrides) prm.set_override(o);
  if (prm.get("Scene/Preset") != "chute") return run_scene(prm, a, command_line);
  const DemChuteSettings settings = parse_dem_chute_parameters(prm);
  const std::filesystem::path results = results_file(a);
  Provenance prov = provenance(prm, command_line, settings.threads);
  std::cerr << "bagnold dem: chute at " << settings.inclination * 180.0 / std::numbers::pi << " deg, depth " << settings.depth
            << " d, " << settings.threads << " thread(s)\n";
  const bool tty = isatty(STDERR_FILENO);
  const DemChuteResult r = run_dem_chute(settings, [&](const DemChuteProgress& p) {
    std::fprintf(stderr, "%s%-9s t %.1f/%.1f sqrt(d/g)  mean v_x %.4g m/s  elapsed %.0f s  ETA %.0f s%s", tty ? "\r" : "",
                 p.phase, p.time, p.end_time, p.mean_velocity_x, p.elapsed_seconds,
                 seconds_left(p.elapsed_seconds, p.time, p.end_time), tty ? "   " : "\n");
    std::fflush(stderr);
  });
  if (tty) std::cerr << "\n";
  prov.end_time = cli::now_iso();
  write_dem_chute_results(results.string(), settings, r, prov);

  const double u_scale = std::sqrt(settings.gravity * settings.diameter);
  std::printf("contact law      %s\n", r.contact_law.c_str());
  std::printf("particles        %zu flowing %ss on %zu fixed base spheres; lid %.1f d above the base\n", r.flowing,
              r.shape.empty() ? "sphere" : r.shape.c_str(), r.base, r.lid_height / settings.diameter);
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
