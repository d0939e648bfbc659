// The hopper scene (hopper_flow.h): mass conservation between the top and the orifice, the mirror symmetry of
// the flow about the axis, the Beverloo scaling W ~ D^{3/2} of the discharge rate, the wedge hopper, Coulomb
// friction walls, the 3D square silo, the failure path of the nonlinear solver, and the iterative solver
// (weighted BFBT, continuation in the regularisation) against the direct one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "bagnold/continuum/hopper_flow.h"
#include "../support/mpi_environment.h"
#include "solver_failure_checks.h"
#include "bagnold/fitting/granular_rheology.h"

namespace bc = bagnold::continuum;

namespace {

// A coarse flat-bottomed silo of glass beads (Jop et al. 2006): width 5 D, fill height 7.5 D; two cells across
// the orifice, graded twice more towards its corners (about 2200 unknowns whatever D, since the mesh scales
// with D). The solver settings are the command's hopper defaults.
bc::HopperSettings coarse_silo(double orifice_width = 0.02) {
  bc::HopperSettings s;
  s.width = 5.0 * orifice_width;
  s.height = 7.5 * orifice_width;
  s.orifice_width = orifice_width;
  s.grains = {0.53e-3, 2450.0};
  s.refinement = 0;
  s.orifice_refinement = 2;
  s.solver.newton_switch_tolerance = 0.3;
  return s;
}

// The Barker-Gray curve on the glass-bead parameters (as the command's default for the hopper), with the
// regularisation in the units of the command's parameters: gamma_r in sqrt(g/d), p_min in phi rho_s g D.
bc::MuOfIRheology glass_beads(const bc::HopperSettings& s) {
  const bc::Regularization regularization{1e-3 * std::sqrt(s.gravity / s.grains.diameter),
                                          1e-3 * s.solid_fraction * s.grains.density * s.gravity * s.orifice_width};
  return bc::MuOfIRheology(bagnold::fitting::jop_forterre_pouliquen_2006(), s.grains, regularization,
                           bc::PartialRegularization{});
}

// Beverloo's coefficient W / (rho_b sqrt(g) D^{3/2}) of a run.
double discharge_coefficient(const bc::HopperSettings& s, const bc::HopperResult& r) {
  return r.discharge_rate / (s.solid_fraction * s.grains.density * std::sqrt(s.gravity) * std::pow(s.orifice_width, 1.5));
}

// Coulomb friction walls (coulomb_wall.h) with the regularisation of the rheology carried to the wall,
// u_r = gamma_r d and the same p_min.
bc::CoulombWall friction_walls(const bc::HopperSettings& s, double mu_w) {
  return {mu_w, 1e-3 * std::sqrt(s.gravity * s.grains.diameter),
          1e-3 * s.solid_fraction * s.grains.density * s.gravity * s.orifice_width};
}

}  // namespace

