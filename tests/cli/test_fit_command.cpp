// `bagnold fit` end to end: synthetic sweep.h5 and sweep.csv written here in the sweep's format,
// fitted by the executable; closure.json read back and checked against the truth, provenance,
// exit codes and messages of bad input. Also the pieces: SHA-256 and the HDF5 table reader.
#include <algorithm>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "bagnold/fitting/closure_file.h"
#include "bagnold/fitting/fit.h"
#include "../support/synthetic_sweep.h"
#include "hdf5_file.h"
#include "sha256.h"
#include "sweep_table_reader.h"

namespace fs = std::filesystem;
namespace bf = bagnold::fitting;
using bagnold::test::along;
using bagnold::test::logspace;

namespace {

// One folder per test, so that ctest -j runs them side by side.
fs::path work_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  return fs::temp_directory_path() / ("bagnold_test_fit_command_" + std::string(info ? info->name() : "none"));
}

struct CommandResult {
  int code;
  std::string out;  // stdout and stderr
};

CommandResult run_bagnold(const std::string& args) {
  const fs::path log = work_dir() / "log.txt";
  const std::string cmd = "cd \"" + work_dir().string() + "\" && \"" BAGNOLD_EXE "\" " + args + " > \"" +
                          log.string() + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  return {WEXITSTATUS(status), s.str()};
}

void write_hdf5_sweep(const bf::DataTable& t, const fs::path& path) {
  bagnold::app::Hdf5File f(path.string());
  for (std::size_t k = 0; k < t.names.size(); ++k) {
    const std::string p = "/points/" + t.names[k];
    f.write(p, t.columns[k], t.units.count(t.names[k]) ? t.units.at(t.names[k]) : "1");
    f.attribute(p, "description", "synthetic " + t.names[k]);
  }
  f.attribute("/", "code_version", "0.1.0-test");
  f.attribute("/", "git_hash", "feedc0de");
  f.attribute("/", "sweep_parameters", "subsection Sweep\nend\n");
  f.close();
}

bf::DataTable mu_sweep() {
  const auto law = bf::make_law({"mu-of-I"});
  std::mt19937_64 rng(11);
  bf::DataTable t = bagnold::test::synthetic_table(*law, {0.38, 0.64, 0.279}, along("inertial_number", logspace(1e-3, 0.5, 16)),
                                                   [](double) { return 0.005; }, rng);
  t.units["diameter"] = "m";
  return t;
}

class FitCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(work_dir());
    fs::create_directories(work_dir());
  }
};

}  // namespace

