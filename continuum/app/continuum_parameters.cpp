#include "continuum_parameters.h"

#include <cmath>
#include <limits>
#include <optional>

#include "bagnold/fitting/closure_file.h"

namespace bagnold::app {

using cli::Pattern;

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
}  // namespace

void fail_parameter(const cli::ParameterHandler& prm, const std::string& key, const std::string& why) {
  throw cli::ParameterError("Parameter \"" + key + "\" = \"" + prm.get(key) + "\" " + why);
}

void declare_material_parameters(cli::ParameterHandler& prm, const std::string& pressure_scale,
                                 const std::string& partial_regularization, const std::string& pressure_floor) {
  prm.enter_subsection("Rheology");
  prm.declare_entry("Law", "jop2006", Pattern::selection({"jop2006", "closure"}),
                    "jop2006: mu(I) = mu_s + (mu_2 - mu_s) / (1 + I_0 / I) (Jop, Forterre & Pouliquen 2006) with "
                    "mu_s, mu_2 and I_0 below (defaults: their glass beads). closure: the same form with the values "
                    "and the validity range in I of a fitted closure.json (then mu_s, mu_2, I_0 must not be set).");
  prm.declare_entry("mu_s", "0.38186", Pattern::real(0, inf, true), "Static friction coefficient mu(0) = tan 20.9 deg.");
  prm.declare_entry("mu_2", "0.64347", Pattern::real(0, inf, true), "Limiting friction coefficient at large I = tan 32.76 deg.");
  prm.declare_entry("I_0", "0.279", Pattern::real(0, inf, true), "Inertial number of the cross-over between mu_s and mu_2.");
  prm.declare_entry("Closure file", "", Pattern::anything(), "closure.json written by the fitting module (Law = closure).");
  prm.declare_entry("Partial regularization", partial_regularization, Pattern::selection({"none", "barker-gray-2017"}),
                    "barker-gray-2017: below the lower edge I_N1 of the well-posed window, mu = sqrt(alpha / ln(A/I)), "
                    "and above it mu gains mu_infinity I^2 / (I_0 + I), which keeps the equations well-posed for "
                    "I up to about 15 (Barker & Gray 2017, JFM 828).");
  prm.declare_entry("alpha", "1.9", Pattern::real(0, 2, true, true),
                    "alpha of the Barker-Gray low-I branch; must be below 2 for well-posedness.");
  prm.declare_entry("mu_infinity", "0.05", Pattern::real(0, inf), "mu_infinity of the Barker-Gray high-I branch.");
  prm.declare_entry("Regularization strain rate", "1e-3", Pattern::real(0, inf, true),
                    "gamma_r of eta = mu p / sqrt(gamma_dot^2 + gamma_r^2) (Bercovier-Engelman), in units of "
                    "sqrt(g/d). Material at rest creeps at about this rate.");
  prm.declare_entry("Pressure floor", pressure_floor, Pattern::real(0, inf, true),
                    "p_min of the smooth floor p_+ = (p + sqrt(p^2 + p_min^2))/2 that keeps I finite at the free "
                    "surface, in units of " + pressure_scale + ".");
  prm.leave_subsection();

  prm.enter_subsection("Granular material");
  prm.declare_entry("Particle diameter", "0.53e-3", Pattern::real(0, inf, true), "Grain diameter d in I.", "m");
  prm.declare_entry("Particle density", "2450", Pattern::real(0, inf, true),
                    "Material density rho_s of a grain (not the bulk density).", "kg/m^3");
  prm.declare_entry("Solid fraction", "0.6", Pattern::real(0, 0.74048, true, false),
                    "Solid fraction phi of the flowing layer; the bulk density is phi rho_s.");
  prm.leave_subsection();
}

