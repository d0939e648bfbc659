#include "hopper_parameters.h"

#include <cmath>
#include <limits>
#include <string>

#include "continuum_parameters.h"

namespace bagnold::app {

using cli::Pattern;

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
}  // namespace

void declare_hopper_parameters(cli::ParameterHandler& prm) {
  prm.declare_entry("Dimension", "2", Pattern::integer(2, 3),
                    "2: a plane silo (x across, y up; W per metre of depth); 3: a silo of square cross-section "
                    "Width x Width with a square orifice (W in kg/s).");

  // The standard curve is ill-posed at the low I of the dead zones, and Newton's method then stalls on fine
  // meshes; the Barker-Gray curve is well-posed there and Newton converges (studies/continuum_hopper).
  // Pressure floor 1e-3: at the top corners, where the level top at zero pressure meets a wall, the flow
  // tears and the pressure at a few quadrature points falls below zero. The floor p_+ turns from 0 to p over
  // a width p_min there (curvature 1/(2 p_min)), while Newton's pressure steps there are 10-1500 Pa, so the
  // residual is linear along a step only up to lengths ~ p_min / |dp|: with 1e-4 (0.03 Pa) the line search
  // cuts the steps below 2^-10 and Newton stalls at Refinement 2 (relative residual 4.6e-3). 1e-3 converges
  // there and changes W by 2.5e-6 against 1e-4 solved by continuation (studies/continuum_hopper/README.md,
  // "Pressure floor").
  declare_material_parameters(prm, "the pressure phi rho_s g D of a column one orifice width high",
                              "barker-gray-2017", "1e-3");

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
  prm.declare_entry("Top cell viscosity", "0.1", Pattern::real(0, inf),
                    "kappa of a numerical viscosity kappa rho_b h sqrt(g h) added to mu(I) p / gamma_dot in the cells "
                    "(of size h) along the top, where the level top at zero pressure meets the no-slip walls, the "
                    "flow tears from them and the viscosity vanishes with the pressure: it bounds the cell Peclet "
                    "number rho_b |u| h / (2 eta) there by |u| / (2 kappa sqrt(g h)), vanishes as h^{3/2} under "
                    "refinement, and changes W by about 1e-5 (Newton stalls at Refinement 3 without it; 0: none).");
  prm.declare_entry("Grid sequencing", "false", Pattern::boolean(),
                    "Solve first on the mesh with one global refinement less (recursively down to Refinement 0) and "
                    "start Newton's method on each finer mesh, and each adaptive step, from the interpolated state; "
                    "false: every mesh starts from the Newtonian flow. The converged state does not depend on it.");
  prm.leave_subsection();

  // Picard iterations gain little below a relative residual of about 0.3 here, Newton converges from there.
  // The iterative solver needs the weighted BFBT here: the pressure mass matrix fails in the first Picard solve
  // of hopper.prm's silo at every regularisation tried (studies/continuum_hopper/README.md, "Iterative solver").
  declare_solver_parameters(prm, "0.3", "1", "w-bfbt");
}

HopperRun parse_hopper_flow_parameters(const cli::ParameterHandler& prm) {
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
  s.grid_sequencing = prm.get_bool("Mesh/Grid sequencing");
  s.top_cell_viscosity = prm.get_double("Mesh/Top cell viscosity");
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

}  // namespace bagnold::app