TEST(Sha256, KnownVectors) {
  using bagnold::app::sha256_hex;
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST_F(FitCommand, Hdf5TableReadsBack) {
  const bf::DataTable t = mu_sweep();
  write_hdf5_sweep(t, work_dir() / "sweep.h5");
  {  // A text column, as the error message of failed points might be stored: set aside, not fatal.
    const hid_t file = H5Fopen((work_dir() / "sweep.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, 8);
    const hsize_t n = t.rows();
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t set = H5Dcreate2(file, "/points/error", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const std::vector<char> text(8 * n, 'x');
    H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data());
    H5Dclose(set);
    H5Sclose(space);
    H5Tclose(type);
    H5Fclose(file);
  }
  const bf::DataTable back = bagnold::app::read_sweep_table(work_dir() / "sweep.h5");
  ASSERT_EQ(back.rows(), t.rows());
  EXPECT_EQ(back.non_numeric.count("error"), 1u);
  EXPECT_FALSE(back.has("error"));
  for (std::size_t k = 0; k < t.names.size(); ++k) EXPECT_EQ(back.column(t.names[k]), t.columns[k]) << t.names[k];
  EXPECT_EQ(back.units.at("diameter"), "m");
  EXPECT_EQ(back.attributes.at("git_hash"), "feedc0de");
  bagnold::app::Hdf5File(work_dir().string() + "/empty.h5").close();
  try {
    bagnold::app::read_sweep_table(work_dir() / "empty.h5");
    FAIL() << "no error";
  } catch (const bf::FitInputError& e) {
    EXPECT_NE(std::string(e.what()).find("no group /points"), std::string::npos) << e.what();
  }
}

TEST_F(FitCommand, MuOfIFromSweepH5) {
  write_hdf5_sweep(mu_sweep(), work_dir() / "sweep.h5");
  std::ofstream(work_dir() / "fit.prm") << "subsection Fit\n  set Sweep file = sweep.h5\n  set Law = mu-of-I\n"
                                           "  set Bootstrap samples = 100\nend\n";
  CommandResult r = run_bagnold("fit fit.prm");
  ASSERT_EQ(r.code, 0) << r.out;
  const bf::Closure c = bf::read_closure(work_dir() / "fit" / "closure.json");
  EXPECT_EQ(c.law, "mu-of-I");
  EXPECT_EQ(c.parameter_order, (std::vector<std::string>{"mu_s", "mu_2", "I_0"}));
  const std::vector<double> truth = {0.38, 0.64, 0.279};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& p = c.parameters.at(c.parameter_order[k]);
    EXPECT_LT(std::abs(p.value - truth[k]), 3 * p.standard_error) << c.parameter_order[k];
    EXPECT_GT(p.bootstrap_standard_error, 0.0);
  }
  EXPECT_EQ(c.points, 16);
  EXPECT_EQ(c.covariance.size(), 3u);
  EXPECT_NEAR(c.validity.at("inertial_number").min, 1e-3, 1e-12);
  EXPECT_NEAR(c.validity.at("inertial_number").max, 0.5, 1e-12);
  EXPECT_EQ(c.validity.at("friction").min, 0.5);
  EXPECT_EQ(c.constant("diameter"), 1e-3);
  EXPECT_EQ(c.constant("density"), 2500);
  EXPECT_EQ(c.provenance.at("sweep_sha256"), bagnold::app::sha256_file(work_dir() / "sweep.h5"));
  EXPECT_EQ(c.provenance.at("sweep_git_hash"), "feedc0de");
  EXPECT_FALSE(c.provenance.at("git_hash").empty());
  EXPECT_TRUE(fs::exists(work_dir() / "fit" / "fit-report.txt"));
  EXPECT_TRUE(fs::exists(work_dir() / "fit" / "plot_fit.py"));
  if (std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0) {
    EXPECT_TRUE(fs::exists(work_dir() / "fit" / "fit-report.png")) << r.out;
    EXPECT_TRUE(fs::exists(work_dir() / "fit" / "fit-report.pdf"));
  } else {
    EXPECT_NE(r.out.find("not drawn"), std::string::npos) << r.out;
  }
}

TEST_F(FitCommand, DiluteLawFromSweepCsvWithFilter) {
  // Two particle frictions in one sweep; the filter picks one, whose points follow n = 2.
  const auto law = bf::make_law({"aeff-dilute"});
  std::vector<bagnold::test::SyntheticPoint> points;
  for (double friction : {0.1, 0.5})
    for (double nu : {0.02, 0.05, 0.1})
      for (double a : {1.0, 1.3, 1.8, 2.5})
        points.push_back({{{"friction", friction}, {"solid_fraction", nu}, {"a_eff", a}, {"aspect_ratio", a}}});
  std::mt19937_64 rng(4);
  bf::DataTable t = bagnold::test::synthetic_table(*law, {1.0, 2.0}, points, [](double f) { return 0.03 * f; }, rng);
  for (std::size_t i = 0; i < t.rows(); ++i)
    if (t.column("friction")[i] == 0.1) {  // the other friction's points follow n = 1 (filtered out)
      auto& y = t.columns[std::find(t.names.begin(), t.names.end(), "normalized_shear_stress") - t.names.begin()];
      y[i] *= t.column("a_eff")[i];
    }
  std::ofstream csv(work_dir() / "sweep.csv");
  csv << "# synthetic sweep for the fit command test\n";
  csv.close();
  {
    bf::write_csv_table(t, work_dir() / "table.csv");
    std::ifstream in(work_dir() / "table.csv");
    std::ofstream out(work_dir() / "sweep.csv", std::ios::app);
    out << in.rdbuf();
  }
  std::ofstream(work_dir() / "dilute.prm") << "subsection Fit\n  set Sweep file = sweep.h5\n  set Law = aeff-dilute\n"
                                              "  set Plot = false\nend\n";
  CommandResult r = run_bagnold("fit dilute.prm --set \"Fit/Sweep file=sweep.csv\" --set \"Fit/Filter=friction = 0.5\" "
                        "--output out");
  ASSERT_EQ(r.code, 0) << r.out;
  const bf::Closure c = bf::read_closure(work_dir() / "out" / "closure.json");
  EXPECT_EQ(c.points, 12);
  EXPECT_EQ(c.options.at("filter"), "friction = 0.5");
  EXPECT_EQ(c.options.at("kinetic_theory"), "lun");
  EXPECT_LT(std::abs(c.parameters.at("n").value - 2.0), 3 * c.parameters.at("n").standard_error);
  EXPECT_EQ(c.validity.at("aspect_ratio").max, 2.5);
  EXPECT_NE(r.out.find("test n = 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("consistent with the A_eff^-2 scaling"), std::string::npos) << r.out;
}

TEST_F(FitCommand, ExpressionLaw) {
  bf::write_csv_table(mu_sweep(), work_dir() / "sweep.csv");
  std::ofstream(work_dir() / "e.prm")
      << "subsection Fit\n  set Sweep file = sweep.csv\n  set Law = expression\n  set Response = friction_coefficient\n"
         "  set Expression = m0 + dm * inertial_number / (inertial_number + i0)\n  set Parameters = m0, dm, i0\n"
         "  set Initial values = 0.3, 0.3, 0.1\n  set Plot = false\nend\n";
  CommandResult r = run_bagnold("fit e.prm");
  ASSERT_EQ(r.code, 0) << r.out;
  const bf::Closure c = bf::read_closure(work_dir() / "e" / "closure.json");
  EXPECT_EQ(c.law, "expression");
  EXPECT_EQ(c.options.at("expression"), "m0 + dm * inertial_number / (inertial_number + i0)");
  EXPECT_LT(std::abs(c.parameters.at("dm").value - 0.26), 3 * c.parameters.at("dm").standard_error);
}

TEST_F(FitCommand, BadInputExitsWithTwoAndWritesNothing) {
  bf::write_csv_table(mu_sweep(), work_dir() / "sweep.csv");
  std::ofstream(work_dir() / "f.prm") << "subsection Fit\n  set Sweep file = sweep.csv\n  set Plot = false\nend\n";
  CommandResult r = run_bagnold("fit f.prm --set \"Fit/Filter=inertial_number < 0.003\"");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("too few points: 3 point(s) for 3 parameters"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(work_dir() / "f"));
  r = run_bagnold("fit f.prm --set \"Fit/Law=mu-of-j\"");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("Fit/Law"), std::string::npos) << r.out;
  r = run_bagnold("fit f.prm --set \"Fit/Filter=frictoin = 0.5\"");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("no column 'frictoin'"), std::string::npos) << r.out;
  r = run_bagnold("fit f.prm --set \"Fit/Sweep file=missing.h5\"");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("missing.h5"), std::string::npos) << r.out;
  r = run_bagnold("fit f.prm --set \"Fit/Initial values=1, 2\"");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("Initial values has 2 value(s)"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(work_dir() / "f"));
  r = run_bagnold("fit f.prm --set \"Fit/Abscissa errors=true\"");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("no column 'inertial_number_stderr' for the abscissa errors"), std::string::npos) << r.out;
  r = run_bagnold("params fit");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("Bootstrap samples"), std::string::npos);
  // An output folder that cannot be created is an I/O failure.
  r = run_bagnold("fit f.prm --output f.prm/out");
  EXPECT_EQ(r.code, 4) << r.out;
}

