/**
 * @file
 * @brief Incompressible Stokes flow (steady, or backward-Euler steps) of a fluid whose viscosity depends on
 *        strain rate and pressure, eta(gamma_dot, p) from a Rheology: Taylor-Hood Q2-Q1, Picard iterations
 *        then Newton's method.
 *
 * The scenes (chute, later hopper) build a mesh, say which boundaries are walls, periodic or loaded, and
 * give the body force; this class does the rest. It follows the structure of deal.II's step-22 (Stokes with
 * Q2-Q1) and step-57 (Newton with line search and two constraint sets), with the Newton linearisation of
 * a strain-rate and pressure dependent viscosity as in ASPECT's Newton Stokes assembler.
 *
 * Parallel: the triangulation may be a parallel::distributed::Triangulation (p4est), as in step-40/55.
 * Each process then assembles its locally owned cells into distributed Trilinos matrices and vectors; the
 * residual norms are global, so every process takes the same nonlinear steps and the result does not depend
 * on the number of processes beyond the linear solver tolerance. A serial Triangulation works as well (every
 * cell owned, MPI_COMM_SELF). The Trilinos objects need MPI: a program that has not started it (a
 * ParallelEnvironment) gets it started for its lifetime by the first solver it constructs.
 */
#pragma once

#include <deal.II/base/function.h>
#include <deal.II/base/tensor_function.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_block_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/vector.h>

#include <functional>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "bagnold/continuum/coulomb_wall.h"
#include "bagnold/continuum/nonlinear_solver_control.h"
#include "bagnold/continuum/rheology.h"
#include "bagnold/continuum/solver_progress.h"

namespace bagnold::continuum {

/// Boundary conditions. Boundaries named nowhere are traction free (the natural condition sigma n = 0).
template <int dim>
struct StokesBoundaryConditions {
  /// Prescribed velocity on these boundaries; the function has dim + 1 components (the last one unused).
  std::map<dealii::types::boundary_id, const dealii::Function<dim>*> velocity;
  /// Prescribed traction sigma n (Pa) on these boundaries.
  std::map<dealii::types::boundary_id, const dealii::TensorFunction<1, dim>*> traction;
  /// Coulomb friction walls (coulomb_wall.h): no normal flow, and a tangential traction opposing the slip.
  std::map<dealii::types::boundary_id, CoulombWall> friction;
  /// Pairs of boundaries identified by periodicity, and the coordinate direction that maps one onto the other.
  struct PeriodicPair {
    dealii::types::boundary_id first;
    dealii::types::boundary_id second;
    unsigned int direction;
  };
  std::vector<PeriodicPair> periodic;
  /// Numerical viscosity at these boundaries: the cells with a face on one get eta + c h^{3/2} in place of
  /// eta, h the cell's size (its diameter / sqrt(dim)), c the map's value in Pa s m^{-3/2}. For an artificial
  /// boundary where mu(I) p / gamma_dot vanishes with the pressure next to a no-slip wall (the kept-full
  /// silo's top): it bounds the cell Peclet number rho |u| h / (2 eta) there by rho |u| / (2 c h^{1/2}) and
  /// vanishes as h^{3/2} under refinement. It does not depend on the state, so the Jacobian stays exact.
  std::map<dealii::types::boundary_id, double> cell_viscosity;
};

/// Rheology fields cell by cell (averages over the quadrature points; entries of cells this process does not
/// own are zero), for output, and counts of the quadrature points outside the closure's validity range or in
/// the ill-posed regime (summed over all processes, as are the extremes of I).
struct RheologyFields {
  dealii::Vector<double> strain_rate, inertial_number, friction;
  /// The viscosity the solver uses: the rheology's eta plus, in the cells at the boundaries of
  /// StokesBoundaryConditions::cell_viscosity, the numerical viscosity c h^{3/2} (Pa s).
  dealii::Vector<double> viscosity;
  /// Of that the numerical part c h^{3/2} alone (zero in the other cells): viscosity less it is the rheology's.
  dealii::Vector<double> numerical_viscosity;
  dealii::Vector<double> outside_validity;  ///< 1 where any quadrature point of the cell is outside the range
  dealii::Vector<double> ill_posed;         ///< 1 where any quadrature point of the cell is ill-posed
  std::size_t points = 0, points_outside_validity = 0, points_ill_posed = 0;
  double min_inertial_number = 0.0, max_inertial_number = 0.0;
};

template <int dim>
class NonlinearStokesSolver {
 public:
  /// The triangulation, rheology and boundary functions must outlive the solver. `body_force` is the force
  /// per volume (rho g for gravity; N/m^3). `initial_viscosity` (Pa s) is the constant viscosity of the
  /// Newtonian Stokes flow that starts the iteration: any value of the right order of magnitude will do.
  NonlinearStokesSolver(const dealii::Triangulation<dim>& triangulation, const Rheology& rheology,
                        const dealii::TensorFunction<1, dim>& body_force,
                        const StokesBoundaryConditions<dim>& boundary_conditions, double initial_viscosity);

