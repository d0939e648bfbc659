// The viscosity the output writes (RheologyFields, flow_output.h) is the one the solver uses: the rheology's
// eta plus, in the cells along a boundary of StokesBoundaryConditions::cell_viscosity, the numerical viscosity
// c h^{3/2} (the kept-full silo's top row: Mesh/Top cell viscosity). On a constant viscosity eta_0 that is
// eta_0 + c h^{3/2} in the cells with a face on the top and eta_0 in all others, whatever the state; the
// numerical part is written beside it, and the VTU file holds both fields. (Before, the written viscosity was
// the rheology's alone, eta_0 in the top cells too.)
#include <gtest/gtest.h>

#include <deal.II/base/function.h>
#include <deal.II/base/tensor_function.h>
#include <deal.II/grid/grid_generator.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "bagnold/continuum/flow_output.h"
#include "bagnold/continuum/nonlinear_stokes.h"
#include "../support/mpi_environment.h"

namespace bc = bagnold::continuum;
using namespace dealii;

namespace {

// A Newtonian law, eta = eta_0 at every state: the solver's viscosity is then known cell by cell.
class ConstantViscosity : public bc::Rheology {
 public:
  explicit ConstantViscosity(double eta) : eta_(eta) {}
  void evaluate(const bc::RheologyInputs& in, bc::RheologyOutputs& out) const override {
    out.resize(in.strain_rate.size());
    for (std::size_t q = 0; q < in.strain_rate.size(); ++q) {
      out.viscosity[q] = eta_;
      out.viscosity_derivative_strain_rate[q] = out.viscosity_derivative_pressure[q] = 0.0;
      out.inertial_number[q] = out.friction[q] = 0.0;
      out.outside_validity[q] = false;
      out.ill_posed[q] = false;
    }
  }
  std::string description() const override { return "constant viscosity"; }

 private:
  double eta_;
};

}  // namespace

// A unit square of 8 x 8 cells, no-slip on the sides and the bottom, free at the top (boundary 3), under
// gravity, eta_0 = 1 Pa s and c = 8 Pa s m^{-3/2} at the top: c h^{3/2} = 0.354 Pa s in the top row.
TEST(NumericalViscosityOutput, WrittenViscosityIsTheSolversInTheTopCells) {
  constexpr double eta = 1.0, c = 8.0;
  Triangulation<2> triangulation;
  GridGenerator::hyper_rectangle(triangulation, Point<2>(0, 0), Point<2>(1, 1), true);
  triangulation.refine_global(3);
  const ConstantViscosity law(eta);
  const Functions::ZeroFunction<2> rest(3);
  const ConstantTensorFunction<1, 2> gravity(Tensor<1, 2>({0.0, -1.0}));
  bc::StokesBoundaryConditions<2> boundary_conditions;
  for (types::boundary_id b : {0, 1, 2}) boundary_conditions.velocity[b] = &rest;
  boundary_conditions.cell_viscosity[3] = c;
  bc::NonlinearStokesSolver<2> solver(triangulation, law, gravity, boundary_conditions, eta);
  ASSERT_TRUE(solver.solve(bc::NonlinearSolverSettings{}).converged);

  const bc::RheologyFields fields = solver.rheology_fields();
  int top_cells = 0;
  for (const auto& cell : triangulation.active_cell_iterators()) {
    bool on_top = false;
    for (const auto& face : cell->face_iterators()) on_top = on_top || (face->at_boundary() && face->boundary_id() == 3);
    const double h = cell->diameter() / std::sqrt(2.0), added = on_top ? c * h * std::sqrt(h) : 0.0;
    const unsigned int k = cell->active_cell_index();
    EXPECT_NEAR(fields.viscosity[k], eta + added, 1e-14) << "cell " << k << (on_top ? " (top)" : "");
    EXPECT_NEAR(fields.numerical_viscosity[k], added, 1e-14) << "cell " << k << (on_top ? " (top)" : "");
    top_cells += on_top;
  }
  EXPECT_EQ(top_cells, 8);

  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "bagnold_numerical_viscosity_output";
  std::filesystem::create_directories(folder);
  bc::write_flow_files(solver, fields, folder.string(), "flow");
  std::ostringstream vtu;
  vtu << std::ifstream(folder / "flow.vtu").rdbuf();
  std::filesystem::remove_all(folder);
  EXPECT_NE(vtu.str().find("Name=\"viscosity\""), std::string::npos);
  EXPECT_NE(vtu.str().find("Name=\"numerical_viscosity\""), std::string::npos);
}
