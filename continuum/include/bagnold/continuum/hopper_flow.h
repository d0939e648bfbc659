/**
 * @file
 * @brief The hopper scene: steady discharge of a mu(I) material from a silo kept full (2D, or 3D with a
 *        square cross-section), through an orifice in its bottom, giving the discharge rate W(D) to compare
 *        with Beverloo's law.
 *
 * Geometry (x across, y up, the orifice centred on the axis x = 0 at y = 0; in 3D x_0, x_1 across and x_2 up,
 * the section and the orifice squares). A vertical section of width `width` stands on either a flat bottom
 * with an orifice of width D (half-angle 90 degrees: a flat-bottomed silo; a D x D hole in 3D) or a wedge
 * whose walls make the half-angle theta with the vertical and meet the orifice plane at x = +-D/2 (a wedge
 * hopper, whose bottom is the orifice; a square pyramid frustum in 3D). `height` is the height of the top
 * above the orifice.
 *
 * Boundary conditions of the "silo kept full" (design note continuum-solver.md, section 3.3):
 *  - top: the traction sigma n = -p_top n (p_top = 0: a level free surface that the material crosses at the
 *    rate it leaves, i.e. a silo refilled from above as fast as it drains);
 *  - orifice: sigma n = 0 (the do-nothing outflow; the material leaves at zero pressure);
 *  - walls: no slip (the velocity of the material at a rough wall is zero), or Coulomb friction walls
 *    (coulomb_wall.h: no flow through them, a tangential traction mu_w p opposing the slip). See
 *    HopperSettings::wall_friction.
 * Gravity acts on the bulk density phi rho_s, and the convective inertia rho_b (u . grad) u is kept: above the
 * orifice the pressure falls to zero and the grains accelerate in (near) free fall, which a Stokes flow cannot
 * describe. The discharge rate is W = rho_b int_orifice u . n ds (kg/s per metre of depth in 2D, kg/s in 3D).
 *
 * Plain structures in and out (no deal.II types), so that the command layer and the tests drive it directly.
 */
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "bagnold/continuum/coulomb_wall.h"
#include "bagnold/continuum/nonlinear_solver_control.h"
#include "bagnold/continuum/rheology.h"
#include "bagnold/continuum/solver_progress.h"

namespace bagnold::continuum {

struct HopperSettings {
  unsigned int dimension = 2;   ///< 2 (a plane silo, per metre of depth) or 3 (a square silo)
  double width = 0.1;           ///< width of the vertical section; m
  double height = 0.2;          ///< height of the top above the orifice (the fill height); m
  double orifice_width = 0.02;  ///< D; m
  /// Angle between a hopper wall and the vertical; degrees. 90: a flat-bottomed silo; below 90 a wedge of
  /// height (width - D) / (2 tan theta) under the vertical section.
  double half_angle = 90.0;
  double top_pressure = 0.0;    ///< p_top of the traction at the top; Pa
  double gravity = 9.81;        ///< m/s^2
  double solid_fraction = 0.6;  ///< phi; the bulk density is phi rho_s
  GrainProperties grains;       ///< d and rho_s, as used by the rheology
  /// The wall law of the walls and the bottom: none, no slip; else Coulomb friction walls.
  std::optional<CoulombWall> wall_friction;
  /// Cells across the orifice of the coarse mesh are 2 * 2^refinement (square cells of width D / 2 before
  /// refinement).
  unsigned int refinement = 2;
  /// Extra refinement levels in a shrinking neighbourhood of each orifice corner, where the stress is singular.
  unsigned int orifice_refinement = 2;
  /// Solve-estimate-refine cycles after the first solve: Kelly's indicator of the jumps of the velocity
  /// gradient (of the strain rate) marks the cells, the fraction below of them with the largest indicators is
  /// refined, and the problem is solved again (from the Newtonian flow, or with grid sequencing from the
  /// previous state). 0: the graded mesh above only.
  unsigned int adaptive_refinement_steps = 0;
  double adaptive_refinement_fraction = 0.3;
  /// Grid sequencing: with refinement > 0, solve first with one global refinement less (recursively), and
  /// start each finer mesh (and each adaptive step) from the interpolant of the coarser state, not from the
  /// Newtonian flow. The converged state is the same either way.
  bool grid_sequencing = false;
  /// kappa of the numerical viscosity kappa rho_b h sqrt(g h) in the cells along the top
  /// (StokesBoundaryConditions::cell_viscosity); 0: none. The command's default is 0.1
  /// (Mesh/Top cell viscosity): from Refinement 3 on Newton stalls without it, at the top corners.
  double top_cell_viscosity = 0.0;
  NonlinearSolverSettings solver;
  /// Where the VTU/PVD files go (written only after the solve converged); empty: no files.
  std::string output_directory;
};

struct HopperResult {
  double discharge_rate = 0.0;  ///< W = rho_b int_orifice u . n ds; kg/(m s) in 2D, kg/s in 3D
  double inflow_rate = 0.0;     ///< rho_b int_top (-u . n) ds, equal to W by mass conservation; as W
  /// max over mirror pairs of sample points of |u(x, y) - M u(-x, y)| / max |u|, M the mirror image: zero for
  /// a flow symmetric about the axis.
  double velocity_asymmetry = 0.0;
  std::vector<double> orifice_x;         ///< sample points across the orifice (x_1 = 0 in 3D); m
  std::vector<double> orifice_velocity;  ///< downward velocity -u_y there; m/s
  std::vector<double> orifice_pressure;  ///< pressure there; Pa
  std::vector<double> axis_y;            ///< sample heights on the vertical axis; m
  std::vector<double> axis_velocity;     ///< downward velocity -u_y there; m/s
  std::vector<double> axis_pressure;     ///< pressure there; Pa
  double cell_size = 0.0;                ///< the smallest cell (near the orifice corners); m
  unsigned int cells = 0;
  std::size_t dofs = 0;
  NonlinearSolverStatistics solver;
  std::size_t quadrature_points = 0, points_outside_validity = 0, points_ill_posed = 0;
  double min_inertial_number = 0.0, max_inertial_number = 0.0;
  double solve_seconds = 0.0;
  std::vector<std::string> output_files;  ///< VTU and PVD written
};

/// Solves on a mesh distributed over the processes of MPI_COMM_WORLD (p4est): every process calls it and gets the
/// whole result (discharge rate, samples and counts are global). Throws std::invalid_argument for a geometry
/// that cannot be meshed (D not below the width, a wedge not below the top), NonlinearSolverFailure when the
/// iteration does not converge (nothing is written then).
HopperResult run_hopper(const HopperSettings& settings, const Rheology& rheology, const SolverProgress& progress = {});

/// Height of the wedge under the vertical section, (width - D) / (2 tan theta); 0 for a flat bottom.
double hopper_wedge_height(const HopperSettings& settings);

}  // namespace bagnold::continuum