  /// Solves, starting from the current state if there is one (set_initial_state or an earlier solve), else from
  /// the Newtonian flow with `initial_viscosity`; with settings.continuation_factor > 1 through a sequence of
  /// solves with a strengthened regularisation first (regularization_continuation.h). Throws
  /// NonlinearSolverFailure if an iteration does not converge. `on_iteration`, if given, is called after each
  /// iteration (solver_progress.h).
  NonlinearSolverStatistics solve(const NonlinearSolverSettings& settings,
                                  const std::function<void(const NonlinearIterationReport&)>& on_iteration = {});

  /// Sets the state (dim velocity components and the pressure) by interpolation, e.g. rest under a lithostatic
  /// pressure as the start of a transient.
  void set_initial_state(const dealii::Function<dim>& state);
  /// Sets the state to the interpolant of another solver's state on another mesh of the same domain (a
  /// coarser or an unrefined one, partitioned in any way): Newton's method on a fine mesh then starts from the
  /// converged state of a coarse one (grid sequencing). A collective call.
  void set_initial_state(const NonlinearStokesSolver<dim>& other);
  /// Adds the interpolant of `increment` (dim + 1 components) to the current state, keeping the boundary
  /// values: a perturbation of a solved state, e.g. to watch it grow or decay over time steps.
  void add_to_state(const dealii::Function<dim>& increment);
  /// Makes the next solve one backward-Euler step of length `time_step` from the current state: the momentum
  /// equation gains rho (u - u_old) / dt. The convective term is included only after set_convection.
  void start_time_step(double density, double time_step);
  /// Includes the convective inertia rho (u . grad) u in the momentum equation (steady Navier-Stokes), for
  /// flows that accelerate along streamlines, such as the free fall above a hopper orifice; 0 (the default)
  /// leaves it out (Stokes flow, exact for the uniform chute).
  void set_convection(double density) { convection_density_ = density; }

  const dealii::DoFHandler<dim>& dof_handler() const { return dof_handler_; }
  const dealii::FESystem<dim>& finite_element() const { return fe_; }
  /// Velocity (block 0) and pressure (block 1), with the ghost entries of the locally relevant degrees of
  /// freedom, so that it can be evaluated on every locally owned cell (integrate_difference, DataOut).
  const dealii::TrilinosWrappers::MPI::BlockVector& solution() const { return solution_; }
  RheologyFields rheology_fields() const;

 private:
  /// Which viscosity the assembly uses: the constant initial one (the Newtonian start), the rheology's
  /// frozen at the current state (Picard), or the rheology with its derivatives (Newton).
  enum class Linearization { newtonian_start, picard, newton };

