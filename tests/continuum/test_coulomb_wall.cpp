// The Coulomb friction wall (coulomb_wall.h) in the nonlinear Stokes solver, against the closed form of a
// uniform chute flow sliding on a friction base.
//
// Closed form. A layer of depth h on a slope theta, periodic along it, free on top, on a base with wall
// friction mu_w (x down the slope, z normal to it). The bulk is the Bagnold flow (bagnold_profile.h): the
// lithostatic pressure p = rho_b g cos(theta) (h - z), the shear stress rho_b g sin(theta) (h - z), mu(I) =
// tan(theta) at every depth, and u(z) = U + u_B(z) with u_B the no-slip Bagnold profile and U the slip speed.
// The base must carry the weight's component along the slope: mu_w p_+ U / sqrt(U^2 + u_r^2) = rho_b g
// sin(theta) h with p_+ the floored base pressure, so with r = tan(theta) p_b / p_+ / mu_w (below 1: the wall is
// rougher than the slope),
//   U = u_r r / sqrt(1 - r^2).
// The regularised Coulomb law is exact here, so the slip speed is a closed form in u_r; and the normal
// traction is exactly the pressure (D_zz = 0), so the approximation N = p is exact as well.
#include <gtest/gtest.h>

#include <deal.II/base/tensor_function.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <deal.II/numerics/vector_tools_point_value.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "../support/mpi_environment.h"
#include "bagnold/continuum/bagnold_profile.h"
#include "bagnold/continuum/coulomb_wall.h"
#include "bagnold/continuum/nonlinear_stokes.h"
#include "bagnold/fitting/granular_rheology.h"

namespace bc = bagnold::continuum;
using namespace dealii;

namespace {

constexpr double theta = 25.0 * std::numbers::pi / 180.0, depth = 0.01, phi = 0.6, g = 9.81;
const bc::GrainProperties grains{0.53e-3, 2450.0};

struct SlidingChute {
  double slip_speed = 0.0;          ///< u(0)
  double largest_profile_error = 0.0;  ///< max_z |u(z) - u(0) - u_B(z)| / u_B(h)
  double largest_normal_velocity = 0.0;  ///< max |u_z| at the base sample points
  bc::NonlinearSolverStatistics solver;
};

// One column of 32 square cells across the depth (the chute test's r = 5, where the Bagnold profile is
// within 1e-4 of exact), periodic in x, on a Coulomb base; the Jop et al. (2006) glass beads with the
// regularisation made negligible in the bulk.
SlidingChute slide(const bc::CoulombWall& wall) {
  const unsigned int cells = 32;
  Triangulation<2> triangulation;
  GridGenerator::subdivided_hyper_rectangle(triangulation, {1u, cells}, Point<2>(0.0, 0.0),
                                            Point<2>(depth / cells, depth), true);  // ids: 0 x=0, 1 x=L, 2 base, 3 top
  const double rho_b = phi * grains.density;
  const ConstantTensorFunction<1, 2> gravity(Tensor<1, 2>({rho_b * g * std::sin(theta), -rho_b * g * std::cos(theta)}));
  bc::StokesBoundaryConditions<2> boundary_conditions;
  boundary_conditions.friction[2] = wall;
  boundary_conditions.periodic.push_back({0, 1, 0});
  const bc::MuOfIRheology rheology(bagnold::fitting::jop_forterre_pouliquen_2006(), grains,
                                   bc::Regularization{1e-7 * std::sqrt(g / grains.diameter), 1e-9 * rho_b * g * depth});
  bc::NonlinearStokesSolver<2> solver(triangulation, rheology, gravity, boundary_conditions, 1.0);
  bc::NonlinearSolverSettings settings;
  settings.max_iterations = 200;
  SlidingChute result;
  result.solver = solver.solve(settings);

  const bc::BagnoldProfile bagnold{rheology.inertial_number_at_friction(std::tan(theta)), theta, depth, g, phi,
                                   grains.diameter, grains.density};
  Vector<double> value(3);
  const double x = 0.5 * depth / cells;
  VectorTools::point_value(solver.dof_handler(), solver.solution(), Point<2>(x, 0.0), value);
  result.slip_speed = value[0];
  result.largest_normal_velocity = std::abs(value[1]);
  for (unsigned int k = 1; k <= 64; ++k) {
    const double z = depth * k / 64.0;
    VectorTools::point_value(solver.dof_handler(), solver.solution(), Point<2>(x, z), value);
    result.largest_profile_error = std::max(
        result.largest_profile_error, std::abs(value[0] - result.slip_speed - bagnold.velocity(z)) / bagnold.surface_velocity());
  }
  return result;
}

double exact_slip_speed(const bc::CoulombWall& wall) {
  const double base_pressure = phi * grains.density * g * std::cos(theta) * depth;
  const double floored = 0.5 * (base_pressure + std::hypot(base_pressure, wall.pressure_floor));
  const double r = std::tan(theta) * base_pressure / floored / wall.friction_coefficient;
  return wall.slip_velocity * r / std::sqrt(1.0 - r * r);
}

}  // namespace

