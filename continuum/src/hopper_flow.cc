// The hopper scene on the nonlinear Stokes solver: mesh, boundary conditions, the discharge rate and the
// diagnostics. See hopper_flow.h.
#include "bagnold/continuum/hopper_flow.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/tensor_function.h>
#include <deal.II/distributed/grid_refinement.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/error_estimator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <stdexcept>

#include "bagnold/continuum/flow_output.h"
#include "bagnold/continuum/nonlinear_stokes.h"
#include "state_sampling.h"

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
//
// The mesh is distributed among the processes (p4est, as in step-40): every process holds the whole coarse mesh
// (one tree of the forest per coarse cell; the map and the boundary ids are set on it before any refinement, so
// that no process sees a hanging node there), and each refines the cells it owns. The criterion is geometric, so
// the refined mesh is the same whatever the number of processes; p4est keeps neighbouring cells, also across a
// vertex, within one level of each other.
template <int dim>
void make_hopper_mesh(const HopperSettings& s, parallel::distributed::Triangulation<dim>& triangulation) {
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
      if (c->is_locally_owned() && distance_to_orifice_rim(s, c->center()) < 1.5 * c->diameter()) c->set_refine_flag();
    triangulation.execute_coarsening_and_refinement();
  }
}

// Mass flux rho_b int u . n ds through the boundary faces with this id (outward positive): each process integrates
// over the faces of the cells it owns (a face at the boundary belongs to exactly one cell), and the sums are added.
template <int dim>
double boundary_mass_flux(const NonlinearStokesSolver<dim>& solver, types::boundary_id id, double bulk_density) {
  const QGauss<dim - 1> quadrature(solver.finite_element().degree + 2);
  FEFaceValues<dim> fe_face_values(solver.finite_element(), quadrature,
                                   update_values | update_normal_vectors | update_JxW_values);
  const FEValuesExtractors::Vector velocities(0);
  std::vector<Tensor<1, dim>> u(quadrature.size());
  double flux = 0.0;
  for (const auto& cell : solver.dof_handler().active_cell_iterators()) {
    if (!cell->is_locally_owned()) continue;
    for (const auto& face : cell->face_iterators()) {
      if (!face->at_boundary() || face->boundary_id() != id) continue;
      fe_face_values.reinit(cell, face);
      fe_face_values[velocities].get_function_values(solver.solution(), u);
      for (unsigned int q = 0; q < quadrature.size(); ++q)
        flux += u[q] * fe_face_values.normal_vector(q) * fe_face_values.JxW(q);
    }
  }
  return bulk_density * Utilities::MPI::sum(flux, solver.dof_handler().get_communicator());
}

// @sect4{Physics}
// One hopper problem on one mesh: the distributed mesh (make_hopper_mesh, then the cells marked by earlier
// adaptive steps, replayed step by step), gravity on the bulk density, no slip or Coulomb friction on the walls,
// -p_top n on the top (n = e_y); the orifice is left out of every list and is therefore traction free. The
// solver refers to all of these, so they live together.
template <int dim>
struct HopperProblem {
  HopperProblem(const HopperSettings& s, const Rheology& rheology,
                const std::vector<std::vector<std::string>>& adaptive_marks);

  parallel::distributed::Triangulation<dim> triangulation{MPI_COMM_WORLD};
  ConstantTensorFunction<1, dim> gravity, top_traction;
  Functions::ZeroFunction<dim> no_slip{dim + 1};
  StokesBoundaryConditions<dim> boundary_conditions;
  std::optional<NonlinearStokesSolver<dim>> solver;
};

template <int dim>
Tensor<1, dim> vertical(double value) {
  Tensor<1, dim> t;
  t[dim - 1] = value;
  return t;
}

// The Newtonian start takes the rheology's viscosity at the orifice scales: strain rate sqrt(g/D) and the
// pressure rho_b g D of a column one orifice high.
template <int dim>
HopperProblem<dim>::HopperProblem(const HopperSettings& s, const Rheology& rheology,
                                  const std::vector<std::vector<std::string>>& adaptive_marks)
    : gravity(vertical<dim>(-s.solid_fraction * s.grains.density * s.gravity)),
      top_traction(vertical<dim>(-s.top_pressure)) {
  make_hopper_mesh(s, triangulation);
  for (const std::vector<std::string>& marked : adaptive_marks) {
    const std::set<std::string> ids(marked.begin(), marked.end());
    for (const auto& cell : triangulation.active_cell_iterators())
      if (cell->is_locally_owned() && ids.count(cell->id().to_string())) cell->set_refine_flag();
    triangulation.execute_coarsening_and_refinement();
  }
  if (s.wall_friction) boundary_conditions.friction[wall] = *s.wall_friction;
  else boundary_conditions.velocity[wall] = &no_slip;
  boundary_conditions.traction[top] = &top_traction;
  const double bulk_density = s.solid_fraction * s.grains.density;
  // The numerical viscosity kappa rho_b h sqrt(g h) of the top row of cells, where the level top at p = 0 meets
  // the walls (StokesBoundaryConditions::cell_viscosity).
  if (s.top_cell_viscosity > 0.0)
    boundary_conditions.cell_viscosity[top] = s.top_cell_viscosity * bulk_density * std::sqrt(s.gravity);

  RheologyInputs scale;
  scale.strain_rate = {std::sqrt(s.gravity / s.orifice_width)};
  scale.pressure = {bulk_density * s.gravity * s.orifice_width};
  RheologyOutputs scale_viscosity;
  rheology.evaluate(scale, scale_viscosity);
  solver.emplace(triangulation, rheology, gravity, boundary_conditions, scale_viscosity.viscosity[0]);
  solver->set_convection(bulk_density);
}

