#pragma once
// The parameters every continuum scene shares (chute, hopper): the granular material, the rheology and its
// regularisation, the nonlinear and linear solvers. Declared here with defaults, units, ranges and
// documentation, and translated into the solver's plain structures; the scenes add their own sections.
#include <string>

#include "bagnold/cli/parameter_handler.h"
#include "bagnold/continuum/nonlinear_solver_control.h"
#include "bagnold/continuum/rheology.h"

namespace bagnold::app {

/// Throws cli::ParameterError: Parameter "KEY" = "VALUE" WHY.
[[noreturn]] void fail_parameter(const cli::ParameterHandler& prm, const std::string& key, const std::string& why);

/// Sections Rheology and Granular material. `pressure_scale` names the scene's pressure unit of
/// Rheology/Pressure floor (e.g. "the basal lithostatic scale phi rho_s g h"); `partial_regularization` and
/// `pressure_floor` are the defaults of Rheology/Partial regularization and Rheology/Pressure floor.
void declare_material_parameters(cli::ParameterHandler& prm, const std::string& pressure_scale,
                                 const std::string& partial_regularization = "none",
                                 const std::string& pressure_floor = "1e-4");
/// Sections Nonlinear solver and Linear solver, with these defaults of Nonlinear solver/Newton switch tolerance,
/// Nonlinear solver/Regularization continuation and Linear solver/Schur complement.
void declare_solver_parameters(cli::ParameterHandler& prm, const std::string& newton_switch_tolerance = "1e-2",
                               const std::string& continuation_factor = "1",
                               const std::string& schur_complement = "mass-matrix");

continuum::GrainProperties parse_grains(const cli::ParameterHandler& prm);
continuum::NonlinearSolverSettings parse_solver_settings(const cli::ParameterHandler& prm);
/// The rheology of Rheology/Law: the Jop et al. form with the given mu_s, mu_2, I_0, or a closure.json.
/// Rheology/Regularization strain rate is in units of sqrt(g/d), Rheology/Pressure floor in units of
/// `pressure_scale` (Pa). Throws cli::ParameterError naming the parameter.
continuum::MuOfIRheology parse_rheology(const cli::ParameterHandler& prm, double gravity, double pressure_scale);

}  // namespace bagnold::app
