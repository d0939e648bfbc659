// The hopper scene on the nonlinear Stokes solver: mesh, boundary conditions, the discharge rate and the
// diagnostics. See hopper_flow.h.
#include "bagnold/continuum/hopper_flow.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/tensor_function.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_refinement.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/error_estimator.h>
#include <deal.II/numerics/vector_tools_point_value.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "bagnold/continuum/flow_output.h"
#include "bagnold/continuum/nonlinear_stokes.h"

namespace bagnold::continuum {

using namespace dealii;

namespace {

// Boundary ids of the hopper mesh.
constexpr types::boundary_id wall = 0, orifice = 1, top = 2;

// Coordinates: x_0 (and x_1 in 3D) across, x_{dim-1} up; the orifice is centred on the vertical axis.
//
// Half the width of the material at height y (the wedge narrows linearly to D/2 at the orifice).
double half_width_at(const HopperSettings& s, double y) {
  const double wedge = hopper_wedge_height(s);
  if (y >= wedge) return 0.5 * s.width;
  return 0.5 * (s.orifice_width + (s.width - s.orifice_width) * y / wedge);
}

// Distance from p to the rim of the orifice: its two corners (+-D/2, 0) in 2D, the edges of the D x D square in
// the plane x_2 = 0 in 3D. The nearest rim point across is found per horizontal coordinate: clamp to the
// orifice, and if the point lies over the orifice push its largest coordinate out to the edge.
template <int dim>
double distance_to_orifice_rim(const HopperSettings& s, const Point<dim>& p) {
  const double half = 0.5 * s.orifice_width;
  double across[dim - 1], nearest[dim - 1];
  unsigned int largest = 0;
  bool over = true;
  for (unsigned int d = 0; d + 1 < dim; ++d) {
    across[d] = std::abs(p[d]);
    nearest[d] = std::min(across[d], half);
    over = over && across[d] < half;
    if (across[d] > across[largest]) largest = d;
  }
  if (over) nearest[largest] = half;
  double squared = p[dim - 1] * p[dim - 1];
  for (unsigned int d = 0; d + 1 < dim; ++d) squared += (across[d] - nearest[d]) * (across[d] - nearest[d]);
  return std::sqrt(squared);
}

// @sect4{Mesh}
// A coarse mesh of cells about D/2 wide, so that the orifice is always spanned by whole cells.
//  - Flat bottom: a rectangle (a box in 3D) whose columns put mesh lines at x_d = +-D/2 across; the bottom
//    between them (a D x D square in 3D) is the orifice, the rest of the bottom is wall.
//  - Wedge: a rectangle with a row boundary at the wedge height, whose lower rows are squeezed towards the
//    axis, x_d -> x_d (D + (width - D) y / wedge) / width, so that the whole bottom becomes the orifice and the
//    sides become the inclined walls (in 3D a square pyramid frustum, the walls at the half-angle from the
//    vertical). The map is linear in each coordinate, so the cells stay straight-sided.
// Then `refinement` global refinements and `orifice_refinement` local ones around the orifice rim, where the
// velocity jumps from zero (wall) to free fall (orifice) and the stress is singular: at each level the cells
// closer to the rim than 1.5 diameters are refined, which grades the mesh geometrically.
template <int dim>
void make_hopper_mesh(const HopperSettings& s, Triangulation<dim>& triangulation) {
  const double cell = 0.5 * s.orifice_width;
  const auto divide = [&](double length) {
    const unsigned int n = std::max(1u, unsigned(std::lround(length / cell)));
    return std::vector<double>(n, length / n);
  };
  const double wedge = hopper_wedge_height(s);
  std::vector<double> across, up;
  if (wedge == 0.0) {
    const std::vector<double> side = divide(0.5 * (s.width - s.orifice_width));
    across = side;
    across.insert(across.end(), {cell, cell});
    across.insert(across.end(), side.begin(), side.end());
    up = divide(s.height);
  } else {
    across = divide(s.width);
    if (across.size() % 2 == 1) across = std::vector<double>(across.size() + 1, s.width / (across.size() + 1));
    up = divide(wedge);
    const std::vector<double> upper = divide(s.height - wedge);
    up.insert(up.end(), upper.begin(), upper.end());
  }
  std::vector<std::vector<double>> steps(dim, across);
  steps[dim - 1] = up;
  Point<dim> lower, upper;
  for (unsigned int d = 0; d + 1 < dim; ++d) {
    lower[d] = -0.5 * s.width;
    upper[d] = 0.5 * s.width;
  }
  upper[dim - 1] = s.height;
  GridGenerator::subdivided_hyper_rectangle(triangulation, steps, lower, upper);
  if (wedge > 0.0)
    GridTools::transform(
        [&](const Point<dim>& p) {
          if (p[dim - 1] >= wedge) return p;
          Point<dim> q = p;
          for (unsigned int d = 0; d + 1 < dim; ++d) q[d] *= 2.0 * half_width_at(s, p[dim - 1]) / s.width;
          return q;
        },
        triangulation);

  const double tolerance = 1e-9 * s.orifice_width;
  for (const auto& cell_iterator : triangulation.active_cell_iterators())
    for (const auto& face : cell_iterator->face_iterators()) {
      if (!face->at_boundary()) continue;
      const Point<dim> c = face->center();
      bool over_orifice = c[dim - 1] < tolerance;
      for (unsigned int d = 0; d + 1 < dim; ++d) over_orifice = over_orifice && std::abs(c[d]) < 0.5 * s.orifice_width;
      if (c[dim - 1] > s.height - tolerance) face->set_boundary_id(top);
      else if (over_orifice) face->set_boundary_id(orifice);
      else face->set_boundary_id(wall);
    }

  triangulation.refine_global(s.refinement);
  for (unsigned int level = 0; level < s.orifice_refinement; ++level) {
    for (const auto& c : triangulation.active_cell_iterators())
      if (distance_to_orifice_rim(s, c->center()) < 1.5 * c->diameter()) c->set_refine_flag();
    triangulation.execute_coarsening_and_refinement();
  }
}

// Mass flux rho_b int u . n ds through the boundary faces with this id (outward positive).
template <int dim>
double boundary_mass_flux(const NonlinearStokesSolver<dim>& solver, types::boundary_id id, double bulk_density) {
  const QGauss<dim - 1> quadrature(solver.finite_element().degree + 2);
  FEFaceValues<dim> fe_face_values(solver.finite_element(), quadrature,
                                   update_values | update_normal_vectors | update_JxW_values);
  const FEValuesExtractors::Vector velocities(0);
  std::vector<Tensor<1, dim>> u(quadrature.size());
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

template <int dim>
HopperResult solve_hopper(const HopperSettings& s, const Rheology& rheology) {
  HopperResult result;
  // A serial Triangulation: the hopper runs on one process (the solver takes a distributed mesh as well, as
  // the chute does; the local refinement at the orifice rim would then need a p4est mesh).
  Triangulation<dim> triangulation;
  make_hopper_mesh(s, triangulation);

  // @sect4{Physics}
  // Gravity on the bulk density; no slip or Coulomb friction on the walls; the top carries -p_top n (n = e_y);
  // the orifice is left out of every list and is therefore traction free.
  const double bulk_density = s.solid_fraction * s.grains.density;
  Tensor<1, dim> weight, overburden;
  weight[dim - 1] = -bulk_density * s.gravity;
  overburden[dim - 1] = -s.top_pressure;
  const ConstantTensorFunction<1, dim> gravity(weight);
  const ConstantTensorFunction<1, dim> top_traction(overburden);
  const Functions::ZeroFunction<dim> no_slip(dim + 1);
  StokesBoundaryConditions<dim> boundary_conditions;
  if (s.wall_friction) boundary_conditions.friction[wall] = *s.wall_friction;
  else boundary_conditions.velocity[wall] = &no_slip;
  boundary_conditions.traction[top] = &top_traction;

  // The Newtonian start takes the rheology's viscosity at the orifice scales: strain rate sqrt(g/D) and the
  // pressure rho_b g D of a column one orifice high.
  RheologyInputs scale;
  scale.strain_rate = {std::sqrt(s.gravity / s.orifice_width)};
  scale.pressure = {bulk_density * s.gravity * s.orifice_width};
  RheologyOutputs scale_viscosity;
  rheology.evaluate(scale, scale_viscosity);

  // @sect4{Solve, with adaptive refinement}
  // After each solve but the last, Kelly's estimator (the jumps of the velocity gradient across the faces, i.e.
  // of the strain rate) marks the cells where the strain rate varies sharply: the shear bands between the
  // flowing core and the dead zones or walls, and the orifice rim. The fraction `adaptive_refinement_fraction`
  // of the cells with the largest indicators is refined, and the problem is solved again on the new mesh from
  // the Newtonian start (the solver is rebuilt for the new degrees of freedom).
  std::optional<NonlinearStokesSolver<dim>> solver;
  const auto start = std::chrono::steady_clock::now();
  for (unsigned int step = 0;; ++step) {
    solver.emplace(triangulation, rheology, gravity, boundary_conditions, scale_viscosity.viscosity[0]);
    solver->set_convection(bulk_density);
    result.solver = solver->solve(s.solver);
    if (step == s.adaptive_refinement_steps) break;
    Vector<float> indicators(triangulation.n_active_cells());
    const std::map<types::boundary_id, const Function<dim>*> no_prescribed_fluxes;
    KellyErrorEstimator<dim>::estimate(solver->dof_handler(), QGauss<dim - 1>(solver->finite_element().degree + 1),
                                       no_prescribed_fluxes, solver->solution(), indicators,
                                       solver->finite_element().component_mask(FEValuesExtractors::Vector(0)));
    GridRefinement::refine_and_coarsen_fixed_number(triangulation, indicators, s.adaptive_refinement_fraction, 0.0);
    solver.reset();
    triangulation.execute_coarsening_and_refinement();
  }
  result.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.cells = triangulation.n_active_cells();
  result.dofs = solver->dof_handler().n_dofs();
  result.cell_size = GridTools::minimal_cell_diameter(triangulation) / std::sqrt(double(dim));

  // @sect4{Discharge rate and mass balance}
  // Q2-Q1 conserves mass weakly: the constant is a pressure test function, so int div u = 0, i.e. the flux out
  // of the orifice equals the flux in at the top, to the solver tolerance (the walls have u . n = 0).
  result.discharge_rate = boundary_mass_flux(*solver, orifice, bulk_density);
  result.inflow_rate = -boundary_mass_flux(*solver, top, bulk_density);

  // @sect4{Profiles and symmetry}
  // Sample points (x, y) lie in the plane x_1 = 0 in 3D (through the axis, parallel to a side wall).
  Vector<double> value(dim + 1), mirrored(dim + 1);
  const auto sample = [&](double x, double y, Vector<double>& v) {
    Point<dim> p;
    p[0] = x;
    p[dim - 1] = y;
    VectorTools::point_value(solver->dof_handler(), solver->solution(), p, v);
  };
  const unsigned int orifice_samples = 2 * (2u << s.refinement);
  for (unsigned int k = 0; k <= orifice_samples; ++k) {
    const double x = s.orifice_width * (double(k) / orifice_samples - 0.5);
    sample(x, 0.0, value);
    result.orifice_x.push_back(x);
    result.orifice_velocity.push_back(-value[dim - 1]);
    result.orifice_pressure.push_back(value[dim]);
  }
  const unsigned int axis_samples = 4 * std::max(1u, unsigned(std::lround(s.height / s.orifice_width)));
  for (unsigned int k = 0; k <= axis_samples; ++k) {
    const double y = s.height * k / axis_samples;
    sample(0.0, y, value);
    result.axis_y.push_back(y);
    result.axis_velocity.push_back(-value[dim - 1]);
    result.axis_pressure.push_back(value[dim]);
  }
  // Mirror pairs (x, y), (-x, y) on a 9 x 20 lattice over the material: u_0 must be odd in x, the other
  // components even.
  double largest_difference = 0.0, largest_speed = 0.0;
  for (unsigned int j = 0; j < 20; ++j)
    for (unsigned int i = 1; i <= 9; ++i) {
      const double y = s.height * (j + 0.5) / 20.0, x = half_width_at(s, y) * i / 10.0;
      sample(x, y, value);
      sample(-x, y, mirrored);
      double speed = 0.0, mirrored_speed = 0.0;
      for (unsigned int d = 0; d < dim; ++d) {
        largest_difference = std::max(largest_difference, std::abs(value[d] + (d == 0 ? 1.0 : -1.0) * mirrored[d]));
        speed += value[d] * value[d];
        mirrored_speed += mirrored[d] * mirrored[d];
      }
      largest_speed = std::max({largest_speed, std::sqrt(speed), std::sqrt(mirrored_speed)});
    }
  result.velocity_asymmetry = largest_speed > 0.0 ? largest_difference / largest_speed : 0.0;

  const RheologyFields fields = solver->rheology_fields();
  result.quadrature_points = fields.points;
  result.points_outside_validity = fields.points_outside_validity;
  result.points_ill_posed = fields.points_ill_posed;
  result.min_inertial_number = fields.min_inertial_number;
  result.max_inertial_number = fields.max_inertial_number;

  // @sect4{Output}
  if (!s.output_directory.empty()) result.output_files = write_flow_files(*solver, fields, s.output_directory, "hopper");
  return result;
}

}  // namespace

HopperResult run_hopper(const HopperSettings& s, const Rheology& rheology) {
  if (!(s.orifice_width > 0.0 && s.orifice_width < s.width))
    throw std::invalid_argument("the orifice must be narrower than the silo");
  if (!(s.half_angle > 0.0 && s.half_angle <= 90.0))
    throw std::invalid_argument("the hopper half-angle must lie in (0, 90] degrees");
  if (!(hopper_wedge_height(s) + 0.5 * s.orifice_width <= s.height))
    throw std::invalid_argument("the wedge (height (width - D) / (2 tan theta)) must end at least D/2 below the top");
  if (s.dimension == 2) return solve_hopper<2>(s, rheology);
  if (s.dimension == 3) return solve_hopper<3>(s, rheology);
  throw std::invalid_argument("the hopper is solved in 2 or 3 dimensions, not " + std::to_string(s.dimension));
}

}  // namespace bagnold::continuum