// Mass balance: the constant is a Q1 pressure test function, so the discrete solution satisfies
// int_Omega div u = 0, i.e. the inflow through the top equals the outflow through the orifice (the walls
// have u = 0) up to the residual of the divergence equation, which the solver drives below 1e-9 of the load.
// A relative mismatch of 1e-8 therefore leaves a margin of 10 over what the tolerance allows; a flux
// integrated on the wrong faces or with a wrong normal misses it by order one. Symmetry: the problem is
// mirror-symmetric about x = 0 and so is the mesh, so u_x must be odd and u_y even up to round-off.
TEST(Hopper, FlatSiloConservesMassAndIsSymmetric) {
  const bc::HopperSettings s = coarse_silo();
  const bc::HopperResult r = bc::run_hopper(s, glass_beads(s));
  ASSERT_TRUE(r.solver.converged);
  std::printf("W = %.6g kg/(m s), C = %.4f, inflow %.6g, asymmetry %.2e, %zu dofs, %u Picard + %u Newton\n",
              r.discharge_rate, discharge_coefficient(s, r), r.inflow_rate, r.velocity_asymmetry, r.dofs,
              r.solver.picard_iterations, r.solver.newton_iterations);
  EXPECT_GT(r.discharge_rate, 0.0);
  EXPECT_NEAR(r.inflow_rate / r.discharge_rate, 1.0, 1e-8);
  EXPECT_LT(r.velocity_asymmetry, 1e-8);
  // The material leaves downwards everywhere across the orifice and fastest on the axis.
  const std::size_t middle = r.orifice_velocity.size() / 2;
  EXPECT_NEAR(r.orifice_x[middle], 0.0, 1e-12);
  for (std::size_t k = 1; k + 1 < r.orifice_velocity.size(); ++k) {
    EXPECT_GT(r.orifice_velocity[k], 0.0) << "x = " << r.orifice_x[k];
    EXPECT_LE(r.orifice_velocity[k], r.orifice_velocity[middle] * (1.0 + 1e-12)) << "x = " << r.orifice_x[k];
  }
}

// Beverloo: W = C rho_b sqrt(g) (D - k d)^{3/2} in 2D. Two geometrically similar silos (all lengths but d in
// proportion to D) with D = 19 d and 38 d give W_2 / W_1 = 2^n, n = 1.5 ln((38 - k)/(19 - k)) / ln 2:
// n = 1.50 for k = 0, 1.59 for k = 1.5 and 1.69 for k = 3 (the published k lie within 1-3). The meshes are the
// same in units of D, so their discretisation errors largely cancel in the ratio. The window [1.45, 1.75]
// excludes the other candidate laws: an inviscid liquid (W ~ D sqrt(g H), n = 1) and a viscous one (n = 3).
TEST(Hopper, DischargeRateFollowsTheBeverlooExponent) {
  const bc::HopperSettings small = coarse_silo(0.01), large = coarse_silo(0.02);
  const bc::HopperResult r_small = bc::run_hopper(small, glass_beads(small));
  const bc::HopperResult r_large = bc::run_hopper(large, glass_beads(large));
  const double exponent = std::log(r_large.discharge_rate / r_small.discharge_rate) / std::log(2.0);
  std::printf("W(D = 19 d) = %.5g, W(D = 38 d) = %.5g kg/(m s): exponent %.4f\n", r_small.discharge_rate,
              r_large.discharge_rate, exponent);
  EXPECT_GT(exponent, 1.45);
  EXPECT_LT(exponent, 1.75);
}

// The hour-glass property: once the silo is taller than about its width (Janssen's saturation of the pressure
// at the bottom), the discharge rate no longer depends on the fill height. From 1.5 to 2.5 silo widths a
// liquid would speed up as sqrt(H), by 29%; the mu(I) silo must stay within 3% (the part of the height
// dependence that remains at 1.5 widths, where the saturation is not complete).
TEST(Hopper, DischargeRateDoesNotDependOnTheFillHeight) {
  bc::HopperSettings low = coarse_silo(), high = coarse_silo();
  high.height = 12.5 * high.orifice_width;
  const bc::HopperResult r_low = bc::run_hopper(low, glass_beads(low));
  const bc::HopperResult r_high = bc::run_hopper(high, glass_beads(high));
  std::printf("W(H = 7.5 D) = %.5g, W(H = 12.5 D) = %.5g kg/(m s)\n", r_low.discharge_rate, r_high.discharge_rate);
  EXPECT_NEAR(r_high.discharge_rate / r_low.discharge_rate, 1.0, 0.03);
}

