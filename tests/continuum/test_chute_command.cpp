// `bagnold chute` end to end through the command function: a fitted closure.json drives the rheology, the
// run warns once about states outside the closure's range, and summary.h5 holds the profile, the summary,
// the solver statistics, the validity counts and the provenance.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "bagnold/fitting/closure_file.h"
#include "chute_command.h"

namespace fs = std::filesystem;

namespace {

std::vector<double> read_dataset(hid_t file, const std::string& path) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(set, 0) << path;
  if (set < 0) return {};
  const hid_t space = H5Dget_space(set);
  std::vector<double> values(std::max<hssize_t>(H5Sget_simple_extent_npoints(space), 0));
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Sclose(space);
  H5Dclose(set);
  return values;
}

bool has_attribute(hid_t file, const std::string& name) { return H5Aexists(file, name.c_str()) > 0; }

}  // namespace

TEST(ChuteCommand, FittedClosureRunWritesSummary) {
  const fs::path work = fs::temp_directory_path() / "bagnold_test_chute_command";
  fs::remove_all(work);
  fs::create_directories(work);

  bagnold::fitting::Closure closure;
  closure.law = "mu-of-I";
  closure.parameter_order = {"mu_s", "mu_2", "I_0"};
  closure.parameters = {{"mu_s", {0.40, 0.01}}, {"mu_2", {0.70, 0.02}}, {"I_0", {0.30, 0.02}}};
  closure.covariance = {{1e-4, 0, 0}, {0, 4e-4, 0}, {0, 0, 4e-4}};
  closure.validity = {{"inertial_number", {0.2, 0.5}}};
  closure.constants = {{"diameter", 1e-3}, {"density", 2500.0}};
  closure.points = 8;
  bagnold::fitting::write_closure(closure, work / "closure.json");
  std::ofstream(work / "run.prm") << "subsection Rheology\n  set Law = closure\n  set Closure file = "
                                  << (work / "closure.json").string() << "\nend\nsubsection Mesh\n  set Refinement = 3\nend\n";

  testing::internal::CaptureStderr();
  const int rc = bagnold::app::chute_command({(work / "run.prm").string(), "--output", (work / "out").string()},
                                             "bagnold chute run.prm");
  const std::string messages = testing::internal::GetCapturedStderr();
  ASSERT_EQ(rc, 0) << messages;
  EXPECT_NE(messages.find("outside the closure's validity range"), std::string::npos) << messages;

  const hid_t file = H5Fopen((work / "out" / "summary.h5").string().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const std::vector<double> z = read_dataset(file, "/profile/z"), u = read_dataset(file, "/profile/velocity");
  ASSERT_EQ(z.size(), 2u * 8u + 1u);
  ASSERT_EQ(u.size(), z.size());
  EXPECT_DOUBLE_EQ(z.back(), 0.01);
  EXPECT_DOUBLE_EQ(read_dataset(file, "/summary/surface_velocity").at(0), u.back());

  const double tan_theta = std::tan(25.0 * std::numbers::pi / 180.0);
  const double I_b = 0.30 * (tan_theta - 0.40) / (0.70 - tan_theta);
  EXPECT_NEAR(read_dataset(file, "/summary/bagnold_inertial_number").at(0), I_b, 1e-10);
  EXPECT_NEAR(u.back() / read_dataset(file, "/summary/exact_surface_velocity").at(0), 1.0, 2e-3);
  EXPECT_GT(read_dataset(file, "/summary/flow_rate").at(0), 0.0);
  EXPECT_EQ(read_dataset(file, "/solver/converged").at(0), 1.0);
  EXPECT_GT(read_dataset(file, "/solver/newton_iterations").at(0), 0.0);
  EXPECT_LT(read_dataset(file, "/solver/relative_residual").at(0), 1e-9);
  EXPECT_EQ(read_dataset(file, "/validity/points_outside_validity").at(0),
            read_dataset(file, "/validity/quadrature_points").at(0));  // I_b = 0.085 < 0.2 everywhere
  for (const char* a : {"code_version", "git_hash", "parameters", "command_line", "rheology"})
    EXPECT_TRUE(has_attribute(file, a)) << a;
  H5Fclose(file);
  EXPECT_TRUE(fs::exists(work / "out" / "chute.vtu"));
  EXPECT_TRUE(fs::exists(work / "out" / "chute.pvd"));
  fs::remove_all(work);
}
