// The chute scene on the nonlinear Stokes solver; see chute_flow.h and, for the exact solution,
// bagnold_profile.h.
#include "bagnold/continuum/chute_flow.h"

#include <deal.II/base/function.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/numerics/vector_tools_integrate_difference.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "bagnold/continuum/flow_output.h"
#include "chute_problem.h"

namespace bagnold::continuum {

using namespace dealii;

namespace {

// The exact (u, p) of the Bagnold profile as a deal.II function with the solver's dim + 1 components; the
// last coordinate is the height above the base.
template <int dim>
class BagnoldSolution : public Function<dim> {
 public:
  explicit BagnoldSolution(const BagnoldProfile& profile) : Function<dim>(dim + 1), profile_(profile) {}
  double value(const Point<dim>& x, const unsigned int component) const override {
    if (component == 0) return profile_.velocity(x[dim - 1]);
    if (component == dim) return profile_.pressure(x[dim - 1]);
    return 0.0;
  }

 private:
  BagnoldProfile profile_;
};

// Rest (u = 0) under the lithostatic pressure of the profile: the initial state of the start-up.
template <int dim>
class LithostaticRest : public Function<dim> {
 public:
  explicit LithostaticRest(const BagnoldProfile& profile) : Function<dim>(dim + 1), profile_(profile) {}
  double value(const Point<dim>& x, const unsigned int component) const override {
    return component == dim ? profile_.pressure(x[dim - 1]) : 0.0;
  }

