// Steady Stokes flow with a viscosity eta(gamma_dot, p): assembly of the residual and of its Picard and Newton
// linearisations over the locally owned cells, the direct and iterative distributed linear solves, and the
// nonlinear iteration. See nonlinear_stokes.h.
#include "bagnold/continuum/nonlinear_stokes.h"

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/lac/block_sparsity_pattern.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/solver_gmres.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_solver.h>
#include <deal.II/numerics/vector_tools_boundary.h>
#include <deal.II/numerics/vector_tools_constraints.h>
#include <deal.II/numerics/vector_tools_interpolate.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "bagnold/continuum/parallel_environment.h"
#include "bagnold/continuum/regularization_continuation.h"
#include "schur_complement_approximation.h"
#include "velocity_block_preconditioner.h"

namespace bagnold::continuum {

using namespace dealii;

std::string NonlinearSolverStatistics::history_text() const {
  std::ostringstream s;
  s.precision(3);
  for (std::size_t k = 0; k < residual_history.size(); ++k) s << (k ? ", " : "") << k << ": " << residual_history[k];
  return s.str();
}

template <int dim>
NonlinearStokesSolver<dim>::NonlinearStokesSolver(const Triangulation<dim>& triangulation, const Rheology& rheology,
                                                  const TensorFunction<1, dim>& body_force,
                                                  const StokesBoundaryConditions<dim>& boundary_conditions,
                                                  double initial_viscosity)
    : triangulation_(triangulation),
      law_(rheology),
      rheology_(&rheology),
      body_force_(body_force),
      boundary_conditions_(boundary_conditions),
      initial_viscosity_(initial_viscosity),
      communicator_(triangulation.get_communicator()),
      fe_(FE_Q<dim>(2), dim, FE_Q<dim>(1), 1),
      dof_handler_(triangulation) {
  // Trilinos needs MPI; started here (once, for the rest of the program) if the program has not done it.
  if (!ParallelEnvironment::active()) static const ParallelEnvironment started_for_trilinos;
}

// @sect3{Degrees of freedom and constraints}
//
// As in step-22, the degrees of freedom are renumbered so that the velocities come first and the pressure
// second, giving a 2x2 block system; in parallel (step-55) each block is split among the processes, and each
// process also keeps the ghost entries its cells touch. Two constraint sets follow step-57: the state
// satisfies the prescribed boundary velocities (`nonzero_constraints_`), Newton and Picard updates the
// homogeneous version (`zero_constraints_`). Periodic boundaries identify velocity and pressure alike,
// because in the scenes we solve (a chute uniform along the slope) nothing drives a pressure jump across the
// period. (A distributed triangulation must have been told about the periodicity, add_periodicity, before
// it was refined.)
template <int dim>
void NonlinearStokesSolver<dim>::setup_dofs() {
  dof_handler_.distribute_dofs(fe_);
  DoFRenumbering::Cuthill_McKee(dof_handler_);
  std::vector<unsigned int> block_component(dim + 1, 0);
  block_component[dim] = 1;
  DoFRenumbering::component_wise(dof_handler_, block_component);
  const std::vector<types::global_dof_index> dofs_per_block =
      DoFTools::count_dofs_per_fe_block(dof_handler_, block_component);
  const types::global_dof_index n_u = dofs_per_block[0], n_p = dofs_per_block[1];
  owned_dofs_ = dof_handler_.locally_owned_dofs();
  relevant_dofs_ = DoFTools::extract_locally_relevant_dofs(dof_handler_);
  owned_partitioning_ = {owned_dofs_.get_view(0, n_u), owned_dofs_.get_view(n_u, n_u + n_p)};
  relevant_partitioning_ = {relevant_dofs_.get_view(0, n_u), relevant_dofs_.get_view(n_u, n_u + n_p)};

  const FEValuesExtractors::Vector velocities(0);
  const ComponentMask velocity_mask = fe_.component_mask(velocities);
  const Functions::ZeroFunction<dim> zero(dim + 1);
  for (AffineConstraints<double>* constraints : {&nonzero_constraints_, &zero_constraints_}) {
    constraints->clear();
    constraints->reinit(relevant_dofs_);
    DoFTools::make_hanging_node_constraints(dof_handler_, *constraints);
    for (const auto& [boundary, velocity] : boundary_conditions_.velocity)
      VectorTools::interpolate_boundary_values(dof_handler_, boundary,
                                               constraints == &nonzero_constraints_ ? *velocity : zero, *constraints,
                                               velocity_mask);
    // Friction walls: u . n = 0, a linear constraint among the velocity components of each boundary node
    // (step-31's no-normal-flux constraints; where two walls meet at a corner both components vanish).
    if (!boundary_conditions_.friction.empty()) {
      std::set<types::boundary_id> friction_walls;
      for (const auto& [boundary, wall] : boundary_conditions_.friction) friction_walls.insert(boundary);
      VectorTools::compute_no_normal_flux_constraints(dof_handler_, 0, friction_walls, *constraints);
    }
    for (const auto& pair : boundary_conditions_.periodic)
      DoFTools::make_periodicity_constraints(dof_handler_, pair.first, pair.second, pair.direction, *constraints);
    constraints->close();
  }
  velocity_constraints_.clear();
  velocity_constraints_.reinit(relevant_dofs_);
  IndexSet velocity_dofs(dof_handler_.n_dofs());
  velocity_dofs.add_range(0, n_u);
  velocity_constraints_.add_selected_constraints(zero_constraints_, velocity_dofs);
  velocity_constraints_.close();
  for (TrilinosWrappers::MPI::BlockVector* v : {&state_, &residual_})
    v->reinit(owned_partitioning_, communicator_);
  for (TrilinosWrappers::MPI::BlockVector* v : {&solution_, &evaluation_point_, &old_solution_})
    v->reinit(owned_partitioning_, relevant_partitioning_, communicator_);
}

template <int dim>
void NonlinearStokesSolver<dim>::setup_matrices() {
  // Everything couples except pressure with pressure (the zero block of the saddle-point system). Each
  // process builds the rows of its own cells, and distribute_sparsity_pattern sends the rows owned elsewhere
  // to their owners.
  const types::subdomain_id subdomain = Utilities::MPI::this_mpi_process(communicator_);
  Table<2, DoFTools::Coupling> coupling(dim + 1, dim + 1);
  for (unsigned int c = 0; c < dim + 1; ++c)
    for (unsigned int d = 0; d < dim + 1; ++d)
      coupling[c][d] = (c == dim && d == dim) ? DoFTools::none : DoFTools::always;
  if (settings_.linear_solver == LinearSolver::direct) {
    DynamicSparsityPattern dsp(relevant_dofs_);
    DoFTools::make_sparsity_pattern(dof_handler_, coupling, dsp, nonzero_constraints_, false, subdomain);
    SparsityTools::distribute_sparsity_pattern(dsp, owned_dofs_, communicator_, relevant_dofs_);
    monolithic_matrix_.reinit(owned_dofs_, owned_dofs_, dsp, communicator_);
  } else {
    BlockDynamicSparsityPattern dsp(relevant_partitioning_);
    DoFTools::make_sparsity_pattern(dof_handler_, coupling, dsp, nonzero_constraints_, false, subdomain);
    SparsityTools::distribute_sparsity_pattern(dsp, owned_dofs_, communicator_, relevant_dofs_);
    system_matrix_.reinit(owned_partitioning_, dsp, communicator_);

    Table<2, DoFTools::Coupling> pressure_coupling(dim + 1, dim + 1), gradient_coupling(dim + 1, dim + 1);
    pressure_coupling.fill(DoFTools::none);
    pressure_coupling[dim][dim] = DoFTools::always;
    gradient_coupling.fill(DoFTools::none);
    for (unsigned int c = 0; c < dim; ++c) gradient_coupling[c][dim] = DoFTools::always;
    BlockDynamicSparsityPattern preconditioner_dsp(relevant_partitioning_);
    DoFTools::make_sparsity_pattern(dof_handler_, pressure_coupling, preconditioner_dsp, nonzero_constraints_, false,
                                    subdomain);
    if (settings_.schur_complement == SchurComplementApproximation::weighted_bfbt)
      DoFTools::make_sparsity_pattern(dof_handler_, gradient_coupling, preconditioner_dsp, velocity_constraints_,
                                      false, subdomain);
    SparsityTools::distribute_sparsity_pattern(preconditioner_dsp, owned_dofs_, communicator_, relevant_dofs_);
    preconditioner_matrix_.reinit(owned_partitioning_, preconditioner_dsp, communicator_);
    lumped_weighted_mass_.reinit(owned_partitioning_, communicator_);
    DoFTools::extract_constant_modes(dof_handler_, fe_.component_mask(FEValuesExtractors::Vector(0)),
                                     velocity_constant_modes_);
  }
  matrices_for_ = {settings_.linear_solver, settings_.schur_complement};
}

// @sect3{Assembly}
//
// The weak form: find (u, p) with, for all test functions (v, q),
//   R_v = (2 eta D(u), D(v)) - (p, div v) - (f, v) - <t, v>_{Gamma_N} = 0,   R_q = -(q, div u) = 0,
// with eta = eta(gamma_dot(u), p) and gamma_dot = sqrt(2 D:D). The right-hand side assembled here is -R, so
// that the linear systems read  matrix * update = -R.
//
// Picard freezes eta at the current state: the matrix is the Stokes operator with that viscosity. Newton adds
// the derivative of eta. With d gamma_dot / d D = 2 D / gamma_dot, the change of the viscous term in the
// direction D(phi_j) is
//   4 c (D : D(phi_j)) (D : D(phi_i)) + 2 (d eta / d p) phi_p,j (D : D(phi_i)),    c = (d eta / d gamma) / gamma,
// (c is finite as gamma_dot -> 0 for a regularised law). The first term is symmetric; it makes the tangent
// viscosity along D equal to eta + c gamma^2, which is eta nu for mu(I) and may be tiny or, for a law that
// softens faster, negative. ASPECT's SPD safety factor (Fraters et al. 2019) scales it by
//   alpha = 1 if eta + c gamma^2 > (1 - s) eta, else s eta / |c gamma^2|,
// so that the velocity block stays positive definite. The pressure term makes the matrix non-symmetric,
// which the direct solver does not mind.
//
// The convective inertia rho (u . grad) u (set_convection), as in step-57: Picard takes the Oseen form
// rho (u . grad) phi_j with the current u as the transporting velocity, Newton adds the other half of the
// derivative, rho (phi_j . grad) u.
//
// Friction walls (coulomb_wall.h) add int_wall beta u_t . v ds to R_v, beta = mu_w p_+ / s(|u_t|): Picard
// freezes beta (a Navier slip wall), Newton adds its derivatives in u_t and p. Only the tangential part of a
// test function enters, since u_t . v = u_t . v_t, and the constraints keep v . n = 0 on the wall anyway.
// The Newtonian start has no pressure to scale the friction with; it makes the walls nearly sticking
// (beta = eta_0 / h, h the face's length), not free-slip, which would leave a periodic channel without
// anything to hold the material.
//
// Each process integrates over its own cells only, reading the state through a ghosted copy; compress()
// then adds the contributions to rows owned by other processes.
template <int dim>
void NonlinearStokesSolver<dim>::assemble(const TrilinosWrappers::MPI::BlockVector& state,
                                          Linearization linearization, bool with_matrix) {
  const bool direct = settings_.linear_solver == LinearSolver::direct;
  const bool with_preconditioner = with_matrix && !direct;
  const bool bfbt = with_preconditioner && settings_.schur_complement == SchurComplementApproximation::weighted_bfbt;
  if (with_matrix && direct) monolithic_matrix_ = 0;
  if (with_matrix && !direct) system_matrix_ = 0;
  if (with_preconditioner) preconditioner_matrix_ = 0;
  if (bfbt) lumped_weighted_mass_ = 0;
  residual_ = 0;
  evaluation_point_ = state;

  const QGauss<dim> quadrature(fe_.degree + 1);
  const QGauss<dim - 1> face_quadrature(fe_.degree + 1);
  FEValues<dim> fe_values(fe_, quadrature,
                          update_values | update_gradients | update_quadrature_points | update_JxW_values);
  FEFaceValues<dim> fe_face_values(fe_, face_quadrature, update_values | update_quadrature_points | update_JxW_values);
  FEFaceValues<dim> fe_wall_values(fe_, face_quadrature, update_values | update_normal_vectors | update_JxW_values);
  std::vector<Tensor<1, dim>> wall_velocities(face_quadrature.size());
  std::vector<double> wall_pressures(face_quadrature.size());
  const FEValuesExtractors::Vector velocities(0);
  const FEValuesExtractors::Scalar pressure(dim);

  const unsigned int dofs_per_cell = fe_.n_dofs_per_cell();
  const unsigned int n_q_points = quadrature.size();
  FullMatrix<double> cell_matrix(dofs_per_cell, dofs_per_cell), cell_preconditioner(dofs_per_cell, dofs_per_cell),
      cell_gradient(dofs_per_cell, dofs_per_cell);
  Vector<double> cell_rhs(dofs_per_cell), cell_lumped_mass(dofs_per_cell);
  std::vector<types::global_dof_index> local_dof_indices(dofs_per_cell);

  std::vector<SymmetricTensor<2, dim>> strain_rates(n_q_points);
  std::vector<double> divergences(n_q_points), pressures(n_q_points);
  std::vector<Tensor<1, dim>> velocities_now(n_q_points), velocities_old(n_q_points);
  std::vector<Tensor<2, dim>> velocity_gradients(n_q_points);
  const bool convection = convection_density_ > 0.0;
  RheologyInputs in;
  in.strain_rate.resize(n_q_points);
  in.pressure.resize(n_q_points);
  RheologyOutputs out;

  std::vector<SymmetricTensor<2, dim>> sym_grad_phi_u(dofs_per_cell);
  std::vector<Tensor<1, dim>> phi_u(dofs_per_cell), convected_phi_u(dofs_per_cell);
  std::vector<double> div_phi_u(dofs_per_cell), phi_p(dofs_per_cell), strain_rate_times_phi(dofs_per_cell);

  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fe_values.reinit(cell);
    cell_matrix = 0;
    cell_preconditioner = 0;
    cell_gradient = 0;
    cell_lumped_mass = 0;
    cell_rhs = 0;
    fe_values[velocities].get_function_symmetric_gradients(evaluation_point_, strain_rates);
    fe_values[velocities].get_function_divergences(evaluation_point_, divergences);
    fe_values[pressure].get_function_values(evaluation_point_, pressures);
    if (inertia_coefficient_ > 0.0 || convection)
      fe_values[velocities].get_function_values(evaluation_point_, velocities_now);
    if (inertia_coefficient_ > 0.0) fe_values[velocities].get_function_values(old_solution_, velocities_old);
    if (convection) fe_values[velocities].get_function_gradients(evaluation_point_, velocity_gradients);
    for (unsigned int q = 0; q < n_q_points; ++q) {
      in.strain_rate[q] = std::sqrt(2.0 * (strain_rates[q] * strain_rates[q]));
      in.pressure[q] = pressures[q];
    }
    rheology_->evaluate(in, out);

    for (unsigned int q = 0; q < n_q_points; ++q) {
      const double eta = linearization == Linearization::newtonian_start ? initial_viscosity_ : out.viscosity[q];
      const SymmetricTensor<2, dim>& D = strain_rates[q];
      // Backward Euler adds rho (u - u_old) / dt to the momentum residual, and rho / dt times the velocity
      // mass matrix to both linearisations.
      Tensor<1, dim> force = body_force_.value(fe_values.quadrature_point(q));
      if (inertia_coefficient_ > 0.0) force -= inertia_coefficient_ * (velocities_now[q] - velocities_old[q]);
      if (convection) force -= convection_density_ * (velocity_gradients[q] * velocities_now[q]);
      const double JxW = fe_values.JxW(q);
      for (unsigned int k = 0; k < dofs_per_cell; ++k) {
        sym_grad_phi_u[k] = fe_values[velocities].symmetric_gradient(k, q);
        phi_u[k] = fe_values[velocities].value(k, q);
        div_phi_u[k] = fe_values[velocities].divergence(k, q);
        phi_p[k] = fe_values[pressure].value(k, q);
        strain_rate_times_phi[k] = D * sym_grad_phi_u[k];
        if (convection && with_matrix) {
          convected_phi_u[k] = fe_values[velocities].gradient(k, q) * velocities_now[q];
          if (linearization == Linearization::newton) convected_phi_u[k] += velocity_gradients[q] * phi_u[k];
          convected_phi_u[k] *= convection_density_;
        }
      }

      double newton_strain_factor = 0.0, newton_pressure_factor = 0.0;
      if (linearization == Linearization::newton) {
        const double gamma = in.strain_rate[q];
        const double c = gamma > 0.0 ? out.viscosity_derivative_strain_rate[q] / gamma : 0.0;
        const double a_b = c * gamma * gamma;
        const double alpha = a_b > -settings_.spd_safety_factor * eta ? 1.0 : settings_.spd_safety_factor * std::abs(eta / a_b);
        newton_strain_factor = 4.0 * alpha * c;
        newton_pressure_factor = 2.0 * out.viscosity_derivative_pressure[q];
      }

      for (unsigned int i = 0; i < dofs_per_cell; ++i) {
        cell_rhs(i) -= (2.0 * eta * strain_rate_times_phi[i] - pressures[q] * div_phi_u[i] -
                        phi_p[i] * divergences[q] - force * phi_u[i]) *
                       JxW;
        if (!with_matrix) continue;
        for (unsigned int j = 0; j < dofs_per_cell; ++j)
          cell_matrix(i, j) += (2.0 * eta * (sym_grad_phi_u[i] * sym_grad_phi_u[j]) - div_phi_u[i] * phi_p[j] -
                                phi_p[i] * div_phi_u[j] +
                                newton_strain_factor * strain_rate_times_phi[i] * strain_rate_times_phi[j] +
                                newton_pressure_factor * phi_p[j] * strain_rate_times_phi[i] +
                                inertia_coefficient_ * (phi_u[i] * phi_u[j]) +
                                (convection ? phi_u[i] * convected_phi_u[j] : 0.0)) *
                               JxW;
        if (with_preconditioner && phi_p[i] != 0.0)
          for (unsigned int j = 0; j < dofs_per_cell; ++j)
            cell_preconditioner(i, j) += phi_p[i] * phi_p[j] / eta * JxW;
        if (bfbt && phi_p[i] == 0.0) {
          // Row sums of the sqrt(eta)-weighted velocity mass matrix: the basis functions of one component sum
          // to one, so the row sum of phi_i is int sqrt(eta) phi_i (positive for Q2 on quadrilaterals).
          for (unsigned int d = 0; d < dim; ++d) cell_lumped_mass(i) += std::sqrt(eta) * phi_u[i][d] * JxW;
          for (unsigned int j = 0; j < dofs_per_cell; ++j) cell_gradient(i, j) -= div_phi_u[i] * phi_p[j] * JxW;
        }
      }
    }

    for (const auto& face : cell->face_iterators()) {
      if (!face->at_boundary()) continue;
      const auto friction = boundary_conditions_.friction.find(face->boundary_id());
      if (friction != boundary_conditions_.friction.end()) {
        fe_wall_values.reinit(cell, face);
        fe_wall_values[velocities].get_function_values(evaluation_point_, wall_velocities);
        fe_wall_values[pressure].get_function_values(evaluation_point_, wall_pressures);
        for (unsigned int q = 0; q < face_quadrature.size(); ++q) {
          const Tensor<1, dim> n = fe_wall_values.normal_vector(q);
          const Tensor<1, dim> slip = wall_velocities[q] - (wall_velocities[q] * n) * n;
          CoulombWallResponse wall = coulomb_wall_response(friction->second, slip.norm(), wall_pressures[q]);
          if (linearization == Linearization::newtonian_start) wall.slip_coefficient = initial_viscosity_ / face->measure();
          const double s = wall.regularised_slip_speed, JxW = fe_wall_values.JxW(q);
          const bool newton = linearization == Linearization::newton;
          for (unsigned int i = 0; i < dofs_per_cell; ++i) {
            const Tensor<1, dim> v = fe_wall_values[velocities].value(i, q);
            cell_rhs(i) -= wall.slip_coefficient * (slip * v) * JxW;
            if (!with_matrix) continue;
            for (unsigned int j = 0; j < dofs_per_cell; ++j) {
              const Tensor<1, dim> w = fe_wall_values[velocities].value(j, q);
              const Tensor<1, dim> w_t = w - (w * n) * n;
              double entry = wall.slip_coefficient * (w_t * v);
              if (newton)
                entry += -wall.slip_coefficient * (slip * w_t) * (slip * v) / (s * s) +
                         wall.pressure_derivative * fe_wall_values[pressure].value(j, q) * (slip * v);
              cell_matrix(i, j) += entry * JxW;
            }
          }
        }
      }
      const auto traction = boundary_conditions_.traction.find(face->boundary_id());
      if (traction == boundary_conditions_.traction.end()) continue;
      fe_face_values.reinit(cell, face);
      for (unsigned int q = 0; q < face_quadrature.size(); ++q) {
        const Tensor<1, dim> t = traction->second->value(fe_face_values.quadrature_point(q));
        for (unsigned int i = 0; i < dofs_per_cell; ++i)
          cell_rhs(i) += t * fe_face_values[velocities].value(i, q) * fe_face_values.JxW(q);
      }
    }

    cell->get_dof_indices(local_dof_indices);
    if (with_preconditioner)
      zero_constraints_.distribute_local_to_global(cell_preconditioner, local_dof_indices, preconditioner_matrix_);
    if (bfbt) {
      velocity_constraints_.distribute_local_to_global(cell_gradient, local_dof_indices, preconditioner_matrix_);
      zero_constraints_.distribute_local_to_global(cell_lumped_mass, local_dof_indices, lumped_weighted_mass_);
    }
    if (with_matrix && direct)
      zero_constraints_.distribute_local_to_global(cell_matrix, local_dof_indices, monolithic_matrix_);
    else if (with_matrix)
      zero_constraints_.distribute_local_to_global(cell_matrix, local_dof_indices, system_matrix_);
    zero_constraints_.distribute_local_to_global(cell_rhs, local_dof_indices, residual_);
  }
  if (with_matrix && direct) monolithic_matrix_.compress(VectorOperation::add);
  if (with_matrix && !direct) system_matrix_.compress(VectorOperation::add);
  if (with_preconditioner) preconditioner_matrix_.compress(VectorOperation::add);
  if (bfbt) lumped_weighted_mass_.compress(VectorOperation::add);
  residual_.compress(VectorOperation::add);
}

