#include "shear_cell_command.h"

#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "bagnold/cli/command_line.h"
#include "bagnold/cli/parameter_handler.h"
#include "bagnold/cli/progress_line.h"
#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/version.h"
#include "checkpoint.h"
#include "coarse_grained_output.h"
#include "durable_file.h"
#include "output_folder.h"
#include "particle_snapshots.h"
#include "shear_cell_output.h"
#include "shear_cell_state.h"
#include "shear_cell_parameters.h"

namespace bagnold::app {

namespace {

// Progress on stderr: one line every few seconds (the run calls this that often; a terminal shows it in place).
void report_progress(cli::ProgressLine& line, const ShearCellProgress& p, double stress_unit) {
  const double eta = p.strain > 0 ? p.elapsed_seconds * (p.max_strain - p.strain) / p.strain : 0.0;
  char text[256];
  std::snprintf(text, sizeof text, "%s step %llu  strain %.2f/%g  t %.4g s  p* %.4g  tau* %.4g  elapsed %s  ETA <= %s",
                cli::progress_bar(p.max_strain > 0 ? p.strain / p.max_strain : 0.0).c_str(),
                static_cast<unsigned long long>(p.step), p.strain, p.max_strain, p.time, p.pressure / stress_unit,
                p.shear_stress / stress_unit, cli::duration_text(p.elapsed_seconds).c_str(),
                cli::duration_text(eta).c_str());
  line.print(text, true);
}

// The packing of non-spherical shapes, which takes minutes for long rods near their jamming fraction.
void report_packing(cli::ProgressLine& line, const dem::RigidPackingProgress& p, double elapsed_seconds) {
  char spins[64] = "";
  if (p.spin_rounds > 0) std::snprintf(spins, sizeof spins, "  spin rounds %d/%d", p.spin_round, p.spin_rounds);
  char text[256];
  std::snprintf(text, sizeof text,
                "packing: solid fraction %.3f/%g%s  largest overlap %.3g%% of the smallest dimension (relaxing below "
                "%.3g%%)  elapsed %s",
                p.solid_fraction, p.target, spins, 100.0 * p.overlap, 100.0 * p.tolerance,
                cli::duration_text(elapsed_seconds).c_str());
  line.print(text);
}

void print_report(const ShearCellResult& r, const std::string& results) {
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
  const homogenization::MicrostructureSummary& m = r.microstructure.summary;
  std::printf("coordination     %.3f   rattlers %.3f   granular temperature %.4g m^2/s^2 (rotational %.4g)\n",
              m.coordination_number.mean, m.rattler_fraction.mean, r.granular_temperature.mean,
              r.microstructure.rotational_temperature.mean);
  std::printf("anisotropies     a_c %.3f  a_n %.3f  a_t %.3f  a_ln %.3f  a_lt %.3f%s\n", m.anisotropies[0].magnitude.mean,
              m.anisotropies[1].magnitude.mean, m.anisotropies[2].magnitude.mean, m.anisotropies[3].magnitude.mean,
              m.anisotropies[4].magnitude.mean, r.microstructure.velocity_profile.shear_banded ? "   SHEAR-BANDED" : "");
  std::printf("speed            %.3g particle-steps/s (%llu neighbour builds)\n", r.particle_steps_per_second,
              static_cast<unsigned long long>(r.neighbor_builds));
  std::printf("results          %s\n", results.c_str());
}

// Contacts the narrow phase could not resolve ran with no force: said on stderr, whether or not
// the report is printed, with where the first one's pose is.
void warn_of_unresolved_contacts(const ShearCellResult& r, const std::string& results) {
  if (r.unresolved_contacts == 0) return;
  const dem::NarrowPhaseFailure& f = *r.first_unresolved;
  std::fprintf(stderr,
               "bagnold shear-cell: WARNING: the narrow phase could not resolve %llu contact(s) on the sampling "
               "steps; they carried no force. The first, bodies %llu and %llu at step %llu (strain %.4g), is in %s "
               "under /diagnostics/narrow_phase_failure (superquadric_superquadric.h describes the failure mode): "
               "lower Particles/Blockiness (now %g)\n",
               static_cast<unsigned long long>(r.unresolved_contacts), static_cast<unsigned long long>(f.tag_i),
               static_cast<unsigned long long>(f.tag_j), static_cast<unsigned long long>(f.step), f.strain,
               results.c_str(), f.blockiness);
}

// summary.json keys of the anisotropies, in the order of homogenization::anisotropy_kinds.
constexpr std::array<const char*, 5> anisotropy_names{"a_c", "a_n", "a_t", "a_ln", "a_lt"};

// The flat record a sweep table row is made of: the run's fixed inputs that closures depend on and
// every steady-state mean with its standard error. JSON has no NaN, so a missing value is null.
void write_summary(const std::filesystem::path& path, const ShearCellSettings& s, const ShearCellResult& r) {
  nlohmann::json j;
  const auto number = [&](const std::string& key, double v) { j[key] = std::isfinite(v) ? nlohmann::json(v) : nullptr; };
  const auto estimate = [&](const std::string& key, const Estimate& e) {
    number(key, e.mean);
    number(key + "_stderr", e.standard_error);
  };
  const auto steady_mean = [&](const std::string& key, const homogenization::SteadyMean& e) {
    estimate(key, {e.mean, e.standard_error});
  };
  const ShearCellMicrostructure& micro = r.microstructure;
  number("shear_rate", r.shear_rate);
  number("diameter", s.diameter);
  number("density", s.material.density);
  number("friction", s.material.friction);
  number("restitution", s.material.restitution);
  number("aspect_ratio", s.aspect_ratio);
  steady_mean("a_eff", micro.summary.effective_projected_area);
  steady_mean("order_parameter", micro.summary.order_parameter);
  steady_mean("director_angle", micro.summary.director_angle);
  number("number", double(s.number));
  estimate("pressure", r.pressure);
  estimate("shear_stress", r.shear_stress);
  estimate("normalized_pressure", r.normalized_pressure);
  estimate("normalized_shear_stress", r.normalized_shear_stress);
  estimate("friction_coefficient", r.friction_coefficient);
  estimate("inertial_number", r.inertial_number);
  estimate("normal_stress_yy", r.normal_stress_yy);
  estimate("friction_coefficient_yy", r.friction_coefficient_yy);
  estimate("inertial_number_yy", r.inertial_number_yy);
  estimate("solid_fraction", r.solid_fraction);
  estimate("granular_temperature", r.granular_temperature);
  steady_mean("rotational_temperature", micro.rotational_temperature);
  steady_mean("coordination_number", micro.summary.coordination_number);
  steady_mean("rattler_fraction", micro.summary.rattler_fraction);
  for (std::size_t k = 0; k < anisotropy_names.size(); ++k)
    steady_mean(anisotropy_names[k], micro.summary.anisotropies[k].magnitude);
  steady_mean("contact_radial_distribution", micro.contact_radial_distribution);
  number("shear_banded", micro.velocity_profile.shear_banded ? 1.0 : 0.0);
  number("converged", r.converged ? 1.0 : 0.0);
  number("unresolved_contacts", double(r.unresolved_contacts));
  number("strain", r.strain);
  number("steady_from_strain", r.steady_from_strain);
  number("wall_time", r.wall_time);
  j["stop_reason"] = r.stop_reason;
  write_text_durably(path, j.dump(2) + "\n");
}

// What the snapshot files say about the bodies' shape.
SnapshotShape snapshot_shape(const ShearCellSettings& s) {
  switch (s.shape) {
    case ParticleShape::spherocylinder: {
      const auto b = dem::SpherocylinderBody::from_equivalent_diameter(s.diameter, s.aspect_ratio);
      return {"spherocylinder", 2.0 * b.radius, 2.0 * (b.half_length + b.radius)};
    }
    case ParticleShape::cylinder: {
      const auto b = dem::CylinderBody::from_equivalent_diameter(s.diameter, s.aspect_ratio);
      return {"cylinder", 2.0 * b.radius, 2.0 * b.half_length};
    }
    case ParticleShape::glued_spheres: {  // the spheres' diameter, the rod's length tip to tip
      const auto b = glued_sphere_rod(s);
      return {"glued spheres", 2.0 * b.radius, 2.0 * (b.half_length + b.radius)};
    }
    case ParticleShape::superquadric: {
      const auto b = superquadric_body(s);
      return {"superquadric", 2.0 * b.radius, 2.0 * b.half_length};
    }
    default:
      return {"sphere", s.diameter, s.diameter};
  }
}

}  // namespace

ShearCellResult run_shear_cell_job(const ShearCellJob& job) {
  cli::ParameterHandler prm;
  declare_shear_cell_parameters(prm);
  prm.parse_file(job.parameter_file);
  for (const std::string& o : job.overrides) prm.set_override(o);
  const ShearCellSettings settings = parse_shear_cell_parameters(prm);
  const std::filesystem::path output =
      job.output.empty() ? std::filesystem::path(job.parameter_file).stem() : std::filesystem::path(job.output);

  Provenance prov;
  prov.parameters = prm.print_parameters();
  prov.command_line = job.command_line;
  prov.host = cli::hostname();
  prov.start_time = cli::now_iso();
  prov.threads = settings.threads;
  prov.seed = settings.seed;

  // A checkpoint is a run's only copy of hours of work: continue it, or make the user remove it.
  const std::filesystem::path checkpoint = output / checkpoint_file_name;
  std::optional<Checkpoint> resumed;
  if (std::filesystem::exists(checkpoint)) {
    if (!job.resume)
      throw cli::UsageError("output folder \"" + output.string() + "\" holds a checkpoint of an unfinished run: pass "
                            "--resume to continue it, or remove " + checkpoint.string() + " to start afresh");
    resumed = read_checkpoint(checkpoint);
    check_resume_parameters(resumed->parameters, prov.parameters);
    prov.start_time = resumed->start_time;
  }

  // Fail on an unwritable output folder now, not after the run.
  const std::filesystem::path results = prepare_output_folder(output);
  // A rerun into the same folder must not leave the old marker beside new results, nor a fresh
  // run old snapshots beside its own (a resumed run keeps those its checkpoint lists).
  std::filesystem::remove(output / summary_file_name);
  std::filesystem::remove(output / fields_xdmf_file_name);
  if (!resumed)
    for (const char* old : {"particles", "particles.h5", "particles.xmf"}) std::filesystem::remove_all(output / old);

  const double stress_unit = settings.material.density * settings.diameter * settings.diameter *
                             settings.shear_rate * settings.shear_rate;
  if (job.show_progress) {
    const char* bodies = settings.shape == ParticleShape::sphere           ? " spheres"
                         : settings.shape == ParticleShape::spherocylinder ? " spherocylinders"
                         : settings.shape == ParticleShape::glued_spheres  ? " glued-sphere rods"
                         : settings.shape == ParticleShape::superquadric   ? " superquadrics"
                                                                           : " cylinders";
    std::cerr << "bagnold shear-cell: " << settings.number << bodies << ", solid fraction " << settings.solid_fraction
              << ", shear rate " << settings.shear_rate << " 1/s, " << settings.threads << " thread(s)\n";
    if (resumed)
      std::cerr << "resuming from " << checkpoint.string() << " at step " << resumed->state.steps << ", strain "
                << resumed->state.box_strain << "\n";
    else if (job.resume)
      std::cerr << "no checkpoint in " << output.string() << ": starting from the beginning\n";
  }
  ShearCellHooks hooks;
  cli::ProgressLine progress_line;
  const auto job_start = std::chrono::steady_clock::now();
  if (job.show_progress) {
    hooks.progress = [&](const ShearCellProgress& p) { report_progress(progress_line, p, stress_unit); };
    hooks.packing = [&](const dem::RigidPackingProgress& p) {
      report_packing(progress_line, p,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - job_start).count());
    };
  }
  if (settings.checkpoint_interval_steps > 0 || settings.checkpoint_interval_minutes > 0)
    hooks.checkpoint = [&](const ShearCellState& state) { write_checkpoint(checkpoint, state, prov); };
  std::optional<ParticleSnapshotWriter> snapshots;
  if (settings.snapshot_interval_strain > 0 || settings.snapshot_interval_steps > 0) {
    snapshots.emplace(output, snapshot_shape(settings), prov, settings.snapshot_contacts);
    hooks.snapshot = [&](const ShearCellState& state) { snapshots->write(state); };
  }
  const ShearCellResult r = run_shear_cell(settings, hooks, resumed ? &resumed->state : nullptr);
  prov.end_time = cli::now_iso();
  progress_line.finish();
  write_shear_cell_results(results.string(), r, prov);
  if (!r.microstructure.fields.mean.density.empty())
    write_coarse_grained_xdmf((output / fields_xdmf_file_name).string(), results.filename().string(),
                              r.microstructure.coarse_graining.grid);
  write_summary(output / summary_file_name, settings, r);
  std::filesystem::remove(checkpoint);
  if (job.show_progress) print_report(r, results.string());
  warn_of_unresolved_contacts(r, results.string());
  return r;
}

}  // namespace bagnold::app
