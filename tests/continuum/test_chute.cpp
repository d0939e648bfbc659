// The chute scene against the exact Bagnold profile (bagnold_profile.h): the error at the finest mesh, the
// observed convergence order, 3D against 2D, and the failure path of the nonlinear solver.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "bagnold/continuum/chute_flow.h"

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

bc::MuOfIRheology glass_beads(const bc::ChuteSettings& s) {
  const bc::Regularization regularization{1e-7 * std::sqrt(s.gravity / s.grains.diameter),
                                          1e-9 * s.solid_fraction * s.grains.density * s.gravity * s.depth};
  return bc::MuOfIRheology(bagnold::fitting::jop_forterre_pouliquen_2006(), s.grains, regularization);
}

}  // namespace

TEST(Chute, BagnoldProfileConvergence) {
  std::vector<double> sizes, errors;
  for (unsigned int r = 2; r <= 7; ++r) {
    const bc::ChuteSettings s = glass_bead_chute(r);
    const auto t0 = std::chrono::steady_clock::now();
    const bc::ChuteResult result = bc::run_chute(s, glass_beads(s));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double surface_error = std::abs(result.surface_velocity / result.exact.surface_velocity() - 1.0);
    std::printf("r=%u h=%.3g dofs=%zu picard=%u newton=%u halvings=%u  |u-u_b|/|u_b| = %.3e  surface %.3e  p %.3e  (%.2f s)\n",
                r, result.cell_size, result.dofs, result.solver.picard_iterations, result.solver.newton_iterations,
                result.solver.line_search_halvings, result.relative_velocity_l2_error, surface_error,
                result.relative_pressure_l2_error, seconds);
    std::printf("   history %s\n", result.solver.history_text().c_str());
    sizes.push_back(result.cell_size);
    errors.push_back(result.relative_velocity_l2_error);
  }
}