template <int dim>
double NonlinearStokesSolver<dim>::residual_norm(const TrilinosWrappers::MPI::BlockVector& state) {
  assemble(state, Linearization::picard, false);
  return residual_.l2_norm();
}

// @sect3{Linear solvers}
//
// The direct solver: a sparse LU of the whole system (MUMPS through Trilinos' Amesos, which gathers and
// factorises it in parallel), robust for the non-symmetric Newton matrix and the large viscosity contrasts of
// granular flows. The right choice for 2D and small 3D problems.
//
// The iterative solver: FGMRES, right-preconditioned with the block upper-triangular
//   P^{-1} = [A  B_1; 0  S]^{-1},   S = -B_2 A^{-1} B_1,
// as in step-56/57 and ASPECT. The velocity block A (symmetric and positive definite thanks to the SPD safety
// factor, up to the convective term) is approximated by one AMG V-cycle (Trilinos ML) with the step-32
// settings and a smoother that suits A (velocity_block_preconditioner.h: Chebyshev for the symmetric Stokes
// block, ILU where the convective term makes it non-symmetric), the Schur complement by one of the approximations of schur_complement_approximation.h: the
// 1/eta-weighted pressure mass matrix, or the weighted BFBT of Rudi, Stadler & Ghattas (2017), which follows
// the viscosity from cell to cell. FGMRES is used because the inner CG solves make the preconditioner vary
// from one application to the next. Everything here is independent of the partition except the AMG
// hierarchies, so the iteration counts, not the converged solution, change with the number of processes.
//
// Measured on the chute (FGMRES iterations of the whole solve, Refinement 4, 5, 6, i.e. 4.9e3 to 7.5e4
// unknowns): 553, 690, 814 with the mass matrix (29-35 per Picard system, 71-106 per Newton one), 663, 872, 1046
// with the weighted BFBT, the same surface velocity to 10 digits. At Refinement 3 it takes 1 or 2: the coarse
// AMG is then all but an exact solve. ASPECT's variant, the AMG built on a component-diagonal Picard matrix
// 2 eta (eps(phi_i) : eps(phi_j)) instead of the Newton A block, took 15-30% more at every size. On the hopper of
// hopper.prm (Refinement 0, 3160 unknowns) the mass matrix fails (1000 iterations) in the first Picard solve at
// every regularisation from 100 times the default down to a tenth of it, the weighted BFBT converges at 100
// times the default and, with continuation in the regularisation, at the default (at most 582 iterations a
// solve); studies/continuum_hopper/README.md has the sweep.
namespace {

// P^{-1} applied to (f, g): the pressure part by the Schur approximation (schur_complement_approximation.h),
// then the velocity part by one AMG V-cycle on f - B_1 p. The entries of constrained degrees of freedom are
// set to zero: the system's rows there hold only a diagonal and a zero right-hand side, and whatever the
// approximations leave in them (the weighted BFBT's Poisson solves do not know the pressure constraints)
// would be residual that every FGMRES direction adds anew.
template <class SchurInverse>
class BlockTriangularPreconditioner {
 public:
  BlockTriangularPreconditioner(const TrilinosWrappers::BlockSparseMatrix& system, const SchurInverse& schur_inverse,
                                const TrilinosWrappers::PreconditionAMG& velocity_preconditioner,
                                const AffineConstraints<double>& constraints,
                                const TrilinosWrappers::MPI::BlockVector& layout)
      : system_(system),
        schur_inverse_(schur_inverse),
        velocity_preconditioner_(velocity_preconditioner),
        constraints_(constraints),
        velocity_rhs_(layout.block(0)) {}