  void setup_dofs();
  /// The sparsity patterns and matrices of the linear solver in settings_ (the direct one factorises the whole
  /// system as one matrix; the iterative one works on its blocks).
  void setup_matrices();
  /// Fills the residual R(state) of the weak form (constrained entries zero) and, unless only the residual is
  /// wanted, the matrix of the given linearisation. `state` is a fully distributed vector.
  void assemble(const dealii::TrilinosWrappers::MPI::BlockVector& state, Linearization linearization, bool with_matrix);
  double residual_norm(const dealii::TrilinosWrappers::MPI::BlockVector& state);
  /// The numerical viscosity c h^{3/2} of a cell (StokesBoundaryConditions::cell_viscosity): the largest c of
  /// the boundaries its faces lie on; 0 for a cell on none. What the assembly adds and the output writes.
  double numerical_viscosity(const typename dealii::DoFHandler<dim>::active_cell_iterator& cell) const;
  /// Solves matrix * update = -residual; returns the number of Krylov iterations (0 for the direct solver).
  unsigned int solve_linear_system(dealii::TrilinosWrappers::MPI::BlockVector& update);
  void solve_directly(dealii::TrilinosWrappers::MPI::BlockVector& update);
  unsigned int solve_iteratively(dealii::TrilinosWrappers::MPI::BlockVector& update);

  const dealii::Triangulation<dim>& triangulation_;
  const Rheology& law_;
  const Rheology* rheology_;  // the law, or during a continuation the law with a strengthened regularisation
  const dealii::TensorFunction<1, dim>& body_force_;
  const StokesBoundaryConditions<dim>& boundary_conditions_;
  const double initial_viscosity_;
  const MPI_Comm communicator_;
  NonlinearSolverSettings settings_;
  double linear_tolerance_ = 0.0;    // reduction asked of the next iterative linear solve (the forcing term)
  bool has_state_ = false;
  double load_norm_ = 0.0;           // residual norm of the steady problem at rest: the reference residual
  double inertia_coefficient_ = 0.0;  // rho / dt of the current time step; 0 for a steady solve
  double convection_density_ = 0.0;   // rho of the convective term rho (u . grad) u; 0: Stokes

  const dealii::FESystem<dim> fe_;
  dealii::DoFHandler<dim> dof_handler_;
  // The degrees of freedom this process owns, and those it owns or touches (ghosts), whole and per block.
  dealii::IndexSet owned_dofs_, relevant_dofs_;
  std::vector<dealii::IndexSet> owned_partitioning_, relevant_partitioning_;
  dealii::AffineConstraints<double> nonzero_constraints_;  // boundary values and periodicity (the state)
  dealii::AffineConstraints<double> zero_constraints_;     // the same with homogeneous values (updates)
  dealii::AffineConstraints<double> velocity_constraints_;  // those of zero_constraints_ on velocities only
  // the linear solver (and Schur complement approximation) the matrices are set up for
  std::optional<std::pair<LinearSolver, SchurComplementApproximation>> matrices_for_;
  dealii::TrilinosWrappers::SparseMatrix monolithic_matrix_;
  dealii::TrilinosWrappers::BlockSparseMatrix system_matrix_;
  // For the iterative solver: the 1/eta-weighted pressure mass matrix in block (1,1), and the constant modes
  // (rigid translations) of the velocity block for the AMG. For the weighted BFBT also the discrete gradient
  // B^T in block (0,1) (velocity constraints only, see setup_matrices), the sqrt(eta)-weighted lumped velocity
  // mass matrix as a vector, and the Poisson-like B C^{-1} B^T formed from them.
  dealii::TrilinosWrappers::BlockSparseMatrix preconditioner_matrix_;
  dealii::TrilinosWrappers::MPI::BlockVector lumped_weighted_mass_;
  dealii::TrilinosWrappers::SparseMatrix bfbt_poisson_matrix_;
  std::vector<std::vector<bool>> velocity_constant_modes_;
  dealii::TrilinosWrappers::MPI::BlockVector state_;          // the current state, fully distributed
  dealii::TrilinosWrappers::MPI::BlockVector solution_;       // the same with ghost entries
  dealii::TrilinosWrappers::MPI::BlockVector residual_;
  dealii::TrilinosWrappers::MPI::BlockVector evaluation_point_;  // ghosted copy of what is being assembled
  dealii::TrilinosWrappers::MPI::BlockVector old_solution_;   // ghosted: the state at the start of the time step
};

}  // namespace bagnold::continuum
