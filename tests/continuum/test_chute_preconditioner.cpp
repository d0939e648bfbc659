// The iterative solver's block preconditioner on the chute: the FGMRES iterations per linear system must not
// grow with the mesh beyond what the velocity block's AMG V-cycle allows (studies/performance/README.md,
// "Why the iterations grow").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "bagnold/continuum/chute_flow.h"
#include "../support/mpi_environment.h"

namespace bc = bagnold::continuum;

namespace {

struct IterationsPerSystem {
  double median = 0.0;
  unsigned int largest = 0;
};

// The glass-bead chute of studies/continuum/chute.prm with the command's default regularisation, 2^r square
// cells across the depth and as many along the period (period = depth), solved iteratively with the command's
// default preconditioner (AMG on the velocity block, 1/eta pressure mass matrix).
IterationsPerSystem chute_iterations(unsigned int refinement) {
  bc::ChuteSettings s;
  s.grains = {0.53e-3, 2450.0};
  s.refinement = refinement;
  s.periodic_cells = 1u << refinement;
  s.solver.linear_solver = bc::LinearSolver::iterative;
  const bc::Regularization regularization{1e-3 * std::sqrt(s.gravity / s.grains.diameter),
                                          1e-4 * s.solid_fraction * s.grains.density * s.gravity * s.depth};
  const bc::MuOfIRheology law(bagnold::fitting::jop_forterre_pouliquen_2006(), s.grains, regularization,
                              std::nullopt, std::nullopt);
  const bc::ChuteResult result = bc::run_chute(s, law);
  std::vector<unsigned int> h = result.solver.linear_iteration_history;
  std::sort(h.begin(), h.end());
  IterationsPerSystem it;
  it.median = h.size() % 2 ? h[h.size() / 2] : 0.5 * (h[h.size() / 2 - 1] + h[h.size() / 2]);
  it.largest = h.back();
  std::printf("r = %u: %zu dofs, %zu linear systems, FGMRES per system median %g, largest %u\n", refinement,
              result.dofs, h.size(), it.median, it.largest);
  return it;
}

}  // namespace

// Why the counts can grow at all: with an exact solve of the velocity block the chute's systems take 1-2
// iterations at every mesh (the flow is uniform along the slope), so every further iteration is the AMG
// V-cycle's error. Measured (2467 and 9539 unknowns): median
// 29 -> 30, largest (the Newton systems) 64 -> 79. Bounds: the measured growth with margin (ratios 1.03 and
// 1.23 -> 1.2 and 1.5) and the measured counts at r = 5 plus 20%. Broken on purpose, a scalar near-null space
// for the AMG (the constant vector instead of the two translations) gives 70 -> 174.5, one Chebyshev sweep
// instead of two 45 / 136 at r = 5; both fail.
TEST(ChutePreconditioner, IterationsPerSystemStayBoundedUnderRefinement) {
  const IterationsPerSystem coarse = chute_iterations(4), fine = chute_iterations(5);
  EXPECT_LE(fine.median, 1.2 * coarse.median);
  EXPECT_LE(fine.largest, 1.5 * coarse.largest);
  EXPECT_LE(fine.median, 36.0);
  EXPECT_LE(fine.largest, 95u);
}