// @sect4{Grid sequencing}
// Newton's method converges only from close enough to the solution, and the basin may shrink as the mesh
// resolves the edges of the dead zones, where the viscosity jumps by orders of magnitude over a cell. With grid
// sequencing, on a mesh with `refinement` > 0 the problem is first solved on the mesh with one global refinement
// less (itself sequenced the same way, down to refinement 0, which starts from the Newtonian flow), and the fine
// solve starts from the interpolant of that state; the converged fine state does not depend on where it
// started. Returns the problem solved on the mesh of `s`, with the statistics of its own solve.
template <int dim>
std::unique_ptr<HopperProblem<dim>> solve_sequenced(const HopperSettings& s, const Rheology& rheology,
                                                    NonlinearSolverStatistics& statistics,
                                                    const SolverProgress& progress) {
  std::unique_ptr<HopperProblem<dim>> coarser;
  if (s.grid_sequencing && s.refinement > 0) {
    HopperSettings coarse = s;
    --coarse.refinement;
    coarser = solve_sequenced<dim>(coarse, rheology, statistics, progress);
  }
  auto problem = std::make_unique<HopperProblem<dim>>(s, rheology, std::vector<std::vector<std::string>>{});
  if (coarser) problem->solver->set_initial_state(*coarser->solver);
  statistics = problem->solver->solve(s.solver, progress.iteration);
  return problem;
}

// @sect4{Adaptive refinement}
// Kelly's estimator (the jumps of the velocity gradient across the faces, i.e. of the strain rate) marks the
// cells where the strain rate varies sharply: the shear bands between the flowing core and the dead zones or
// walls, and the orifice rim. The fraction `adaptive_refinement_fraction` of all cells (of all processes:
// parallel::distributed::GridRefinement) with the largest indicators is marked. Returns the marked cells' ids,
// gathered from all processes, so that the next problem can build its mesh by replaying the marks.
template <int dim>
std::vector<std::string> mark_for_refinement(HopperProblem<dim>& problem, double fraction) {
  const NonlinearStokesSolver<dim>& solver = *problem.solver;
  Vector<float> indicators(problem.triangulation.n_active_cells());
  const std::map<types::boundary_id, const Function<dim>*> no_prescribed_fluxes;
  KellyErrorEstimator<dim>::estimate(solver.dof_handler(), QGauss<dim - 1>(solver.finite_element().degree + 1),
                                     no_prescribed_fluxes, solver.solution(), indicators,
                                     solver.finite_element().component_mask(FEValuesExtractors::Vector(0)));
  parallel::distributed::GridRefinement::refine_and_coarsen_fixed_number(problem.triangulation, indicators, fraction,
                                                                          0.0);
  std::vector<std::string> marked;
  for (const auto& cell : problem.triangulation.active_cell_iterators())
    if (cell->is_locally_owned() && cell->refine_flag_set()) marked.push_back(cell->id().to_string());
  std::vector<std::string> all;
  for (const std::vector<std::string>& part : Utilities::MPI::all_gather(MPI_COMM_WORLD, marked))
    all.insert(all.end(), part.begin(), part.end());
  return all;
}