// A wedge hopper with walls at 30 degrees from the vertical flows in mass flow, without the dead zones of the
// flat bottom, and discharges faster than the flat-bottomed silo with the same orifice (as hopper
// corrections to Beverloo's law predict for steep walls); it conserves mass and is symmetric too.
TEST(Hopper, SteepWedgeHopperDischargesFasterThanTheFlatSilo) {
  bc::HopperSettings wedge = coarse_silo();
  wedge.half_angle = 30.0;
  wedge.height = 0.25;  // the wedge is (5 D - D) / (2 tan 30 deg) = 3.5 D = 0.07 m high
  const bc::HopperResult r_wedge = bc::run_hopper(wedge, glass_beads(wedge));
  bc::HopperSettings flat = coarse_silo();
  flat.height = 0.25;
  const bc::HopperResult r_flat = bc::run_hopper(flat, glass_beads(flat));
  std::printf("wedge: W = %.5g kg/(m s); flat: %.5g kg/(m s)\n", r_wedge.discharge_rate, r_flat.discharge_rate);
  EXPECT_NEAR(bc::hopper_wedge_height(wedge), 0.0692820323, 1e-9);
  EXPECT_NEAR(r_wedge.inflow_rate / r_wedge.discharge_rate, 1.0, 1e-8);
  EXPECT_LT(r_wedge.velocity_asymmetry, 1e-8);
  EXPECT_GT(r_wedge.discharge_rate, r_flat.discharge_rate);
}

// Too few iterations: the solver says so, with the residual history, and the scene writes nothing.
TEST(Hopper, NonConvergenceReportsTheResidualHistoryAndWritesNothing) {
  bagnold::test::expect_non_convergence_reported_and_nothing_written(
      coarse_silo(), "hopper", [](const auto& s) { bc::run_hopper(s, glass_beads(s)); });
}

// The line search never moves to a state with a larger residual. Newton starts at once (no Picard warm-up)
// from the Newtonian flow, and each step may be halved only once, so that Newton steps fail the
// sufficient-decrease test and are replaced by Picard steps, which are line-searched too. In this silo, 12.5 D
// high with the orifice rim graded three times, the former undamped Picard fallback raised the relative
// residual seven times (first from 0.409 to 0.438, in iteration 10). Now each Picard step either reduces the
// residual or, if neither step does at either length, the iteration stops and says it has stalled. A
// rejected Newton step leaves the state, hence the residual, as it was, so the history may repeat an entry
// but never grow.
TEST(Hopper, LineSearchNeverAcceptsAStepThatRaisesTheResidual) {
  bc::HopperSettings s = coarse_silo();
  s.height = 12.5 * s.orifice_width;
  s.orifice_refinement = 3;
  s.solver.max_picard_iterations = 0;
  s.solver.max_line_search_steps = 1;
  bc::NonlinearSolverStatistics statistics;
  try {
    statistics = bc::run_hopper(s, glass_beads(s)).solver;
  } catch (const bc::NonlinearSolverFailure& e) {
    EXPECT_NE(std::string(e.what()).find("stalled: neither the Newton step nor the Picard step"), std::string::npos)
        << e.what();
    statistics = e.statistics();
  }
  const std::vector<double>& history = statistics.residual_history;
  std::printf("%zu iterations, %u Newton steps rejected, %u damped Picard steps, relative residual %.2e\n",
              history.size() - 1, statistics.rejected_newton_steps, statistics.picard_iterations,
              statistics.relative_residual());
  EXPECT_GE(statistics.picard_iterations, 1u);  // fallbacks that did reduce the residual
  EXPECT_GE(statistics.rejected_newton_steps, statistics.picard_iterations);
  for (std::size_t k = 1; k < history.size(); ++k) EXPECT_LE(history[k], history[k - 1]) << "iteration " << k;
}

// Geometries that cannot be meshed are refused before any work.
TEST(Hopper, RejectsImpossibleGeometries) {
  bc::HopperSettings s = coarse_silo();
  s.orifice_width = s.width;
  EXPECT_THROW(bc::run_hopper(s, glass_beads(coarse_silo())), std::invalid_argument);
  s = coarse_silo();
  s.half_angle = 10.0;  // a wedge (width - D) / (2 tan 10 deg) = 11 D high under a top 7.5 D up
  EXPECT_THROW(bc::run_hopper(s, glass_beads(s)), std::invalid_argument);
}

