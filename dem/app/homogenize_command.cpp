#include "homogenize_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <numbers>

#include "bagnold/cli/command_line.h"
#include "coarse_grained_output.h"
#include "microstructure_parameters.h"
#include "output_folder.h"
#include "saved_snapshot.h"
#include "shear_cell_averages.h"
#include "shear_cell_command.h"
#include "shear_cell_output.h"
#include "shear_cell_parameters.h"

namespace bagnold::app {

namespace fs = std::filesystem;
using cli::Pattern;

void declare_homogenize_parameters(cli::ParameterHandler& prm) {
  prm.enter_subsection("Homogenize");
  prm.declare_entry("First snapshot", "0", Pattern::integer(0, std::numeric_limits<int>::max()),
                    "Index of the first snapshot to use (particles/NNNNNN.h5): 1 leaves out the one taken at the "
                    "start, before the first sample, so that a run with a snapshot every sample is homogenized on "
                    "exactly its samples.");
  prm.declare_entry("Threads", "1", Pattern::integer(1, 1024), "OpenMP threads of the coarse graining.");
  prm.leave_subsection();
  prm.enter_subsection("Output");
  declare_microstructure_parameters(prm);  // defaults: the run's values, from the snapshots' provenance
  prm.leave_subsection();
}

namespace {

// The particles' volume as the run sums it (shear_cell.cpp): spheres from their radii, bodies of
// one shape as many times its volume, or, of several sizes, its volume times each scale cubed.
double solid_volume(const ShearCellSettings& s, const SavedSnapshot& snapshot) {
  const double n = double(snapshot.particles.size());
  double unit = 0.0;
  switch (s.shape) {
    case ParticleShape::spherocylinder:
      unit = dem::SpherocylinderBody::from_equivalent_diameter(s.diameter, s.aspect_ratio).volume();
      break;
    case ParticleShape::cylinder:
      unit = dem::CylinderBody::from_equivalent_diameter(s.diameter, s.aspect_ratio).volume();
      break;
    case ParticleShape::glued_spheres:
      unit = glued_sphere_rod(s).volume();
      break;
    case ParticleShape::superquadric:
      unit = superquadric_body(s).volume();
      break;
    default: {
      double v = 0.0;
      for (double r : snapshot.radius) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
      return v;
    }
  }
  if (snapshot.scale.empty()) return n * unit;
  double v = 0.0;
  for (double k : snapshot.scale) v += k * k * k * unit;
  return v;
}

}  // namespace

int run_homogenize_command(const std::vector<std::string>& args, const std::string& command_line) {
  const cli::CommandArguments a = cli::parse_command_arguments("homogenize", args);
  if (a.help) {
    std::cout << "usage: bagnold homogenize RUN_DIR|particles.h5|SNAPSHOT.h5 [--set \"Section/Key=value\"]... "
                 "[--output DIR]\n(bagnold params homogenize lists the parameters)\n";
    return cli::ExitCode::ok;
  }
  const auto start = std::chrono::steady_clock::now();
  const fs::path source = a.prm_file;
  const std::vector<fs::path> files = saved_snapshot_files(source);

  // The run's settings, and the homogenization's: the run's Output values, then --set.
  cli::ParameterHandler run_prm, prm;
  declare_shear_cell_parameters(run_prm);
  run_prm.parse_string(read_saved_snapshot(files.front()).parameters, files.front().string() + " (its run's parameters)");
  ShearCellSettings s = parse_shear_cell_parameters(run_prm);
  declare_homogenize_parameters(prm);
  for (const std::string& path : prm.declared_paths())
    if (path.rfind("Output/", 0) == 0) prm.set_override(path + "=" + run_prm.get(path));
  for (const std::string& o : a.overrides) prm.set_override(o);
  const std::size_t first = std::size_t(prm.get_integer("Homogenize/First snapshot"));
  if (first >= files.size())
    throw cli::ParameterError("Parameter \"Homogenize/First snapshot\" = \"" + prm.get("Homogenize/First snapshot") +
                              "\" is past the last of the " + std::to_string(files.size()) + " snapshots of " +
                              source.string());
  s.microstructure = parse_microstructure_parameters(prm);
  s.microstructure.threads = int(prm.get_integer("Homogenize/Threads"));

  ShearCellState run;
  MicrostructureSampler sampler(s.diameter, s.material.friction > 0.0, s.microstructure, run.microstructure);
  SavedSnapshot last;
  for (std::size_t k = first; k < files.size(); ++k) {
    SavedSnapshot snapshot = read_saved_snapshot(files[k]);
    if (!snapshot.has_contacts)
      throw cli::ParameterError("snapshot " + files[k].string() + " holds no contacts, which the collisional stress, "
                                "fabric and coordination need: rerun the shear cell with --set \"Output/Snapshot "
                                "contacts=true\"");
    const dem::LeesEdwardsBox box = snapshot.box(s.shear_rate);
    record_sample(sampler.add(snapshot.particles, snapshot.contacts, box), box, solid_volume(s, snapshot),
                  std::numeric_limits<double>::quiet_NaN(), run);
    last = std::move(snapshot);
  }
  const std::vector<double>& strain = run.series.strain;
  if (strain.size() > 1) s.sample_strain = (strain.back() - strain.front()) / double(strain.size() - 1);

  ShearCellResult r;
  average_steady_state(s, run, sampler, r);
  r.shear_rate = s.shear_rate;
  r.strain = last.strain;
  r.steps = last.step;
  r.box_lengths = last.box_lengths;
  r.max_overlap = r.max_approach_speed = std::numeric_limits<double>::quiet_NaN();
  r.stop_reason = "homogenized " + std::to_string(strain.size()) + " snapshots of " + source.string();
  r.contact_law = "(the run's: see the parameters)";
  r.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const fs::path output = !a.output.empty() ? fs::path(a.output)
                          : fs::is_directory(source) ? source / "homogenized"
                                                     : source.parent_path() / "homogenized";
  const fs::path results = prepare_output_folder(output);
  Provenance prov;
  prov.parameters = prm.print_parameters();
  prov.command_line = command_line;
  prov.host = cli::hostname();
  prov.start_time = cli::now_iso();
  prov.threads = s.microstructure.threads;
  prov.seed = s.seed;
  write_shear_cell_results(results.string(), r, prov);
  if (!r.microstructure.fields.mean.density.empty())
    write_coarse_grained_xdmf((output / fields_xdmf_file_name).string(), results.filename().string(),
                              r.microstructure.coarse_graining.grid);
  const ShearCellMicrostructure& m = r.microstructure;
  std::printf("snapshots        %zu (from %zu), steady from strain %.3g (%zu samples, %.1f independent)\n",
              strain.size(), first, r.steady_from_strain, strain.size() - r.first_steady_sample,
              r.pressure.effective_samples);
  std::printf("pressure         %.6g +- %.2g Pa   shear stress %.6g +- %.2g Pa\n", r.pressure.mean,
              r.pressure.standard_error, r.shear_stress.mean, r.shear_stress.standard_error);
  std::printf("coordination     %.3f   order parameter %.3f   A_eff %.4f\n", m.summary.coordination_number.mean,
              m.summary.order_parameter.mean, m.summary.effective_projected_area.mean);
  std::printf("results          %s\n", results.string().c_str());
  return cli::ExitCode::ok;
}

}  // namespace bagnold::app
