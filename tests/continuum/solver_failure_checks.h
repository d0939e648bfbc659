#pragma once
// The failure path every continuum scene shares: with too few iterations the solver throws a
// NonlinearSolverFailure whose message carries the residual history, and the scene writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "bagnold/continuum/nonlinear_solver_control.h"

namespace bagnold::test {

// Runs run(settings) with 3 iterations allowed and the output in a fresh folder named after `scene`.
template <class Settings, class Run>
void expect_non_convergence_reported_and_nothing_written(Settings s, const std::string& scene, Run&& run) {
  s.solver.max_iterations = 3;
  s.output_directory = (std::filesystem::temp_directory_path() / ("bagnold_test_" + scene + "_failure")).string();
  std::filesystem::remove_all(s.output_directory);
  std::filesystem::create_directories(s.output_directory);
  try {
    run(s);
    FAIL() << "three iterations cannot converge";
  } catch (const continuum::NonlinearSolverFailure& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("did not converge"), std::string::npos) << what;
    EXPECT_NE(what.find("residual history: 0: "), std::string::npos) << what;
    EXPECT_EQ(e.statistics().residual_history.size(), 4u);
    EXPECT_FALSE(e.statistics().converged);
    EXPECT_GT(e.statistics().relative_residual(), s.solver.tolerance);
  }
  EXPECT_TRUE(std::filesystem::is_empty(s.output_directory));
  std::filesystem::remove_all(s.output_directory);
}

}  // namespace bagnold::test
