// The hopper scene on the nonlinear Stokes solver: mesh, boundary conditions, the discharge rate and the
// diagnostics. See hopper_flow.h.
#include "bagnold/continuum/hopper_flow.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/tensor_function.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/vector_tools_point_value.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "bagnold/continuum/flow_output.h"
#include "bagnold/continuum/nonlinear_stokes.h"

namespace bagnold::continuum {

using namespace dealii;

namespace {

// Boundary ids of the hopper mesh.
constexpr types::boundary_id wall = 0, orifice = 1, top = 2;

// Half the width of the material at height y (the wedge narrows linearly to D/2 at the orifice).
double half_width_at(const HopperSettings& s, double y) {
  const double wedge = hopper_wedge_height(s);
  if (y >= wedge) return 0.5 * s.width;
  return 0.5 * (s.orifice_width + (s.width - s.orifice_width) * y / wedge);
}

// @sect4{Mesh}
// A coarse mesh of cells about D/2 wide, so that the orifice is always spanned by whole cells.
//  - Flat bottom: a rectangle whose columns put mesh lines at x = +-D/2; the bottom between them is the
//    orifice, the rest of the bottom is wall.
//  - Wedge: a rectangle with a row boundary at the wedge height, whose lower rows are squeezed towards the
//    axis, x -> x (D + (width - D) y / wedge) / width, so that the whole bottom becomes the orifice and the
//    sides become the inclined walls. The map is linear in each cell, so the cells stay straight-sided quads.
// Then `refinement` global refinements and `orifice_refinement` local ones around the two orifice corners,
// where the velocity jumps from zero (wall) to free fall (orifice) and the stress is singular: at each level
// the cells closer to a corner than 1.5 diameters are refined, which grades the mesh geometrically.
void make_hopper_mesh(const HopperSettings& s, Triangulation<2>& triangulation) {
  const double cell = 0.5 * s.orifice_width;
  const auto divide = [&](double length) {
    const unsigned int n = std::max(1u, unsigned(std::lround(length / cell)));
    return std::vector<double>(n, length / n);
  };
  const double wedge = hopper_wedge_height(s);
  std::vector<std::vector<double>> steps(2);
  if (wedge == 0.0) {
    const std::vector<double> side = divide(0.5 * (s.width - s.orifice_width));
    steps[0] = side;
    steps[0].insert(steps[0].end(), {cell, cell});
    steps[0].insert(steps[0].end(), side.begin(), side.end());
    steps[1] = divide(s.height);
  } else {
    steps[0] = divide(s.width);
    if (steps[0].size() % 2 == 1) steps[0] = std::vector<double>(steps[0].size() + 1, s.width / (steps[0].size() + 1));
    steps[1] = divide(wedge);
    const std::vector<double> upper = divide(s.height - wedge);
    steps[1].insert(steps[1].end(), upper.begin(), upper.end());
  }
  GridGenerator::subdivided_hyper_rectangle(triangulation, steps, Point<2>(-0.5 * s.width, 0.0),
                                            Point<2>(0.5 * s.width, s.height));
  if (wedge > 0.0)
    GridTools::transform(
        [&](const Point<2>& p) {
          if (p[1] >= wedge) return p;
          return Point<2>(p[0] * 2.0 * half_width_at(s, p[1]) / s.width, p[1]);
        },
        triangulation);

  const double tolerance = 1e-9 * s.orifice_width;
  for (const auto& cell_iterator : triangulation.active_cell_iterators())
    for (const auto& face : cell_iterator->face_iterators()) {
      if (!face->at_boundary()) continue;
      const Point<2> c = face->center();
      if (c[1] > s.height - tolerance) face->set_boundary_id(top);
      else if (c[1] < tolerance && std::abs(c[0]) < 0.5 * s.orifice_width) face->set_boundary_id(orifice);
      else face->set_boundary_id(wall);
    }

  triangulation.refine_global(s.refinement);
  const Point<2> corners[2] = {Point<2>(-0.5 * s.orifice_width, 0.0), Point<2>(0.5 * s.orifice_width, 0.0)};
  for (unsigned int level = 0; level < s.orifice_refinement; ++level) {
    for (const auto& c : triangulation.active_cell_iterators()) {
      const double distance = std::min(c->center().distance(corners[0]), c->center().distance(corners[1]));
      if (distance < 1.5 * c->diameter()) c->set_refine_flag();
    }
    triangulation.execute_coarsening_and_refinement();
  }
}

// Mass flux rho_b int u . n ds through the boundary faces with this id (outward positive).
double boundary_mass_flux(const NonlinearStokesSolver<2>& solver, types::boundary_id id, double bulk_density) {
  const QGauss<1> quadrature(solver.finite_element().degree + 2);
  FEFaceValues<2> fe_face_values(solver.finite_element(), quadrature,
                                 update_values | update_normal_vectors | update_JxW_values);
  const FEValuesExtractors::Vector velocities(0);
  std::vector<Tensor<1, 2>> u(quadrature.size());
  double flux = 0.0;
  for (const auto& cell : solver.dof_handler().active_cell_iterators())
    for (const auto& face : cell->face_iterators()) {
      if (!face->at_boundary() || face->boundary_id() != id) continue;
      fe_face_values.reinit(cell, face);
      fe_face_values[velocities].get_function_values(solver.solution(), u);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        flux += u[q] * fe_face_values.normal_vector(q) * fe_face_values.JxW(q);
    }
  return bulk_density * flux;
}

}  // namespace

HopperResult run_hopper(const HopperSettings& s, const Rheology& rheology) {
  if (!(s.orifice_width > 0.0 && s.orifice_width < s.width))
    throw std::invalid_argument("the orifice must be narrower than the silo");
  if (!(s.half_angle > 0.0 && s.half_angle <= 90.0))
    throw std::invalid_argument("the hopper half-angle must lie in (0, 90] degrees");
  if (!(hopper_wedge_height(s) + 0.5 * s.orifice_width <= s.height))
    throw std::invalid_argument("the wedge (height (width - D) / (2 tan theta)) must end at least D/2 below the top");

  HopperResult result;
  // A serial Triangulation: the hopper runs on one process (the solver takes a distributed mesh as well, as
  // the chute does; the local refinement at the orifice corners would then need a p4est mesh).
  Triangulation<2> triangulation;
  make_hopper_mesh(s, triangulation);

  // @sect4{Physics}
  // Gravity on the bulk density; no slip on the walls; the top carries -p_top n (n = e_y); the orifice is left
  // out of every list and is therefore traction free.
  const double bulk_density = s.solid_fraction * s.grains.density;
  const ConstantTensorFunction<1, 2> gravity(Tensor<1, 2>({0.0, -bulk_density * s.gravity}));
  const ConstantTensorFunction<1, 2> top_traction(Tensor<1, 2>({0.0, -s.top_pressure}));
  const Functions::ZeroFunction<2> no_slip(3);
  StokesBoundaryConditions<2> boundary_conditions;
  boundary_conditions.velocity[wall] = &no_slip;
  boundary_conditions.traction[top] = &top_traction;

  // The Newtonian start takes the rheology's viscosity at the orifice scales: strain rate sqrt(g/D) and the
  // pressure rho_b g D of a column one orifice high.
  RheologyInputs scale;
  scale.strain_rate = {std::sqrt(s.gravity / s.orifice_width)};
  scale.pressure = {bulk_density * s.gravity * s.orifice_width};
  RheologyOutputs scale_viscosity;
  rheology.evaluate(scale, scale_viscosity);

  // @sect4{Solve}
  NonlinearStokesSolver<2> solver(triangulation, rheology, gravity, boundary_conditions, scale_viscosity.viscosity[0]);
  solver.set_convection(bulk_density);
  const auto start = std::chrono::steady_clock::now();
  result.solver = solver.solve(s.solver);
  result.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.cells = triangulation.n_active_cells();
  result.dofs = solver.dof_handler().n_dofs();
  result.cell_size = GridTools::minimal_cell_diameter(triangulation) / std::sqrt(2.0);

  // @sect4{Discharge rate and mass balance}
  // Q2-Q1 conserves mass weakly: the constant is a pressure test function, so int div u = 0, i.e. the flux out
  // of the orifice equals the flux in at the top, to the solver tolerance (the walls have u = 0).
  result.discharge_rate = boundary_mass_flux(solver, orifice, bulk_density);
  result.inflow_rate = -boundary_mass_flux(solver, top, bulk_density);

  // @sect4{Profiles and symmetry}
  Vector<double> value(3), mirrored(3);
  const auto sample = [&](double x, double y, Vector<double>& v) {
    VectorTools::point_value(solver.dof_handler(), solver.solution(), Point<2>(x, y), v);
  };
  const unsigned int orifice_samples = 2 * (2u << s.refinement);
  for (unsigned int k = 0; k <= orifice_samples; ++k) {
    const double x = s.orifice_width * (double(k) / orifice_samples - 0.5);
    sample(x, 0.0, value);
    result.orifice_x.push_back(x);
    result.orifice_velocity.push_back(-value[1]);
    result.orifice_pressure.push_back(value[2]);
  }
  const unsigned int axis_samples = 4 * std::max(1u, unsigned(std::lround(s.height / s.orifice_width)));
  for (unsigned int k = 0; k <= axis_samples; ++k) {
    const double y = s.height * k / axis_samples;
    sample(0.0, y, value);
    result.axis_y.push_back(y);
    result.axis_velocity.push_back(-value[1]);
    result.axis_pressure.push_back(value[2]);
  }
  // Mirror pairs (x, y), (-x, y) on a 9 x 20 lattice over the material: u_x must be odd in x, u_y even.
  double largest_difference = 0.0, largest_speed = 0.0;
  for (unsigned int j = 0; j < 20; ++j)
    for (unsigned int i = 1; i <= 9; ++i) {
      const double y = s.height * (j + 0.5) / 20.0, x = half_width_at(s, y) * i / 10.0;
      sample(x, y, value);
      sample(-x, y, mirrored);
      largest_difference = std::max({largest_difference, std::abs(value[0] + mirrored[0]), std::abs(value[1] - mirrored[1])});
      largest_speed = std::max({largest_speed, std::hypot(value[0], value[1]), std::hypot(mirrored[0], mirrored[1])});
    }
  result.velocity_asymmetry = largest_speed > 0.0 ? largest_difference / largest_speed : 0.0;

  const RheologyFields fields = solver.rheology_fields();
  result.quadrature_points = fields.points;
  result.points_outside_validity = fields.points_outside_validity;
  result.points_ill_posed = fields.points_ill_posed;
  result.min_inertial_number = fields.min_inertial_number;
  result.max_inertial_number = fields.max_inertial_number;

  // @sect4{Output}
  if (!s.output_directory.empty()) result.output_files = write_flow_files(solver, fields, s.output_directory, "hopper");
  return result;
}

}  // namespace bagnold::continuum
