// The chute scene against the exact Bagnold profile (bagnold_profile.h): the error at the finest mesh and the
// observed convergence order, 3D against 2D, validity flags, and the failure path of the nonlinear solver.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bagnold/continuum/chute_flow.h"
#include "../support/mpi_environment.h"
#include "solver_failure_checks.h"

namespace bc = bagnold::continuum;

namespace {

// Glass beads of Jop et al. (2006) on a 25 degree slope, 19 grains deep: I_b = 0.13, inside the well-posed
// window of the curve, and a surface velocity of about 0.4 m/s.
bc::ChuteSettings glass_bead_chute(unsigned int refinement, unsigned int dimension = 2) {
  bc::ChuteSettings s;
  s.dimension = dimension;
  s.inclination = 25.0;
  s.depth = 0.01;
  s.solid_fraction = 0.6;
  s.grains = {0.53e-3, 2450.0};
  s.refinement = refinement;
  return s;
}

// The regularisation in the units of the command's parameters: gamma_r in sqrt(g/d), p_min in phi rho_s g h.
bc::MuOfIRheology glass_beads(const bc::ChuteSettings& s, double strain_rate_factor = 1e-3,
                              double pressure_factor = 1e-4,
                              std::optional<bagnold::fitting::ValidityRange> validity = std::nullopt) {
  const bc::Regularization regularization{strain_rate_factor * std::sqrt(s.gravity / s.grains.diameter),
                                          pressure_factor * s.solid_fraction * s.grains.density * s.gravity * s.depth};
  return bc::MuOfIRheology(bagnold::fitting::jop_forterre_pouliquen_2006(), s.grains, regularization, std::nullopt,
                           validity);
}

double largest_relative_profile_error(const bc::ChuteResult& r) {
  double e = 0.0;
  for (std::size_t k = 1; k < r.z.size(); ++k)
    e = std::max(e, std::abs(r.velocity[k] / r.exact_velocity[k] - 1.0));
  return e;
}

}  // namespace

// With the regularisation made negligible (gamma_r = 1e-7 sqrt(g/d), p_min = 1e-9 phi rho_s g h) the error is
// the discretisation error alone. u ~ (h - z)^{3/2} at the free surface lies just outside H^2, so Q2 cannot give
// its smooth-solution order 3: the interpolation error of a (h-z)^{3/2} profile is O(h^{3/2}) in the top cell,
// which gives order 2 in L2 over the depth and order 3/2 at the surface. Measured (r = 2..7):
// L2 6.1e-4 ... 6.0e-7 (order 2.00), surface 1.8e-3 ... 9.9e-6 (order 1.50).
TEST(Chute, BagnoldProfileConvergesAtTheOrderOfTheSurfaceSingularity) {
  std::vector<double> sizes, l2_errors, surface_errors;
  for (unsigned int r = 2; r <= 7; ++r) {
    const bc::ChuteSettings s = glass_bead_chute(r);
    const bc::ChuteResult result = bc::run_chute(s, glass_beads(s, 1e-7, 1e-9));
    sizes.push_back(result.cell_size);
    l2_errors.push_back(result.relative_velocity_l2_error);
    surface_errors.push_back(std::abs(result.surface_velocity / result.exact.surface_velocity() - 1.0));
    EXPECT_LT(result.relative_pressure_l2_error, 1e-12) << "the pressure is lithostatic, linear in z, so exact in Q1";
    std::printf("h = %9.3e m  dofs %5zu  Picard %2u  Newton %u  |u_h - u|/|u| = %.3e  surface error %.3e\n",
                result.cell_size, result.dofs, result.solver.picard_iterations, result.solver.newton_iterations,
                l2_errors.back(), surface_errors.back());
  }
  for (std::size_t k = 1; k < sizes.size(); ++k) {
    const double l2_order = std::log(l2_errors[k - 1] / l2_errors[k]) / std::log(sizes[k - 1] / sizes[k]);
    const double surface_order =
        std::log(surface_errors[k - 1] / surface_errors[k]) / std::log(sizes[k - 1] / sizes[k]);
    std::printf("observed order h = %9.3e: L2 %.3f  surface %.3f\n", sizes[k], l2_order, surface_order);
    EXPECT_NEAR(l2_order, 2.0, 0.1);
    if (k >= 2) {
      EXPECT_NEAR(surface_order, 1.5, 0.15);
    }
  }
  EXPECT_LT(l2_errors.back(), 1e-5);
  EXPECT_LT(surface_errors.back(), 1e-4);
}