 private:
  BagnoldProfile profile_;
};

template <int dim>
ChuteResult solve_chute(const ChuteSettings& settings, const MuOfIRheology& rheology, const SolverProgress& progress) {
  ChuteProblem<dim> problem(settings, rheology);
  const parallel::distributed::Triangulation<dim>& triangulation = problem.triangulation;
  const double h = settings.depth;
  const double bulk_density = problem.bulk_density;
  const unsigned int depth_cells = problem.depth_cells;
  ChuteResult result;
  result.exact = problem.exact;
  result.cell_size = problem.cell_size;

  // @sect4{Solve}
  // Steady: one nonlinear solve. Start-up: backward-Euler steps from rest under the lithostatic pressure,
  // each a nonlinear solve from the previous state, recording the surface velocity.
  NonlinearStokesSolver<dim> solver(triangulation, rheology, problem.gravity, problem.boundary_conditions,
                                    problem.initial_viscosity);
  const Point<dim>& surface_point = problem.surface_point;
  const auto start = std::chrono::steady_clock::now();
  if (settings.startup.end_time > 0.0) {
    solver.set_initial_state(LithostaticRest<dim>(result.exact));
    const unsigned int steps =
        static_cast<unsigned int>(std::ceil(settings.startup.end_time / settings.startup.time_step - 1e-9));
    for (unsigned int step = 1; step <= steps; ++step) {
      solver.start_time_step(bulk_density, settings.startup.time_step);
      const NonlinearSolverStatistics s = solver.solve(settings.solver, progress.iteration);
      result.solver.picard_iterations += s.picard_iterations;
      result.solver.newton_iterations += s.newton_iterations;
      result.solver.line_search_halvings += s.line_search_halvings;
      result.solver.rejected_newton_steps += s.rejected_newton_steps;
      result.solver.linear_iterations += s.linear_iterations;
      result.solver.linear_iteration_history.insert(result.solver.linear_iteration_history.end(),
                                                    s.linear_iteration_history.begin(), s.linear_iteration_history.end());
      result.solver.reference_residual = s.reference_residual;
      result.solver.residual_history = s.residual_history;
      result.solver.converged = s.converged;
      result.times.push_back(step * settings.startup.time_step);
      result.surface_velocity_history.push_back(slope_velocity_at(solver, {surface_point}).front());
      if (progress.time_step)
        progress.time_step({step, steps, result.times.back(), steps * settings.startup.time_step,
                            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
    }
  } else {
    result.solver = solver.solve(settings.solver, progress.iteration);
  }
  result.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.cells = triangulation.n_global_active_cells();
  result.dofs = solver.dof_handler().n_dofs();

  // @sect4{Comparison with the Bagnold profile}
  // The profile is sampled on the vertical line through the middle of the period, at the heights of the Q2
  // nodes; the L2 errors are integrated over the whole domain with a higher-order Gauss rule.
  std::vector<Point<dim>> samples(2 * depth_cells + 1, surface_point);
  for (unsigned int k = 0; k <= 2 * depth_cells; ++k) {
    samples[k][dim - 1] = h * k / (2.0 * depth_cells);
    result.z.push_back(samples[k][dim - 1]);
    result.exact_velocity.push_back(result.exact.velocity(samples[k][dim - 1]));
  }
  result.velocity = slope_velocity_at(solver, samples);
  result.surface_velocity = result.velocity.back();

  const BagnoldSolution<dim> exact(result.exact);
  const QGauss<dim> error_quadrature(5);
  const auto relative_l2_error = [&](const ComponentSelectFunction<dim>& mask) {
    Vector<float> per_cell(triangulation.n_active_cells());
    VectorTools::integrate_difference(solver.dof_handler(), solver.solution(), exact, per_cell, error_quadrature,
                                      VectorTools::L2_norm, &mask);
    const double error = VectorTools::compute_global_error(triangulation, per_cell, VectorTools::L2_norm);
    TrilinosWrappers::MPI::BlockVector zero(solver.solution());
    zero = 0;
    VectorTools::integrate_difference(solver.dof_handler(), zero, exact, per_cell, error_quadrature,
                                      VectorTools::L2_norm, &mask);
    return error / VectorTools::compute_global_error(triangulation, per_cell, VectorTools::L2_norm);
  };
  result.relative_velocity_l2_error = relative_l2_error(ComponentSelectFunction<dim>(std::make_pair(0u, dim), dim + 1));
  result.relative_pressure_l2_error = relative_l2_error(ComponentSelectFunction<dim>(dim, dim + 1));

  const RheologyFields fields = solver.rheology_fields();
  result.quadrature_points = fields.points;
  result.points_outside_validity = fields.points_outside_validity;
  result.points_ill_posed = fields.points_ill_posed;
  result.min_inertial_number = fields.min_inertial_number;
  result.max_inertial_number = fields.max_inertial_number;

  // @sect4{Output}
  // VTU with the velocity and pressure (degree-2 patches), the rheology fields and the owning process as
  // cell data, and a PVD index for ParaView (flow_output.h, through vtu_output.h over the mesh's
  // communicator). Only a converged solution gets here.
  if (!settings.output_directory.empty())
    result.output_files = write_flow_files(solver, fields, settings.output_directory, "chute");
  return result;
}

}  // namespace

BagnoldProfile bagnold_profile(const ChuteSettings& settings, const MuOfIRheology& rheology) {
  BagnoldProfile profile;
  profile.inclination = settings.inclination * std::numbers::pi / 180.0;
  profile.inertial_number = rheology.inertial_number_at_friction(std::tan(profile.inclination));
  profile.depth = settings.depth;
  profile.gravity = settings.gravity;
  profile.solid_fraction = settings.solid_fraction;
  profile.diameter = settings.grains.diameter;
  profile.grain_density = settings.grains.density;
  return profile;
}

ChuteResult run_chute(const ChuteSettings& settings, const MuOfIRheology& rheology, const SolverProgress& progress) {
  if (settings.dimension == 2) return solve_chute<2>(settings, rheology, progress);
  if (settings.dimension == 3) return solve_chute<3>(settings, rheology, progress);
  throw std::invalid_argument("the chute is solved in 2 or 3 dimensions, not " + std::to_string(settings.dimension));
}

}  // namespace bagnold::continuum