// Two wall frictions above tan(25 deg) = 0.466, at a slip scale u_r = 0.1 m/s that makes the slip comparable to
// the Bagnold surface speed (0.41 m/s): U = 0.258 m/s for mu_w = 0.5, 0.089 m/s for mu_w = 0.7. The slip speed
// is fixed by the integral force balance on the base, which the discrete solution satisfies exactly (the
// constant e_x is a velocity test function), so it must agree to the solver tolerance (1e-9 of the load;
// 1e-7 leaves a margin); the profile above it is the Bagnold profile to its discretisation error at 32 cells
// (1e-4 of the surface speed in the chute test). A sign error in the traction, a missing wall term or a
// Coulomb law without the pressure factor misses U by order one.
TEST(CoulombWall, SlidingChuteSlipsAtTheClosedFormSpeedOverTheBagnoldProfile) {
  for (const double mu_w : {0.5, 0.7}) {
    const bc::CoulombWall wall{mu_w, 0.1, 1e-9 * phi * grains.density * g * depth};
    const SlidingChute r = slide(wall);
    ASSERT_TRUE(r.solver.converged);
    const double exact = exact_slip_speed(wall);
    std::printf("mu_w = %.2f: slip %.9f m/s (exact %.9f, relative error %.2e), profile error %.2e, u_z(0) %.1e, "
                "%u Picard + %u Newton\n",
                mu_w, r.slip_speed, exact, std::abs(r.slip_speed / exact - 1.0), r.largest_profile_error,
                r.largest_normal_velocity, r.solver.picard_iterations, r.solver.newton_iterations);
    EXPECT_NEAR(r.slip_speed / exact, 1.0, 1e-7);
    EXPECT_LT(r.largest_profile_error, 1e-4);
    EXPECT_LT(r.largest_normal_velocity, 1e-12);
  }
}

// The slip law itself: beta = mu_w p_+ / sqrt(|u_t|^2 + u_r^2), so beta |u_t| -> mu_w p at slip much faster than
// u_r (Coulomb), beta -> mu_w p / u_r at rest (Navier slip); the pressure floor keeps it positive at p <= 0.
TEST(CoulombWall, SlipLawHasTheCoulombAndNavierLimits) {
  const bc::CoulombWall wall{0.4, 1e-3, 1.0};
  const bc::CoulombWallResponse sliding = bc::coulomb_wall_response(wall, 1.0, 1000.0);
  EXPECT_NEAR(sliding.slip_coefficient * 1.0 / (0.4 * 1000.0), 1.0, 1e-6);
  const bc::CoulombWallResponse resting = bc::coulomb_wall_response(wall, 0.0, 1000.0);
  EXPECT_NEAR(resting.slip_coefficient, 0.4 * 1000.0 / 1e-3, 1e-6 * resting.slip_coefficient);
  const bc::CoulombWallResponse tensile = bc::coulomb_wall_response(wall, 0.0, -1000.0);
  EXPECT_GT(tensile.slip_coefficient, 0.0);
  EXPECT_LT(tensile.slip_coefficient, 1e-3 * resting.slip_coefficient);
  // d beta / d p against a centred difference.
  const double dp = 1e-3;
  const double difference = (bc::coulomb_wall_response(wall, 0.3, 2.0 + dp).slip_coefficient -
                             bc::coulomb_wall_response(wall, 0.3, 2.0 - dp).slip_coefficient) / (2.0 * dp);
  EXPECT_NEAR(bc::coulomb_wall_response(wall, 0.3, 2.0).pressure_derivative, difference, 1e-6 * std::abs(difference));
}