// The regularisation the command uses by default costs less than 1e-4 of the profile: at 32 cells across the
// depth the whole profile is within 1% (measured: L2 3.6e-5, surface 1.3e-4).
TEST(Chute, DefaultRegularisationKeepsTheProfileWithinOnePercent) {
  const bc::ChuteSettings s = glass_bead_chute(5);
  const bc::ChuteResult result = bc::run_chute(s, glass_beads(s));
  EXPECT_NEAR(result.exact.inertial_number, 0.279 * (std::tan(25.0 * M_PI / 180) - 0.38186) /
                                                (0.64347 - std::tan(25.0 * M_PI / 180)), 1e-10);
  EXPECT_LT(largest_relative_profile_error(result), 0.01);
  EXPECT_LT(result.relative_velocity_l2_error, 1e-3);
  EXPECT_LT(std::abs(result.surface_velocity / result.exact.surface_velocity() - 1.0), 1e-3);
  EXPECT_EQ(result.points_ill_posed, 0u) << "I_b = 0.13 lies inside the well-posed window";
  EXPECT_EQ(result.points_outside_validity, 0u) << "the built-in law has no validity range";
}

// The discrete 3D problem is the 2D one extruded across the slope, and the solution is uniform across it, so
// the two must agree to solver tolerance on the same depth mesh.
TEST(Chute, ThreeDimensionalChuteEqualsTheTwoDimensionalOne) {
  const bc::ChuteSettings s2 = glass_bead_chute(3, 2), s3 = glass_bead_chute(3, 3);
  const bc::ChuteResult r2 = bc::run_chute(s2, glass_beads(s2)), r3 = bc::run_chute(s3, glass_beads(s3));
  EXPECT_NEAR(r3.surface_velocity / r2.surface_velocity, 1.0, 1e-8);
  EXPECT_NEAR(r3.relative_velocity_l2_error, r2.relative_velocity_l2_error, 1e-7);
  EXPECT_LT(largest_relative_profile_error(r3), 0.01);
  EXPECT_GT(r3.dofs, r2.dofs);
}

// FGMRES with AMG on the velocity block and the 1/eta pressure mass matrix reaches the same solution as the
// direct solver (to the nonlinear tolerance), in 2D and 3D.
TEST(Chute, IterativeLinearSolverAgreesWithTheDirectOne) {
  for (unsigned int dimension : {2u, 3u}) {
    bc::ChuteSettings s = glass_bead_chute(dimension == 2 ? 5 : 3, dimension);
    const bc::ChuteResult direct = bc::run_chute(s, glass_beads(s));
    s.solver.linear_solver = bc::LinearSolver::iterative;
    const bc::ChuteResult iterative = bc::run_chute(s, glass_beads(s));
    std::printf("%uD: %zu dofs, %u FGMRES iterations over %u linear solves, direct %.2f s, iterative %.2f s\n",
                dimension, iterative.dofs, iterative.solver.linear_iterations,
                iterative.solver.picard_iterations + iterative.solver.newton_iterations + 1, direct.solve_seconds,
                iterative.solve_seconds);
    EXPECT_NEAR(iterative.surface_velocity / direct.surface_velocity, 1.0, 1e-7);
    EXPECT_GT(iterative.solver.linear_iterations, 0u);
  }
}

