// The AMG V-cycle (Trilinos ML) that approximates the inverse of the velocity block A inside the block
// preconditioner of NonlinearStokesSolver (nonlinear_stokes.cc), and why its smoother depends on the flow.
#pragma once

#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <Epetra_MultiVector.h>
#include <Teuchos_ParameterList.hpp>

#include <memory>
#include <vector>

namespace bagnold::continuum {

// @sect3{Smoothed aggregation for the velocity block}
//
// The aggregates follow step-32: elliptic (smoothed aggregation), the constant modes of each velocity component
// (the rigid translations) as the near-null space, aggregation threshold 0.02, two smoothing sweeps.
//
// The smoother is what decides whether one V-cycle is any good. ML's default, Chebyshev, is a polynomial in
// D^{-1} A tuned to an interval [lambda_max / 30, lambda_max] of the real axis, which is the spectrum only of a
// symmetric positive definite A. The Stokes block is one (2 eta eps:eps, with the SPD safety factor for Newton,
// plus a mass matrix in a time step), and Chebyshev is the cheapest smoother there. With the convective term
// rho (u . grad) u (the hopper, whose grains fall freely above the orifice) A is non-symmetric, and where the
// viscosity collapses, at the orifice and in the tension at its rim (p < 0, so eta ~ p_min^2 / (4 |p| gamma)),
// convection dominates it: the cell Peclet numbers rho |u| h / (2 eta) of the hopper reach 1e3-1e5 and the
// viscosity spans 1e7-1e9 between quadrature points. D^{-1} A then has eigenvalues far off the real axis, on
// which the Chebyshev polynomial grows instead of damping, and the V-cycle amplifies those modes. FGMRES then
// needed thousands of iterations a system, or stagnated, although an exact solve with A left only 10-50
// iterations (the weighted BFBT's Schur approximation is fine). An incomplete LU factorisation of A (IFPACK
// through ML, on each process's rows) smooths a non-symmetric, convection-dominated matrix as well, in the
// direction of the flow as across it; with fill level 2 (ILU(2)) it keeps the couplings that
// Gauss-Seidel-like ILU(0) drops within the patch of a Q2 element. Measured on the default hopper (README in
// studies/continuum_hopper, "Velocity-block smoother"): at Refinement 0 with continuation, Chebyshev took 7331
// iterations (at most 833 a system), ILU(0) 628 (37), ILU(2) 410 (25), an exact solve with A 366 (24); without
// continuation ILU(2) takes at most 41, 50 and (with grid sequencing) 56 a system at Refinement 0, 1 and 2, where
// ILU(0) and ILU(1) stagnate on the finer meshes.
//
// This V-cycle is also what makes the FGMRES iterations grow with the mesh (studies/performance/README.md, "Why
// the iterations grow"). With an exact solve of A (MUMPS) in its place the chute's systems take 1-2 iterations on
// every mesh (its flow is uniform along the slope, and the mass matrix is then as good as the Schur complement),
// and the hopper's take a median 18.5, 17.5, 18.5 at Refinement 0, 1, 2 (21, 26, 39.5 with the V-cycle): the
// weighted BFBT is mesh-independent. An exact Schur complement with this V-cycle changes nothing
// on the chute. Stronger V-cycles were measured and left out, because each costs at least the CPU time it saves
// in iterations (0-15% more in all): the rotations in the near-null space (the symmetric gradient's other rigid
// modes) cut the chute's Newton systems by 33-39% and make the setup 40% dearer; two V-cycles per application
// cut the iterations by a third; an inner Krylov solve of A to 1e-2 keeps the chute's outer count at 9-14 at
// Refinement 4-6, and makes the hopper's worse.
inline void initialize_velocity_block_amg(dealii::TrilinosWrappers::PreconditionAMG& amg,
                                          const dealii::TrilinosWrappers::SparseMatrix& velocity_block,
                                          const std::vector<std::vector<bool>>& constant_modes, bool convective) {
  dealii::TrilinosWrappers::PreconditionAMG::AdditionalData data;
  data.constant_modes = constant_modes;
  data.elliptic = true;
  data.higher_order_elements = true;
  data.smoother_sweeps = 2;
  data.aggregation_threshold = 0.02;
  if (!convective) {
    amg.initialize(velocity_block, data);
    return;
  }
  data.smoother_type = "ILU";
  Teuchos::ParameterList parameters;
  std::unique_ptr<Epetra_MultiVector> distributed_modes;
  data.set_parameters(parameters, distributed_modes, velocity_block.trilinos_matrix());
  parameters.set("smoother: ifpack level-of-fill", 2.0);
  amg.initialize(velocity_block, parameters);
}

}  // namespace bagnold::continuum