void declare_solver_parameters(cli::ParameterHandler& prm, const std::string& newton_switch_tolerance,
                               const std::string& continuation_factor, const std::string& schur_complement) {
  prm.enter_subsection("Nonlinear solver");
  prm.declare_entry("Max iterations", "100", Pattern::integer(1, 100000),
                    "Picard and Newton iterations together, in each solve of the Regularization continuation.");
  prm.declare_entry("Max Picard iterations", "50", Pattern::integer(0, 100000),
                    "Picard iterations before switching to Newton at the latest.");
  prm.declare_entry("Tolerance", "1e-9", Pattern::real(0, 1, true, true),
                    "Stop when the residual norm falls below this fraction of the load (the residual at rest).");
  prm.declare_entry("Newton switch tolerance", newton_switch_tolerance, Pattern::real(0, 1, true, false),
                    "Switch from Picard to Newton below this relative residual.");
  prm.declare_entry("SPD safety factor", "1", Pattern::real(0, 1, true, false),
                    "ASPECT's safety factor s: the strain-rate derivative of the viscosity in the Newton matrix is "
                    "scaled down where the tangent viscosity would fall below (1 - s) eta. 1 keeps the exact "
                    "Jacobian for an increasing mu(I) (its tangent eta nu is positive); ASPECT's 0.9 makes Newton "
                    "converge only linearly at low I.");
  prm.declare_entry("Max line search steps", "10", Pattern::integer(0, 60),
                    "Halvings of a Newton step before it is replaced by a Picard step, which gets as many; a step "
                    "is taken only if it reduces the residual.");
  prm.declare_entry("Regularization continuation", continuation_factor, Pattern::real(1, 1e8),
                    "Continuation in the regularisation: solve first with Rheology/Regularization strain rate and "
                    "Rheology/Pressure floor multiplied by this factor (a smaller viscosity contrast), then with the "
                    "factor divided by Continuation reduction, and so on until the requested regularisation, each "
                    "solve starting from the last state (intermediate solves to a relative residual of 1e-6). "
                    "1: off, a single solve.");
  prm.declare_entry("Continuation reduction", "10", Pattern::real(1, 1e8, true),
                    "Factor by which Regularization continuation falls from one solve to the next.");
  prm.leave_subsection();

  prm.enter_subsection("Linear solver");
  prm.declare_entry("Method", "direct", Pattern::selection({"direct", "iterative"}),
                    "direct: sparse LU of the whole system (MUMPS, distributed), for 2D and small 3D meshes. iterative: "
                    "FGMRES with one AMG V-cycle on the velocity block and the 1/eta-weighted pressure mass matrix "
                    "for the Schur complement (see Schur complement), for large meshes.");
  prm.declare_entry("Schur complement", schur_complement, Pattern::selection({"w-bfbt", "mass-matrix"}),
                    "iterative: the approximation of the Schur complement in the block preconditioner. w-bfbt: the "
                    "weighted BFBT of Rudi, Stadler & Ghattas (2017): two Poisson-like AMG solves with "
                    "B C^-1 B^T around B C^-1 A C^-1 B^T, C the sqrt(viscosity)-weighted lumped velocity mass "
                    "matrix; robust at large viscosity contrasts. mass-matrix: the 1/viscosity-weighted pressure "
                    "mass matrix (ASPECT, step-32), cheaper per iteration but lost at contrasts of about 1e6.");
  prm.declare_entry("Tolerance", "1e-8", Pattern::real(0, 1, true, true),
                    "iterative: reduction of the residual norm in each linear solve.");
  prm.declare_entry("Max iterations", "1000", Pattern::integer(1, 100000), "iterative: FGMRES iterations per solve.");
  prm.declare_entry("Forcing", "fixed", Pattern::selection({"fixed", "eisenstat-walker"}),
                    "iterative: how accurately a Newton step's linear system is solved. fixed: always to Tolerance; "
                    "eisenstat-walker: only as far as the nonlinear residual falls in that step (Eisenstat-Walker "
                    "choice 2, between 0.1 and Tolerance), which saves FGMRES iterations on the chute but stalls "
                    "Newton on the hopper.");
  prm.leave_subsection();
}

continuum::GrainProperties parse_grains(const cli::ParameterHandler& prm) {
  return {prm.get_double("Granular material/Particle diameter"), prm.get_double("Granular material/Particle density")};
}

