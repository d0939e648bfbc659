#include "hopper_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>

#include "bagnold/cli/command_line.h"
#include "bagnold/continuum/hopper_flow.h"
#include "bagnold/continuum/parallel_environment.h"
#include "continuum_parameters.h"
#include "flow_summary.h"
#include "hdf5_file.h"
#include "output_folder.h"

namespace bagnold::app {

using cli::Pattern;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
using enum cli::ExitCode;

const char* hopper_usage =
    "usage: bagnold hopper FILE.prm [--set \"Section/Key=value\"]... [--output DIR]\n"
    "  steady mu(I) discharge of a silo or wedge hopper kept full (2D or 3D); writes the discharge rate to\n"
    "  DIR/summary.h5 and the fields to DIR/hopper.vtu and DIR/hopper.pvd (DIR defaults to the parameter\n"
    "  file's name without .prm)\n";

struct HopperRun {
  continuum::HopperSettings settings;
  std::optional<continuum::MuOfIRheology> rheology;
};

// Reads the declared entries, builds the rheology and checks what involves several entries; throws
// cli::ParameterError naming the parameter, its value and what is allowed.
HopperRun parse_hopper_parameters(const cli::ParameterHandler& prm) {
  HopperRun run;
  continuum::HopperSettings& s = run.settings;
  s.dimension = unsigned(prm.get_integer("Dimension"));
  s.grains = parse_grains(prm);
  s.solid_fraction = prm.get_double("Granular material/Solid fraction");
  s.width = prm.get_double("Hopper/Width");
  s.height = prm.get_double("Hopper/Height");
  s.orifice_width = prm.get_double("Hopper/Orifice width");
  s.half_angle = prm.get_double("Hopper/Hopper half-angle");
  s.top_pressure = prm.get_double("Hopper/Top pressure");
  s.gravity = prm.get_double("Hopper/Gravity");
  s.refinement = unsigned(prm.get_integer("Mesh/Refinement"));
  s.orifice_refinement = unsigned(prm.get_integer("Mesh/Orifice refinement"));
  s.adaptive_refinement_steps = unsigned(prm.get_integer("Mesh/Adaptive refinement steps"));
  s.adaptive_refinement_fraction = prm.get_double("Mesh/Adaptive refinement fraction");
  s.solver = parse_solver_settings(prm);
  if (s.orifice_width >= s.width) fail_parameter(prm, "Hopper/Orifice width", "must be below Hopper/Width");
  if (continuum::hopper_wedge_height(s) + 0.5 * s.orifice_width > s.height)
    fail_parameter(prm, "Hopper/Height",
                   "must exceed the wedge height (Width - Orifice width) / (2 tan(half-angle)) = " +
                       std::to_string(continuum::hopper_wedge_height(s)) + " m by at least half the orifice width");
  if (s.orifice_width < 2.0 * s.grains.diameter)
    fail_parameter(prm, "Hopper/Orifice width", "must be at least two particle diameters");

  const double pressure_scale = s.solid_fraction * s.grains.density * s.gravity * s.orifice_width;
  run.rheology.emplace(parse_rheology(prm, s.gravity, pressure_scale));
  // The wall's slip scale and pressure floor are the rheology's regularisation carried to the wall:
  // u_r = gamma_r d (one grain diameter per 1/gamma_r) and the same p_min.
  if (prm.get("Hopper/Wall friction") == "coulomb")
    s.wall_friction = continuum::CoulombWall{
        prm.get_double("Hopper/Wall friction coefficient"),
        prm.get_double("Rheology/Regularization strain rate") * std::sqrt(s.gravity * s.grains.diameter),
        prm.get_double("Rheology/Pressure floor") * pressure_scale};
  return run;
}

void write_summary(const std::string& path, const continuum::HopperResult& r, const HopperRun& run,
                   const std::string& parameters, const std::string& command_line, const std::string& start_time) {
  const continuum::HopperSettings& s = run.settings;
  const double bulk_density = s.solid_fraction * s.grains.density;
  const bool plane = s.dimension == 2;
  const std::string rate_unit = plane ? "kg/(m s)" : "kg/s";
  const std::string tmp = path + ".tmp";
  {
    Hdf5File f(tmp);
    f.write("/summary/discharge_rate", r.discharge_rate, rate_unit);
    f.attribute("/summary/discharge_rate", "description",
                plane ? "W = rho_b int_orifice u . n ds, per metre of depth (2D); rho_b = phi rho_s"
                      : "W = rho_b int_orifice u . n ds through the D x D orifice (3D); rho_b = phi rho_s");
    f.write("/summary/inflow_rate", r.inflow_rate, rate_unit);
    f.write("/summary/dimension", double(s.dimension), "1");
    // Beverloo: W = C rho_b sqrt(g) D^{dim - 1/2} for k = 0.
    f.write("/summary/discharge_coefficient",
            r.discharge_rate / (bulk_density * std::sqrt(s.gravity) * std::pow(s.orifice_width, s.dimension - 0.5)), "1");
    f.attribute("/summary/discharge_coefficient", "description",
                plane ? "W / (rho_b sqrt(g) D^{3/2}), Beverloo's C for k = 0 (2D)"
                      : "W / (rho_b sqrt(g) D^{5/2}), Beverloo's C for k = 0 (3D, square orifice)");
    f.write("/summary/orifice_width", s.orifice_width, "m");
    f.write("/summary/particle_diameter", s.grains.diameter, "m");
    f.write("/summary/bulk_density", bulk_density, "kg/m^3");
    f.write("/summary/gravity", s.gravity, "m/s^2");
    f.write("/summary/height", s.height, "m");
    f.write("/summary/velocity_asymmetry", r.velocity_asymmetry, "1");
    f.write("/orifice/x", r.orifice_x, "m");
    f.write("/orifice/velocity", r.orifice_velocity, "m/s");
    f.write("/orifice/pressure", r.orifice_pressure, "Pa");
    f.attribute("/orifice", "description", "downward velocity -u_y and pressure across the orifice (y = 0)");
    f.write("/axis/y", r.axis_y, "m");
    f.write("/axis/velocity", r.axis_velocity, "m/s");
    f.write("/axis/pressure", r.axis_pressure, "Pa");
    f.attribute("/axis", "description", "downward velocity -u_y and pressure on the axis x = 0, y above the orifice");
    write_solver_and_validity(f, r, run.settings.solver.linear_solver);
    write_provenance(f, parameters, command_line, run.rheology->description(), start_time);
    f.close();
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

void declare_hopper_parameters(cli::ParameterHandler& prm) {
  prm.declare_entry("Dimension", "2", Pattern::integer(2, 3),
                    "2: a plane silo (x across, y up; W per metre of depth); 3: a silo of square cross-section "
                    "Width x Width with a square orifice (W in kg/s).");

  // The standard curve is ill-posed at the low I of the dead zones, and Newton's method then stalls on fine
  // meshes; the Barker-Gray curve is well-posed there and Newton converges (studies/continuum_hopper).
  declare_material_parameters(prm, "the pressure phi rho_s g D of a column one orifice width high",
                              "barker-gray-2017");

  prm.enter_subsection("Hopper");
  prm.declare_entry("Width", "0.1", Pattern::real(0, inf, true), "Width of the vertical section of the silo.", "m");
  prm.declare_entry("Height", "0.2", Pattern::real(0, inf, true),
                    "Height of the top (where the silo is kept full) above the orifice.", "m");
  prm.declare_entry("Orifice width", "0.02", Pattern::real(0, inf, true),
                    "Width D of the orifice, centred in the bottom.", "m");
  prm.declare_entry("Hopper half-angle", "90", Pattern::real(0, 90, true, false),
                    "Angle between a hopper wall and the vertical. 90: a flat-bottomed silo; below 90: a wedge hopper "
                    "whose walls run from the orifice edges up to the vertical walls.", "degrees");
  prm.declare_entry("Wall friction", "no-slip", Pattern::selection({"no-slip", "coulomb"}),
                    "The wall law of the walls and the bottom. no-slip: the material sticks to them, as at walls "
                    "roughened with glued grains; the material shears next to the wall instead of sliding along "
                    "it, so the wall acts with the internal friction mu(I). coulomb: no flow through the wall, and "
                    "a tangential traction mu_w p opposing the slip (Wall friction coefficient), regularised below "
                    "the slip speed Rheology/Regularization strain rate times d (a Navier slip wall there).");
  prm.declare_entry("Wall friction coefficient", "0.3", Pattern::real(0, inf),
                    "mu_w of Wall friction = coulomb: the ratio of the tangential to the normal traction of a "
                    "sliding wall (0: free slip). Where the material's friction mu(I) at the wall exceeds it, the "
                    "material slides.");
  prm.declare_entry("Top pressure", "0", Pattern::real(0, inf),
                    "Overburden p_top of the traction -p_top n at the top (0: a level free surface kept in place).",
                    "Pa");
  prm.declare_entry("Gravity", "9.81", Pattern::real(0, inf, true), "Gravitational acceleration g.", "m/s^2");
  prm.leave_subsection();

  prm.enter_subsection("Mesh");
  prm.declare_entry("Refinement", "2", Pattern::integer(0, 8),
                    "Global refinements of the coarse mesh of cells D/2 wide: 2^(Refinement+1) cells across the "
                    "orifice.");
  prm.declare_entry("Orifice refinement", "3", Pattern::integer(0, 12),
                    "Further refinements around each orifice corner, where the stress is singular (each level "
                    "halves the cells within 1.5 cell diameters of the corner).");
  prm.declare_entry("Adaptive refinement steps", "0", Pattern::integer(0, 10),
                    "Solve-estimate-refine cycles after the first solve: Kelly's indicator (the jumps of the velocity "
                    "gradient, i.e. of the strain rate, across the faces) marks where the strain rate varies "
                    "sharply (the orifice rim, the edges of the dead zones, the walls); the cells with the "
                    "largest indicators are refined and the flow is solved again. 0: no adaptation.");
  prm.declare_entry("Adaptive refinement fraction", "0.3", Pattern::real(0, 1, true),
                    "Fraction of the cells refined in each adaptive step (those with the largest indicators).");
  prm.leave_subsection();

  // Picard iterations gain little below a relative residual of about 0.3 here, Newton converges from there.
  declare_solver_parameters(prm, "0.3");
}

int print_hopper_parameters() {
  cli::ParameterHandler prm;
  declare_hopper_parameters(prm);
  std::cout << prm.print_declarations();
  return ok;
}

int hopper_command(const std::vector<std::string>& args, const std::string& command_line) {
  cli::CommandArguments a;
  try {
    a = cli::parse_command_arguments("hopper", args);
  } catch (const cli::UsageError& e) {
    std::cerr << "bagnold: " << e.what() << "\n" << hopper_usage;
    return bad_input;
  }
  if (a.help) {
    std::cout << hopper_usage;
    return ok;
  }

  // The hopper runs on a serial Triangulation (every process would solve the whole problem and write the
  // same files), so it takes one process; the chute is the distributed scene. Trilinos needs MPI anyway.
  const continuum::ParallelEnvironment mpi;
  if (continuum::ParallelEnvironment::size() > 1) {
    if (continuum::ParallelEnvironment::rank() == 0)
      std::cerr << "bagnold hopper: runs on one process (serial mesh); start it without mpirun, or with -np 1\n";
    return bad_input;
  }

  // Everything is validated before anything is written.
  const std::string start_time = cli::now_iso();
  cli::ParameterHandler prm;
  declare_hopper_parameters(prm);
  prm.parse_file(a.prm_file);
  for (const std::string& o : a.overrides) prm.set_override(o);
  HopperRun run = parse_hopper_parameters(prm);
  const std::filesystem::path output = a.output.empty() ? std::filesystem::path(a.prm_file).stem() : std::filesystem::path(a.output);

  // An unwritable output folder fails now, not after the run; a folder this run created is removed again if
  // the run fails, so that a failure leaves nothing behind.
  std::error_code ec;
  const bool existed = std::filesystem::exists(output, ec);
  prepare_output_folder(output);
  const std::string summary = (output / "summary.h5").string();
  run.settings.output_directory = output.string();

  const continuum::HopperSettings& s = run.settings;
  std::fprintf(stderr,
               "bagnold hopper: width %g m, height %g m, orifice %g m (%.3g grains), half-angle %g deg, walls %s; %s\n",
               s.width, s.height, s.orifice_width, s.orifice_width / s.grains.diameter, s.half_angle,
               s.wall_friction ? ("mu_w = " + std::to_string(s.wall_friction->friction_coefficient)).c_str() : "no-slip",
               run.rheology->description().c_str());
  continuum::HopperResult result;
  try {
    result = continuum::run_hopper(s, *run.rheology);
  } catch (const continuum::NonlinearSolverFailure& e) {
    std::cerr << "bagnold hopper: " << e.what()
              << "\nbagnold hopper: nothing written; try more iterations (Nonlinear solver/Max iterations), a larger "
                 "Rheology/Regularization strain rate or Rheology/Pressure floor, or a coarser mesh "
                 "(Mesh/Refinement, Mesh/Orifice refinement) first\n";
    if (!existed) std::filesystem::remove(output, ec);  // only if empty
    return numerical_failure;
  }
  warn_about_states("bagnold hopper", result);
  write_summary(summary, result, run, prm.print_parameters(), command_line, start_time);

  std::printf("discharge rate            %.6g %s (inflow at the top %.6g, relative difference %.1e)\n",
              result.discharge_rate, s.dimension == 2 ? "kg/(m s)" : "kg/s", result.inflow_rate,
              std::abs(result.inflow_rate / result.discharge_rate - 1.0));
  std::printf("solver                    %u Picard + %u Newton iterations, relative residual %.2e, %zu dofs, %.2f s\n",
              result.solver.picard_iterations, result.solver.newton_iterations, result.solver.relative_residual(),
              result.dofs, result.solve_seconds);
  std::printf("results                   %s, %s\n", summary.c_str(), result.output_files.front().c_str());
  return ok;
}

}  // namespace bagnold::app