template <int dim>
HopperResult solve_hopper(const HopperSettings& s, const Rheology& rheology, const SolverProgress& progress) {
  HopperResult result;
  const double bulk_density = s.solid_fraction * s.grains.density;

  // @sect4{Solve}
  // The graded mesh, then each adaptive step on the mesh refined where the last state marks it, from the
  // Newtonian flow or, with grid sequencing, from the interpolant of that state.
  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<HopperProblem<dim>> problem = solve_sequenced<dim>(s, rheology, result.solver, progress);
  std::vector<std::vector<std::string>> adaptive_marks;
  for (unsigned int step = 0; step < s.adaptive_refinement_steps; ++step) {
    adaptive_marks.push_back(mark_for_refinement(*problem, s.adaptive_refinement_fraction));
    auto refined = std::make_unique<HopperProblem<dim>>(s, rheology, adaptive_marks);
    if (s.grid_sequencing) refined->solver->set_initial_state(*problem->solver);
    result.solver = refined->solver->solve(s.solver, progress.iteration);
    problem = std::move(refined);
  }
  const parallel::distributed::Triangulation<dim>& triangulation = problem->triangulation;
  const NonlinearStokesSolver<dim>* const solver = &*problem->solver;
  result.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.cells = triangulation.n_global_active_cells();
  result.dofs = solver->dof_handler().n_dofs();
  double smallest = std::numeric_limits<double>::infinity();
  for (const auto& cell : triangulation.active_cell_iterators())
    if (cell->is_locally_owned()) smallest = std::min(smallest, cell->diameter());
  result.cell_size = Utilities::MPI::min(smallest, MPI_COMM_WORLD) / std::sqrt(double(dim));

  // @sect4{Discharge rate and mass balance}
  // Q2-Q1 conserves mass weakly: the constant is a pressure test function, so int div u = 0, i.e. the flux out
  // of the orifice equals the flux in at the top, to the solver tolerance (the walls have u . n = 0).
  result.discharge_rate = boundary_mass_flux(*solver, orifice, bulk_density);
  result.inflow_rate = -boundary_mass_flux(*solver, top, bulk_density);

  // @sect4{Profiles and symmetry}
  // Sample points (x, y) lie in the plane x_1 = 0 in 3D (through the axis, parallel to a side wall). All points
  // are evaluated in one collective call (state_sampling.h): across the orifice, up the axis, and mirror pairs
  // (x, y), (-x, y) on a 9 x 20 lattice over the material.
  std::vector<Point<dim>> points;
  const auto add_point = [&](double x, double y) {
    Point<dim> p;
    p[0] = x;
    p[dim - 1] = y;
    points.push_back(p);
  };
  const unsigned int orifice_samples = 2 * (2u << s.refinement);
  for (unsigned int k = 0; k <= orifice_samples; ++k) {
    result.orifice_x.push_back(s.orifice_width * (double(k) / orifice_samples - 0.5));
    add_point(result.orifice_x.back(), 0.0);
  }
  const unsigned int axis_samples = 4 * std::max(1u, unsigned(std::lround(s.height / s.orifice_width)));
  for (unsigned int k = 0; k <= axis_samples; ++k) {
    result.axis_y.push_back(s.height * k / axis_samples);
    add_point(0.0, result.axis_y.back());
  }
  const std::size_t first_mirror_point = points.size();
  for (unsigned int j = 0; j < 20; ++j)
    for (unsigned int i = 1; i <= 9; ++i) {
      const double y = s.height * (j + 0.5) / 20.0, x = half_width_at(s, y) * i / 10.0;
      add_point(x, y);
      add_point(-x, y);
    }
  const std::vector<Tensor<1, dim + 1>> values = state_at(*solver, points, "hopper");
  for (std::size_t k = 0; k < result.orifice_x.size(); ++k) {
    result.orifice_velocity.push_back(-values[k][dim - 1]);
    result.orifice_pressure.push_back(values[k][dim]);
  }
  for (std::size_t k = 0; k < result.axis_y.size(); ++k) {
    const Tensor<1, dim + 1>& value = values[result.orifice_x.size() + k];
    result.axis_velocity.push_back(-value[dim - 1]);
    result.axis_pressure.push_back(value[dim]);
  }
  // u_0 must be odd in x, the other components even.
  double largest_difference = 0.0, largest_speed = 0.0;
  for (std::size_t k = first_mirror_point; k < points.size(); k += 2) {
    const Tensor<1, dim + 1>&value = values[k], &mirrored = values[k + 1];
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

HopperResult run_hopper(const HopperSettings& s, const Rheology& rheology, const SolverProgress& progress) {
  if (!(s.orifice_width > 0.0 && s.orifice_width < s.width))
    throw std::invalid_argument("the orifice must be narrower than the silo");
  if (!(s.half_angle > 0.0 && s.half_angle <= 90.0))
    throw std::invalid_argument("the hopper half-angle must lie in (0, 90] degrees");
  if (!(hopper_wedge_height(s) + 0.5 * s.orifice_width <= s.height))
    throw std::invalid_argument("the wedge (height (width - D) / (2 tan theta)) must end at least D/2 below the top");
  if (s.dimension == 2) return solve_hopper<2>(s, rheology, progress);
  if (s.dimension == 3) return solve_hopper<3>(s, rheology, progress);
  throw std::invalid_argument("the hopper is solved in 2 or 3 dimensions, not " + std::to_string(s.dimension));
}

}  // namespace bagnold::continuum