  void vmult(TrilinosWrappers::MPI::BlockVector& dst, const TrilinosWrappers::MPI::BlockVector& src) const {
    schur_inverse_.vmult(dst.block(1), src.block(1));
    system_.block(0, 1).vmult(velocity_rhs_, dst.block(1));
    velocity_rhs_.sadd(-1.0, src.block(0));
    velocity_preconditioner_.vmult(dst.block(0), velocity_rhs_);
    constraints_.set_zero(dst);
  }

 private:
  const TrilinosWrappers::BlockSparseMatrix& system_;
  const SchurInverse& schur_inverse_;
  const TrilinosWrappers::PreconditionAMG& velocity_preconditioner_;
  const AffineConstraints<double>& constraints_;
  mutable TrilinosWrappers::MPI::Vector velocity_rhs_;
};

}  // namespace

template <int dim>
unsigned int NonlinearStokesSolver<dim>::solve_linear_system(TrilinosWrappers::MPI::BlockVector& update) {
  if (settings_.linear_solver == LinearSolver::direct) {
    solve_directly(update);
    return 0;
  }
  return solve_iteratively(update);
}

// Amesos wants one matrix and plain vectors: the block residual is copied entry by entry into a vector over
// the same (per process non-contiguous) set of owned indices, and the solution back.
template <int dim>
void NonlinearStokesSolver<dim>::solve_directly(TrilinosWrappers::MPI::BlockVector& update) {
  TrilinosWrappers::MPI::Vector rhs(owned_dofs_, communicator_), x(owned_dofs_, communicator_);
  for (const types::global_dof_index i : owned_dofs_) rhs(i) = residual_(i);
  rhs.compress(VectorOperation::insert);
  SolverControl control(1, 0);
  TrilinosWrappers::SolverDirect direct(control, TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Mumps"));
  direct.solve(monolithic_matrix_, x, rhs);
  for (const types::global_dof_index i : owned_dofs_) update(i) = x(i);
  update.compress(VectorOperation::insert);
  zero_constraints_.distribute(update);
}

template <int dim>
unsigned int NonlinearStokesSolver<dim>::solve_iteratively(TrilinosWrappers::MPI::BlockVector& update) {
  TrilinosWrappers::PreconditionAMG velocity_preconditioner;
  initialize_velocity_block_amg(velocity_preconditioner, system_matrix_.block(0, 0), velocity_constant_modes_,
                                convection_density_ > 0.0);
  SolverControl control(settings_.max_linear_iterations, linear_tolerance_ * residual_.l2_norm());
  SolverFGMRES<TrilinosWrappers::MPI::BlockVector> fgmres(
      control, SolverFGMRES<TrilinosWrappers::MPI::BlockVector>::AdditionalData(100));
  update = 0;
  if (settings_.schur_complement == SchurComplementApproximation::weighted_bfbt) {
    const WeightedBfbtSchurInverse schur_inverse(system_matrix_.block(0, 0), preconditioner_matrix_.block(0, 1),
                                                 lumped_weighted_mass_.block(0));
    fgmres.solve(system_matrix_, update, residual_,
                 BlockTriangularPreconditioner(system_matrix_, schur_inverse, velocity_preconditioner, zero_constraints_,
                                               residual_));
  } else {
    const PressureMassSchurInverse schur_inverse(preconditioner_matrix_.block(1, 1));
    fgmres.solve(system_matrix_, update, residual_,
                 BlockTriangularPreconditioner(system_matrix_, schur_inverse, velocity_preconditioner, zero_constraints_,
                                               residual_));
  }
  zero_constraints_.distribute(update);
  return control.last_step();
}

// @sect3{Initial state and time steps}
//
// A transient is a sequence of solves: each time step keeps the state it starts from as `old_solution_` and
// adds rho (u - u_old) / dt to the momentum residual; the nonlinear iteration starts from that state.
template <int dim>
void NonlinearStokesSolver<dim>::set_initial_state(const Function<dim>& state) {
  if (dof_handler_.n_dofs() == 0) setup_dofs();
  VectorTools::interpolate(dof_handler_, state, state_);
  nonzero_constraints_.distribute(state_);
  solution_ = state_;
  has_state_ = true;
}

template <int dim>
void NonlinearStokesSolver<dim>::add_to_state(const Function<dim>& increment) {
  TrilinosWrappers::MPI::BlockVector interpolant(state_);
  VectorTools::interpolate(dof_handler_, increment, interpolant);
  zero_constraints_.distribute(interpolant);
  state_ += interpolant;
  solution_ = state_;
}

template <int dim>
void NonlinearStokesSolver<dim>::start_time_step(double density, double time_step) {
  if (dof_handler_.n_dofs() == 0) setup_dofs();
  inertia_coefficient_ = density / time_step;
  old_solution_ = solution_;
}

// @sect3{The forcing term of inexact Newton}
//
// A Newton step needs its linear system solved only as far as the nonlinear residual will fall in that step:
// with ||F + J s|| <= eta_k ||F||, inexact Newton converges superlinearly if eta_k -> 0 (Dembo, Eisenstat &
// Steihaug 1982). Eisenstat & Walker (1996, choice 2) take eta_k = gamma (r_k / r_{k-1})^2, gamma = 0.9, which
// follows the rate the iteration actually achieves: loose while the residual falls slowly, tight once it falls
// quadratically. Safeguards (Kelley 1995): eta_k stays at or above gamma eta_{k-1}^2 while that exceeds 0.1 (no
// sudden tightening after one lucky step), at most 0.1, at least the fixed linear tolerance, and at least
// 0.5 tol / r_k, i.e. no solve more accurate than the final nonlinear tolerance tol can use.
namespace {

double newton_forcing_term(const std::vector<double>& residuals, double previous, const NonlinearSolverSettings& s) {
  if (!s.eisenstat_walker || s.linear_solver == LinearSolver::direct) return s.linear_tolerance;
  const double maximum = 0.1, gamma = 0.9;
  const std::size_t k = residuals.size();
  if (k < 2 || residuals[k - 2] <= 0.0) return std::max(maximum, s.linear_tolerance);
  double eta = gamma * std::pow(residuals[k - 1] / residuals[k - 2], 2);
  if (gamma * previous * previous > 0.1) eta = std::max(eta, gamma * previous * previous);
  eta = std::min(eta, maximum);
  return std::max({eta, s.linear_tolerance, 0.5 * s.tolerance / residuals[k - 1]});
}

}  // namespace

// @sect3{The nonlinear iteration}
//
// 1. Newtonian start, when there is no state yet: the Stokes flow with the constant viscosity
//    `initial_viscosity_`, so that the first rheology evaluation sees a strain rate and a (lithostatic-like)
//    pressure of the right size.
// 2. Picard iterations (eta frozen) until the relative residual drops below the switch tolerance, or at most
//    `max_picard_iterations` of them: the fixed point converges from far away, if only linearly.
// 3. Newton iterations with a backtracking line search on the residual norm (step-57): the step lengths
//    1, 1/2, ..., 2^-max_line_search_steps are tried in turn, and the first that reduces the residual by the
//    sufficient-decrease (Armijo) factor 1 - 1e-4 t is taken. With the exact Jacobian and an accurate linear
//    solve the Newton step is a descent direction of |R|^2, so a short enough step always passes; where none of
//    the tried ones does (a state so far from the solution that the viscosity changes by orders of magnitude
//    along the step), the Newton step is rejected and a Picard step is taken instead, with the same line
//    search: the iteration never moves to a state with a larger residual. If the Picard step cannot reduce
//    the residual either, the iteration has stalled and says so.
// 4. With continuation in the regularisation (settings.continuation_factor f > 1), steps 2-3 run first for the
//    law with its regularisation strengthened f times (regularization_continuation.h), then f / r, f / r^2, ...
//    (r = continuation_reduction) while the factor exceeds 1, and last for the law itself, each from the state
//    of the one before. The intermediate solves need only bring the state close enough for the next one:
//    they stop at a relative residual of 1e-6 (or the tolerance, if looser). Each stage gets its own
//    Picard warm-up and its own max_iterations.
// The residual is measured relative to that of the steady problem at rest (the load). On failure the
// exception carries the residual history, and the caller must not use the state.
template <int dim>
NonlinearSolverStatistics NonlinearStokesSolver<dim>::solve(
    const NonlinearSolverSettings& settings, const std::function<void(const NonlinearIterationReport&)>& on_iteration) {
  const auto start = std::chrono::steady_clock::now();
  settings_ = settings;
  linear_tolerance_ = settings.linear_tolerance;
  if (dof_handler_.n_dofs() == 0) setup_dofs();
  if (matrices_for_ != std::pair{settings.linear_solver, settings.schur_complement}) setup_matrices();
  NonlinearSolverStatistics statistics;

  // The stages of the continuation, the law itself last.
  std::vector<StrengthenedRegularization> stages;
  for (double f = settings.continuation_factor; f > 1.0; f /= settings.continuation_reduction)
    stages.emplace_back(law_, f);
  stages.emplace_back(law_, 1.0);
  rheology_ = &stages.front();

  if (load_norm_ == 0.0) {  // the residual of the steady problem at rest (with the boundary velocities)
    TrilinosWrappers::MPI::BlockVector rest(state_);
    rest = 0;
    nonzero_constraints_.distribute(rest);
    const double inertia = inertia_coefficient_;
    inertia_coefficient_ = 0.0;
    load_norm_ = residual_norm(rest);
    inertia_coefficient_ = inertia;
  }
  if (load_norm_ == 0.0 && !has_state_) {  // no load and at rest: the zero state is the solution
    statistics.converged = true;
    statistics.residual_history = {0.0};
    return statistics;
  }
  statistics.reference_residual = load_norm_ > 0.0 ? load_norm_ : 1.0;

  TrilinosWrappers::MPI::BlockVector update(state_), trial(state_);
  const auto failure = [&](const std::string& why) {
    std::ostringstream s;
    s << "nonlinear solver " << why << " after " << statistics.picard_iterations << " Picard and "
      << statistics.newton_iterations << " Newton iterations (relative residual " << statistics.relative_residual()
      << ", tolerance " << settings.tolerance << ")";
    if (stages.size() > 1)
      s << " in continuation stage " << statistics.continuation_stages << " of " << stages.size() << " ("
        << rheology_->description() << ")";
    s << "; relative residual history: " << statistics.history_text();
    return NonlinearSolverFailure(s.str(), statistics);
  };

  const auto solve_linearised_system = [&] {
    try {
      const unsigned int iterations = solve_linear_system(update);
      statistics.linear_iterations += iterations;
      statistics.linear_iteration_history.push_back(iterations);
    } catch (const SolverControl::NoConvergence& e) {
      std::ostringstream why;
      why << "stopped: the linear solver did not converge in " << e.last_step << " iterations (residual "
          << e.last_residual << ")";
      throw failure(why.str());
    }
  };
  if (!has_state_) {
    state_ = 0;
    nonzero_constraints_.distribute(state_);
    assemble(state_, Linearization::newtonian_start, true);
    solve_linearised_system();
    state_ += update;
  }

  // The first step length along `update` that gives sufficient decrease, if any; the state moves there.
  const auto line_search = [&](double relative) {
    double step = 1.0;
    for (unsigned int halving = 0; halving <= settings.max_line_search_steps; ++halving, step *= 0.5) {
      trial = state_;
      trial.add(step, update);
      if (residual_norm(trial) / statistics.reference_residual < (1.0 - 1e-4 * step) * relative) {
        state_ = trial;
        return true;
      }
      ++statistics.line_search_halvings;
    }
    return false;
  };

  // Steps 2 and 3 with the current rheology_, from the current state down to `tolerance`.
  const auto iterate = [&](double tolerance) {
    bool newton_rejected = false, newton = false;
    unsigned int stage_picard_iterations = 0;
    for (unsigned int iteration = 0;; ++iteration) {
      const double relative = residual_norm(state_) / statistics.reference_residual;
      statistics.residual_history.push_back(relative);
      if (on_iteration)
        on_iteration({unsigned(statistics.residual_history.size() - 1), newton, relative, tolerance,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
      if (!std::isfinite(relative)) throw failure("produced a non-finite residual");
      if (relative <= tolerance) break;
      if (iteration == settings.max_iterations) throw failure("did not converge");

      const bool fallback = newton_rejected;
      newton = !fallback && (relative < settings.newton_switch_tolerance ||
                             stage_picard_iterations >= settings.max_picard_iterations);
      linear_tolerance_ = newton ? newton_forcing_term(statistics.residual_history, linear_tolerance_, settings)
                                 : settings.linear_tolerance;
      assemble(state_, newton ? Linearization::newton : Linearization::picard, true);
      solve_linearised_system();
      newton_rejected = false;
      if (!newton && !fallback) {  // the warm-up: the fixed-point iteration, undamped
        state_ += update;
        ++statistics.picard_iterations;
        ++stage_picard_iterations;
        continue;
      }
      if (newton) {
        ++statistics.newton_iterations;
        newton_rejected = !line_search(relative);
        if (newton_rejected) ++statistics.rejected_newton_steps;
        continue;
      }
      ++statistics.picard_iterations;
      ++stage_picard_iterations;
      if (!line_search(relative))
        throw failure("stalled: neither the Newton step nor the Picard step reduces the residual, at any step length "
                      "down to 2^-" + std::to_string(settings.max_line_search_steps));
    }
  };
  for (const StrengthenedRegularization& stage : stages) {
    rheology_ = &stage;
    ++statistics.continuation_stages;
    iterate(&stage == &stages.back() ? settings.tolerance : std::max(settings.tolerance, 1e-6));
  }
  rheology_ = &law_;
  statistics.converged = true;
  has_state_ = true;
  solution_ = state_;
  return statistics;
}

// @sect3{Rheology fields for output}
template <int dim>
RheologyFields NonlinearStokesSolver<dim>::rheology_fields() const {
  const QGauss<dim> quadrature(fe_.degree + 1);
  FEValues<dim> fe_values(fe_, quadrature, update_values | update_gradients);
  const FEValuesExtractors::Vector velocities(0);
  const FEValuesExtractors::Scalar pressure(dim);
  const unsigned int n_q_points = quadrature.size();
  std::vector<SymmetricTensor<2, dim>> strain_rates(n_q_points);
  RheologyInputs in;
  in.strain_rate.resize(n_q_points);
  in.pressure.resize(n_q_points);
  RheologyOutputs out;

  RheologyFields fields;
  const unsigned int n_cells = triangulation_.n_active_cells();
  for (Vector<double>* v : {&fields.strain_rate, &fields.inertial_number, &fields.friction, &fields.viscosity,
                            &fields.outside_validity, &fields.ill_posed})
    v->reinit(n_cells);
  fields.min_inertial_number = std::numeric_limits<double>::infinity();
  fields.max_inertial_number = 0.0;

  for (const auto& cell : dof_handler_.active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    fe_values.reinit(cell);
    fe_values[velocities].get_function_symmetric_gradients(solution_, strain_rates);
    fe_values[pressure].get_function_values(solution_, in.pressure);
    for (unsigned int q = 0; q < n_q_points; ++q) in.strain_rate[q] = std::sqrt(2.0 * (strain_rates[q] * strain_rates[q]));
    law_.evaluate(in, out);
    const unsigned int c = cell->active_cell_index();
    for (unsigned int q = 0; q < n_q_points; ++q) {
      fields.strain_rate[c] += in.strain_rate[q] / n_q_points;
      fields.inertial_number[c] += out.inertial_number[q] / n_q_points;
      fields.friction[c] += out.friction[q] / n_q_points;
      fields.viscosity[c] += out.viscosity[q] / n_q_points;
      if (out.outside_validity[q]) fields.outside_validity[c] = 1.0;
      if (out.ill_posed[q]) fields.ill_posed[c] = 1.0;
      fields.points_outside_validity += out.outside_validity[q];
      fields.points_ill_posed += out.ill_posed[q];
      fields.min_inertial_number = std::min(fields.min_inertial_number, out.inertial_number[q]);
      fields.max_inertial_number = std::max(fields.max_inertial_number, out.inertial_number[q]);
    }
    fields.points += n_q_points;
  }
  fields.points = Utilities::MPI::sum(fields.points, communicator_);
  fields.points_outside_validity = Utilities::MPI::sum(fields.points_outside_validity, communicator_);
  fields.points_ill_posed = Utilities::MPI::sum(fields.points_ill_posed, communicator_);
  fields.min_inertial_number = Utilities::MPI::min(fields.min_inertial_number, communicator_);
  fields.max_inertial_number = Utilities::MPI::max(fields.max_inertial_number, communicator_);
  return fields;
}

template class NonlinearStokesSolver<2>;
template class NonlinearStokesSolver<3>;

}  // namespace bagnold::continuum