// Friction walls keep the mass balance (u . n = 0 on the walls: the no-normal-flux constraints) and the mirror
// symmetry. Limits of the wall law: a wall far rougher than any friction the material reaches (mu_w = 10 >
// mu_2 = 0.64) holds it, creeping only at the slip scale u_r (7e-5 m/s against 0.4 m/s at the orifice), so W
// is the no-slip W to a few 1e-4 (measured 1e-5). A smooth bottom (mu_w = 0.1 < mu_s) has no dead zones: the
// material slides along it into the orifice and enters with a horizontal velocity, so the jet contracts as a
// liquid's does at a sharp-edged slot, while the dead zones of the rough bottom form a funnel that turns the
// flow downwards before the orifice. W drops (measured by 10.5%), but not below the free-streamline
// contraction pi / (pi + 2) = 0.61 of an inviscid liquid through a slot in a flat wall (Kirchhoff).
TEST(Hopper, CoulombWallsHoldLikeNoSlipWhenRoughAndContractTheJetWhenSmooth) {
  bc::HopperSettings s = coarse_silo();
  const bc::HopperResult no_slip = bc::run_hopper(s, glass_beads(s));
  s.wall_friction = friction_walls(s, 10.0);
  const bc::HopperResult rough = bc::run_hopper(s, glass_beads(s));
  s.wall_friction = friction_walls(s, 0.1);
  const bc::HopperResult smooth = bc::run_hopper(s, glass_beads(s));
  std::printf("W no-slip %.6g, mu_w = 10: %.6g (ratio %.5f), mu_w = 0.1: %.6g (ratio %.5f) kg/(m s); "
              "asymmetry %.1e, mass balance %.1e\n",
              no_slip.discharge_rate, rough.discharge_rate, rough.discharge_rate / no_slip.discharge_rate,
              smooth.discharge_rate, smooth.discharge_rate / no_slip.discharge_rate, smooth.velocity_asymmetry,
              smooth.inflow_rate / smooth.discharge_rate - 1.0);
  for (const bc::HopperResult* r : {&rough, &smooth}) {
    EXPECT_NEAR(r->inflow_rate / r->discharge_rate, 1.0, 1e-8);
    EXPECT_LT(r->velocity_asymmetry, 1e-8);
  }
  EXPECT_NEAR(rough.discharge_rate / no_slip.discharge_rate, 1.0, 5e-4);
  EXPECT_LT(smooth.discharge_rate / no_slip.discharge_rate, 0.97);
  EXPECT_GT(smooth.discharge_rate / no_slip.discharge_rate, std::numbers::pi / (std::numbers::pi + 2.0));
}

// The 3D silo from the same code: a square section 3 D wide, the top 4 D up, a D x D orifice, cells D/2 (no
// extra refinement at the rim, 9000 unknowns): mass balance and mirror symmetry as in 2D, and
// W = C rho_b sqrt(g) D^{5/2} with C of order one (measured 0.73; Beverloo's C ~ 0.58 for round orifices of
// diameter D, whose area is pi/4 of this square's).
TEST(Hopper, ThreeDimensionalSquareSiloConservesMassAndIsSymmetric) {
  bc::HopperSettings s = coarse_silo();
  s.dimension = 3;
  s.width = 3.0 * s.orifice_width;
  s.height = 4.0 * s.orifice_width;
  s.orifice_refinement = 0;
  const bc::HopperResult r = bc::run_hopper(s, glass_beads(s));
  const double C = r.discharge_rate /
                   (s.solid_fraction * s.grains.density * std::sqrt(s.gravity) * std::pow(s.orifice_width, 2.5));
  std::printf("3D: W = %.6g kg/s, C = %.4f, inflow %.6g, asymmetry %.2e, %zu dofs, %u Picard + %u Newton, %.1f s\n",
              r.discharge_rate, C, r.inflow_rate, r.velocity_asymmetry, r.dofs, r.solver.picard_iterations,
              r.solver.newton_iterations, r.solve_seconds);
  EXPECT_NEAR(r.inflow_rate / r.discharge_rate, 1.0, 1e-8);
  EXPECT_LT(r.velocity_asymmetry, 1e-8);
  EXPECT_GT(C, 0.2);
  EXPECT_LT(C, 2.0);
}