// Start-up from rest under the lithostatic pressure: at first the whole layer yields at mu ~ mu_s and
// accelerates at g (sin(theta) - mu_s cos(theta)) (0.75 m/s^2 here), then the flow relaxes onto the steady
// Bagnold profile.
TEST(Chute, StartupFromRestApproachesTheBagnoldProfile) {
  bc::ChuteSettings s = glass_bead_chute(4);
  const bc::ChuteResult steady = bc::run_chute(s, glass_beads(s));
  s.startup = {0.01, 4.0};
  const bc::ChuteResult result = bc::run_chute(s, glass_beads(s));
  for (std::size_t k = 0; k < result.times.size(); k += 50)
    std::printf("t = %5.2f s  u_surface / u_steady = %.4f\n", result.times[k],
                result.surface_velocity_history[k] / steady.surface_velocity);
  std::printf("%u Picard + %u Newton iterations over %zu steps, %.2f s\n", result.solver.picard_iterations,
              result.solver.newton_iterations, result.times.size(), result.solve_seconds);
  ASSERT_EQ(result.times.size(), 400u);
  EXPECT_NEAR(result.times.back(), 4.0, 1e-12);
  EXPECT_GT(result.surface_velocity_history.front(), 0.0);
  EXPECT_LT(result.surface_velocity_history.front(), 0.05 * steady.surface_velocity);
  for (std::size_t k = 1; k < result.times.size(); ++k)
    EXPECT_GT(result.surface_velocity_history[k], result.surface_velocity_history[k - 1]) << "t = " << result.times[k];
  // Measured: 0.9991 of the steady value at t = 4 s, the gap shrinking by e about every 0.6 s.
  EXPECT_NEAR(result.surface_velocity / steady.surface_velocity, 1.0, 2e-3);
  EXPECT_LT(result.surface_velocity, steady.surface_velocity);
}

// A closure fitted on 0.2 <= I <= 0.5 used at I_b = 0.13 is used outside its data everywhere: every quadrature
// point is counted.
TEST(Chute, StatesOutsideTheClosureRangeAreCounted) {
  const bc::ChuteSettings s = glass_bead_chute(2);
  const bc::ChuteResult result = bc::run_chute(s, glass_beads(s, 1e-3, 1e-4, bagnold::fitting::ValidityRange{0.2, 0.5}));
  EXPECT_GT(result.quadrature_points, 0u);
  EXPECT_EQ(result.points_outside_validity, result.quadrature_points);
  EXPECT_LT(result.max_inertial_number, 0.2);
}

// The Bagnold profile holds for any increasing mu(I) with I_b = mu^{-1}(tan theta); on the Barker-Gray curve
// (mu_inf = 0.05 shifts I_b) the solver must reproduce it as well as on the standard one.
TEST(Chute, BarkerGrayCurveReproducesItsOwnBagnoldProfile) {
  const bc::ChuteSettings s = glass_bead_chute(5);
  const bc::Regularization regularization{1e-3 * std::sqrt(s.gravity / s.grains.diameter),
                                          1e-4 * s.solid_fraction * s.grains.density * s.gravity * s.depth};
  const bc::MuOfIRheology rheology(bagnold::fitting::jop_forterre_pouliquen_2006(), s.grains, regularization,
                                   bc::PartialRegularization{});
  const bc::ChuteResult result = bc::run_chute(s, rheology);
  const bc::ChuteResult standard = bc::run_chute(s, glass_beads(s));
  EXPECT_LT(result.exact.inertial_number, standard.exact.inertial_number);
  EXPECT_LT(largest_relative_profile_error(result), 0.01);
  EXPECT_LT(result.relative_velocity_l2_error, 1e-3);
}

// Too few iterations: the solver says so, with the residual history, and writes nothing.
TEST(Chute, NonConvergenceReportsTheResidualHistoryAndWritesNothing) {
  bagnold::test::expect_non_convergence_reported_and_nothing_written(
      glass_bead_chute(3), "chute", [](const auto& s) { bc::run_chute(s, glass_beads(s)); });
}

// Below the angle of repose (tan theta < mu_s) no steady flow exists.
TEST(Chute, NoSteadyFlowBelowTheStaticFrictionAngle) {
  bc::ChuteSettings s = glass_bead_chute(2);
  s.inclination = 15.0;
  EXPECT_THROW(bc::run_chute(s, glass_beads(s)), std::domain_error);
}

// VTU and PVD are written after a converged solve.
TEST(Chute, WritesVtuAndPvd) {
  bc::ChuteSettings s = glass_bead_chute(2);
  s.output_directory = (std::filesystem::temp_directory_path() / "bagnold_test_chute_output").string();
  std::filesystem::create_directories(s.output_directory);
  const bc::ChuteResult result = bc::run_chute(s, glass_beads(s));
  ASSERT_EQ(result.output_files.size(), 2u);
  for (const std::string& f : result.output_files) EXPECT_GT(std::filesystem::file_size(f), 100u) << f;
  std::filesystem::remove_all(s.output_directory);
}