continuum::NonlinearSolverSettings parse_solver_settings(const cli::ParameterHandler& prm) {
  continuum::NonlinearSolverSettings s;
  s.max_iterations = unsigned(prm.get_integer("Nonlinear solver/Max iterations"));
  s.max_picard_iterations = unsigned(prm.get_integer("Nonlinear solver/Max Picard iterations"));
  s.tolerance = prm.get_double("Nonlinear solver/Tolerance");
  s.newton_switch_tolerance = prm.get_double("Nonlinear solver/Newton switch tolerance");
  s.spd_safety_factor = prm.get_double("Nonlinear solver/SPD safety factor");
  s.max_line_search_steps = unsigned(prm.get_integer("Nonlinear solver/Max line search steps"));
  s.linear_solver = prm.get("Linear solver/Method") == "iterative" ? continuum::LinearSolver::iterative
                                                                   : continuum::LinearSolver::direct;
  s.linear_tolerance = prm.get_double("Linear solver/Tolerance");
  s.max_linear_iterations = unsigned(prm.get_integer("Linear solver/Max iterations"));
  s.eisenstat_walker = prm.get("Linear solver/Forcing") == "eisenstat-walker";
  s.schur_complement = prm.get("Linear solver/Schur complement") == "mass-matrix"
                           ? continuum::SchurComplementApproximation::pressure_mass_matrix
                           : continuum::SchurComplementApproximation::weighted_bfbt;
  s.continuation_factor = prm.get_double("Nonlinear solver/Regularization continuation");
  s.continuation_reduction = prm.get_double("Nonlinear solver/Continuation reduction");
  return s;
}

continuum::MuOfIRheology parse_rheology(const cli::ParameterHandler& prm, double gravity, double pressure_scale) {
  const continuum::GrainProperties grains = parse_grains(prm);
  const continuum::Regularization regularization{
      prm.get_double("Rheology/Regularization strain rate") * std::sqrt(gravity / grains.diameter),
      prm.get_double("Rheology/Pressure floor") * pressure_scale};
  std::optional<continuum::PartialRegularization> partial;
  if (prm.get("Rheology/Partial regularization") == "barker-gray-2017")
    partial = continuum::PartialRegularization{prm.get_double("Rheology/alpha"), prm.get_double("Rheology/mu_infinity")};

  try {
    if (prm.get("Rheology/Law") == "closure") {
      for (const char* key : {"Rheology/mu_s", "Rheology/mu_2", "Rheology/I_0"})
        if (prm.was_set(key)) fail_parameter(prm, key, "is set, but Rheology/Law = closure takes it from the closure file");
      if (prm.get("Rheology/Closure file").empty())
        fail_parameter(prm, "Rheology/Closure file", "must name a closure.json when Rheology/Law = closure");
      const fitting::Closure closure = fitting::read_closure(prm.get("Rheology/Closure file"));
      return continuum::rheology_from_closure(closure, grains, regularization, partial);
    }
    const fitting::MuOfIParameters<double> friction{prm.get_double("Rheology/mu_s"), prm.get_double("Rheology/mu_2"),
                                                    prm.get_double("Rheology/I_0")};
    if (friction.mu_2 <= friction.mu_s) fail_parameter(prm, "Rheology/mu_2", "must exceed Rheology/mu_s");
    return continuum::MuOfIRheology(friction, grains, regularization, partial, std::nullopt, "Jop et al. 2006 form");
  } catch (const fitting::ClosureFileError& e) {
    throw cli::ParameterError("Rheology/Closure file = \"" + prm.get("Rheology/Closure file") + "\": " + e.what());
  } catch (const std::invalid_argument& e) {
    const bool closure = prm.get("Rheology/Law") == "closure";
    throw cli::ParameterError(
        (closure ? "Rheology/Closure file = \"" + prm.get("Rheology/Closure file") + "\": " : std::string("Rheology: ")) +
        e.what());
  }
}

}  // namespace bagnold::app