// Adaptive refinement (Kelly's indicator of the jumps of the velocity gradient): one step that refines 30% of the
// cells of the coarse silo must move W towards the W of the uniformly refined mesh (4 times the cells) while
// using fewer cells than it. Refining where the strain rate does not vary (the quiet top of the silo) would
// leave W where it was. Measured: coarse 17.473 (216 cells), adaptive 17.741 (408), uniform 17.749 (675): the
// adaptive step closes 97% of the gap with 60% of the cells; the test asks for half of it.
TEST(Hopper, AdaptiveRefinementMovesTowardsTheUniformlyRefinedDischargeWithFewerCells) {
  const bc::HopperSettings coarse = coarse_silo();
  bc::HopperSettings uniform = coarse, adaptive = coarse;
  uniform.refinement = 1;
  adaptive.adaptive_refinement_steps = 1;
  const bc::HopperResult r_coarse = bc::run_hopper(coarse, glass_beads(coarse));
  const bc::HopperResult r_uniform = bc::run_hopper(uniform, glass_beads(uniform));
  const bc::HopperResult r_adaptive = bc::run_hopper(adaptive, glass_beads(adaptive));
  std::printf("W coarse %.6g (%u cells), adaptive %.6g (%u cells), uniform %.6g (%u cells) kg/(m s)\n",
              r_coarse.discharge_rate, r_coarse.cells, r_adaptive.discharge_rate, r_adaptive.cells,
              r_uniform.discharge_rate, r_uniform.cells);
  EXPECT_LT(r_adaptive.cells, r_uniform.cells);
  EXPECT_LT(std::abs(r_adaptive.discharge_rate - r_uniform.discharge_rate),
            0.5 * std::abs(r_coarse.discharge_rate - r_uniform.discharge_rate));
  EXPECT_NEAR(r_adaptive.inflow_rate / r_adaptive.discharge_rate, 1.0, 1e-8);
}