// Group by: one fit per particle friction, then a second fit of the exponent against friction
// from DIR/groups.csv (the per-group table is itself a sweep table).
TEST_F(FitCommand, GroupByFrictionThenFitTheExponentAgainstFriction) {
  std::vector<bagnold::test::SyntheticPoint> points;
  for (double friction : {0.1, 0.3, 0.5})
    for (double nu : {0.02, 0.05, 0.1})
      for (double a : {1.0, 1.3, 1.8, 2.5})
        points.push_back({{{"friction", friction}, {"solid_fraction", nu}, {"a_eff", a}}});
  const auto law = bf::make_law({"aeff-dilute"});
  // n = 1 + 2 friction: the points of each friction are made with their own exponent.
  bf::DataTable t;
  std::mt19937_64 rng(8);
  for (double friction : {0.1, 0.3, 0.5}) {
    std::vector<bagnold::test::SyntheticPoint> mine;
    for (const auto& p : points)
      if (p.inputs.at("friction") == friction) mine.push_back(p);
    const bf::DataTable part =
        bagnold::test::synthetic_table(*law, {1.0, 1.0 + 2 * friction}, mine, [](double f) { return 0.02 * f; }, rng);
    if (t.names.empty()) t = part;
    else
      for (std::size_t k = 0; k < t.names.size(); ++k)
        t.columns[k].insert(t.columns[k].end(), part.column(t.names[k]).begin(), part.column(t.names[k]).end());
  }
  // Measured group values vary in their last digits (a mean of a constant): they still make one group.
  std::vector<double>& friction_column = t.columns[std::size_t(std::find(t.names.begin(), t.names.end(), "friction") - t.names.begin())];
  for (std::size_t row = 1; row < friction_column.size(); row += 2) friction_column[row] *= 1.0 + 1e-12;
  bf::write_csv_table(t, work_dir() / "sweep.csv");
  std::ofstream(work_dir() / "g.prm") << "subsection Fit\n  set Sweep file = sweep.csv\n  set Law = aeff-dilute\n"
                                         "  set Group by = friction\n  set Plot = false\n  set Bootstrap samples = 0\nend\n";
  CommandResult r = run_bagnold("fit g.prm");
  ASSERT_EQ(r.code, 0) << r.out;
  const bf::Closure c = bf::read_closure(work_dir() / "g" / "friction=0.3" / "closure.json");
  EXPECT_LT(std::abs(c.parameters.at("n").value - 1.6), 3 * c.parameters.at("n").standard_error);
  EXPECT_EQ(c.validity.at("friction").min, 0.3);
  EXPECT_NE(c.options.at("filter").find("friction = 0.3"), std::string::npos);
  const bf::DataTable groups = bf::read_csv_table(work_dir() / "g" / "groups.csv");
  ASSERT_EQ(groups.rows(), 3u);
  EXPECT_EQ(groups.column("friction"), (std::vector<double>{0.1, 0.3, 0.5}));
  EXPECT_EQ(groups.column("status"), (std::vector<double>{0, 0, 0}));

  std::ofstream(work_dir() / "n.prm") << "subsection Fit\n  set Sweep file = g/groups.csv\n  set Law = expression\n"
                                         "  set Response = n\n  set Expression = n0 + n1 * friction\n"
                                         "  set Parameters = n0, n1\n  set Plot = false\n  set Bootstrap samples = 0\nend\n";
  r = run_bagnold("fit n.prm");
  ASSERT_EQ(r.code, 0) << r.out;
  const bf::Closure line = bf::read_closure(work_dir() / "n" / "closure.json");
  EXPECT_LT(std::abs(line.parameters.at("n0").value - 1.0), 3 * line.parameters.at("n0").standard_error);
  EXPECT_LT(std::abs(line.parameters.at("n1").value - 2.0), 3 * line.parameters.at("n1").standard_error);
}