// The iterative solver where the pressure mass matrix fails. The silo of hopper.prm (width 5 D, top 10 D up, the
// orifice rim graded three times; 3160 unknowns) with gamma_r = 1e-2 sqrt(g/d) and p_min = 1e-3 rho_b g D: the
// converged state spans a viscosity contrast of 3.7e3 over the cells. Measured: with M_p(1/eta) for the Schur
// complement (the former preconditioner) FGMRES does not converge in 1000 iterations in the first Picard solve;
// with the weighted BFBT it gets through 3 Picard and 1 Newton solves and then fails likewise; the weighted BFBT
// with one continuation stage at 10 times the regularisation converges (4 Picard + 10 Newton iterations, at
// most 439 FGMRES iterations a solve). The state must be the direct solver's: W to 1e-7 (both solves stop at a
// relative residual of 1e-9), and the mass balance of the Q2-Q1 solution to 1e-8 as above.
TEST(Hopper, IterativeSolveWithWeightedBfbtAndContinuationMatchesTheDirectSolve) {
  bc::HopperSettings s = coarse_silo();
  s.height = 10.0 * s.orifice_width;
  s.orifice_refinement = 3;
  const bc::Regularization regularization{1e-2 * std::sqrt(s.gravity / s.grains.diameter),
                                          1e-3 * s.solid_fraction * s.grains.density * s.gravity * s.orifice_width};
  const bc::MuOfIRheology law(bagnold::fitting::jop_forterre_pouliquen_2006(), s.grains, regularization,
                              bc::PartialRegularization{});
  const bc::HopperResult direct = bc::run_hopper(s, law);
  s.solver.linear_solver = bc::LinearSolver::iterative;
  s.solver.schur_complement = bc::SchurComplementApproximation::weighted_bfbt;
  s.solver.continuation_factor = 10.0;
  const bc::HopperResult iterative = bc::run_hopper(s, law);
  std::printf("W direct %.10g, iterative %.10g kg/(m s); %u continuation stages, %u Picard + %u Newton, %u FGMRES "
              "iterations, mass balance %.1e\n",
              direct.discharge_rate, iterative.discharge_rate, iterative.solver.continuation_stages,
              iterative.solver.picard_iterations, iterative.solver.newton_iterations, iterative.solver.linear_iterations,
              iterative.inflow_rate / iterative.discharge_rate - 1.0);
  ASSERT_TRUE(iterative.solver.converged);
  EXPECT_EQ(iterative.solver.continuation_stages, 2u);
  EXPECT_TRUE(std::isfinite(iterative.discharge_rate));
  EXPECT_GT(iterative.discharge_rate, 0.0);
  EXPECT_NEAR(iterative.inflow_rate / iterative.discharge_rate, 1.0, 1e-8);
  EXPECT_NEAR(iterative.discharge_rate / direct.discharge_rate, 1.0, 1e-7);
}

// The iterative solver on the convective hopper at the default regularisation, without continuation: the silo of
// hopper.prm at Refinement 0 (3160 unknowns), whose Picard and Newton systems span viscosities of 1e7-1e8 between
// quadrature points, with cell Peclet numbers rho |u| h / (2 eta) up to 1e4 at the orifice and its rim. There the
// velocity block is convection-dominated and non-symmetric, and the V-cycle with ML's default Chebyshev smoother
// (tuned to a real, positive spectrum) amplified instead of damping: FGMRES needed up to 833 iterations a system
// even with continuation in the regularisation, and without it did not converge in 1000 in the fifth Picard
// system. With the ILU(2) smoother (velocity_block_preconditioner.h) the solve takes at most 41 a system
// (measured); the bound of 100 leaves room for other partitions of the AMG, not for the former smoother. The
// converged state must be the direct solver's: W to 1e-8 (both stop at a relative residual of 1e-9).
TEST(Hopper, IterativeSolveOfTheConvectiveSiloNeedsTensOfFgmresIterationsPerSystem) {
  bc::HopperSettings s = coarse_silo();
  s.height = 10.0 * s.orifice_width;
  s.orifice_refinement = 3;
  const bc::MuOfIRheology law = glass_beads(s);
  const bc::HopperResult direct = bc::run_hopper(s, law);
  s.solver.linear_solver = bc::LinearSolver::iterative;
  s.solver.schur_complement = bc::SchurComplementApproximation::weighted_bfbt;
  const bc::HopperResult iterative = bc::run_hopper(s, law);
  const std::vector<unsigned int>& per_system = iterative.solver.linear_iteration_history;
  ASSERT_FALSE(per_system.empty());
  const unsigned int most = *std::max_element(per_system.begin(), per_system.end());
  std::printf("W direct %.10g, iterative %.10g kg/(m s); %u Picard + %u Newton, %zu linear systems, %u FGMRES "
              "iterations, at most %u a system\n",
              direct.discharge_rate, iterative.discharge_rate, iterative.solver.picard_iterations,
              iterative.solver.newton_iterations, per_system.size(), iterative.solver.linear_iterations, most);
  ASSERT_TRUE(iterative.solver.converged);
  EXPECT_LE(most, 100u);
  EXPECT_NEAR(iterative.discharge_rate / direct.discharge_rate, 1.0, 1e-8);
}
