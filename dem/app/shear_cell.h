#pragma once
// Simple shear of spheres or rigid bodies in a Lees-Edwards box: set-up, run to a statistically
// converged steady state, and the averaged stresses and microstructure. Plain structs in and out; parameter files are parsed elsewhere.
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/numerical_failure.h"
#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/rigid/rigid_packing.h"
#include "bagnold/dem/rigid/narrow_phase_failure.h"
#include "bagnold/dem/vec3.h"
#include "particle_shape.h"
#include "shear_cell_microstructure.h"

namespace bagnold::app {

using dem::Tensor3;
using dem::Vec3;

enum class ShearControl { fixed_solid_fraction, fixed_pressure };

struct ShearCellSettings {
  // Particles
  ParticleShape shape = ParticleShape::sphere;
  double aspect_ratio = 1.0;   // L/d of the non-spherical shapes (rigid/body_shape.h)
  int spheres_per_particle = 5;  // of a glued-sphere rod
  double blockiness = 2.0;       // of a superquadric
  std::size_t number = 1000;
  double diameter = 1e-3;      // m; for non-spherical shapes the equal-volume sphere's diameter
  double size_spread = 0.0;    // diameters uniform in d (1 +- spread)
  // Material (density included)
  dem::contact::Material material;
  dem::contact::NormalModel normal_model = dem::contact::NormalModel::hertz;
  double normal_stiffness = 0.0;   // linear model only, N/m; 0: Hertz-equivalent at the impact speed scale
  // Shear cell
  ShearControl control = ShearControl::fixed_solid_fraction;
  double solid_fraction = 0.3;     // imposed (fixed_solid_fraction) or initial (fixed_pressure)
  double pressure = 1e3;           // imposed sigma_yy for fixed_pressure, Pa
  double shear_rate = 1000.0;      // 1/s
  Vec3 box_aspect{1, 1, 1};
  double servo_gain = 1.0;         // relative height change per unit strain per unit relative pressure error
  dem::RigidPackingStart packing_start = dem::RigidPackingStart::isotropic;  // of non-spherical shapes
  // Run
  double time_step_factor = 0.02;  // dt = factor * Hertz contact time at the impact speed scale
  double time_step = 0.0;          // s; > 0 imposes dt
  double neighbor_skin = 0.2;      // in diameters
  std::uint64_t max_steps = 100'000'000;
  double max_strain = 200.0;
  double min_steady_strain = 20.0; // shortest steady averaging window, strain units
  double target_relative_error = 0.02;
  double sample_strain = 0.01;     // strain between samples of the time series
  std::uint64_t seed = 1;
  int threads = 1;
  // Checkpoints and particle snapshots (0 switches an interval off). Both are taken between steps
  // and change nothing in the run; checkpoints only at the end of a sample.
  std::uint64_t checkpoint_interval_steps = 0;
  double checkpoint_interval_minutes = 0.0;   // of wall time
  double snapshot_interval_strain = 0.0;
  std::uint64_t snapshot_interval_steps = 0;
  // Snapshots also carry the contacts (pair tags, point, normal, force, branch vectors) of the
  // step they follow, as the sampler sees them: what `bagnold homogenize` needs for the
  // collisional stress, the fabric and the coordination (tangential history is not in positions).
  bool snapshot_contacts = false;
  // Output: the range of g(r) and the coarse-grained fields.
  MicrostructureSettings microstructure;
};

struct Estimate {
  double mean = 0.0;
  double standard_error = 0.0;
  double effective_samples = 0.0;  // n / (2 tau) of the blocking: independent samples the window is worth
};

struct ShearCellTimeSeries {
  std::vector<double> strain, pressure, shear_stress, pressure_kinetic, shear_stress_kinetic,
      granular_temperature, rotational_temperature, coordination_number, rattler_fraction, solid_fraction,
      box_height, max_overlap;
  // Non-spherical bodies only (empty for spheres): order parameter S of the symmetry axes, angle of
  // the director to the flow in the flow-gradient plane (rad), and A_eff.
  std::vector<double> order_parameter, director_angle, a_eff;
};

struct ShearCellResult {
  // Averages over the steady part
  Tensor3 stress, stress_kinetic, stress_collisional;  // Pa, compressive positive
  // Their blocking standard errors, component by component; the total's from its own series.
  Tensor3 stress_stderr, stress_kinetic_stderr, stress_collisional_stderr;
  Estimate pressure, shear_stress, normalized_pressure, normalized_shear_stress, friction_coefficient,
      granular_temperature, solid_fraction, inertial_number;
  // The same friction and inertial number on the normal stress of the shear plane, sigma_yy: what
  // an inclined layer's weight balances (tau / sigma_yy = tan theta), so the closure a chute needs.
  Estimate normal_stress_yy, friction_coefficient_yy, inertial_number_yy;
  // Over the same window: coordination and rattlers, fabrics and anisotropies, orientation order
  // and A_eff of non-spherical bodies, temperatures, g at contact, and the pooled distributions.
  ShearCellMicrostructure microstructure;
  std::size_t first_steady_sample = 0;  // the averaging window: samples from this one to the end
  double steady_from_strain = 0.0;
  double correlation_strain = 0.0;  // integrated correlation time of the shear stress, strain units
  bool converged = false;           // target relative error reached
  std::string stop_reason;
  // Run facts
  std::string contact_law;
  double time_step = 0.0, contact_time = 0.0, rayleigh_time = 0.0, impact_speed_scale = 0.0;
  double normal_stiffness = 0.0;    // linear model, N/m
  double shear_rate = 0.0, strain = 0.0, max_overlap = 0.0, max_approach_speed = 0.0;
  std::uint64_t steps = 0, neighbor_builds = 0;
  double wall_time = 0.0, particle_steps_per_second = 0.0;
  // CPU time of this session's shear phase (packing excluded; a resumed run counts from its resume)
  // and its particle-steps per CPU second: the cost measure of a loaded machine.
  double shear_cpu_time = 0.0, particle_steps_per_cpu_second = 0.0;
  Vec3 box_lengths;
  // Contacts the narrow phase could not resolve on the sampling steps (applied with no force), and
  // the pose of the first step's failing pair of the lowest tags.
  std::uint64_t unresolved_contacts = 0;
  std::optional<dem::NarrowPhaseFailure> first_unresolved;
  ShearCellTimeSeries series;
};

struct ShearCellProgress {
  std::uint64_t step;
  double strain, time, max_strain, pressure, shear_stress, elapsed_seconds;
};

// The run became numerically unstable (NaN, overlap beyond 5% of a diameter).
struct NumericalInstability : dem::NumericalFailure {
  using dem::NumericalFailure::NumericalFailure;
};

// The glued-sphere rod of the settings (Shape = glued spheres); throws std::invalid_argument for
// sizes outside GluedSphereRodBody's range.
inline dem::GluedSphereRodBody glued_sphere_rod(const ShearCellSettings& s) {
  return dem::GluedSphereRodBody::from_equivalent_diameter(s.diameter, s.aspect_ratio, s.spheres_per_particle);
}

// The superquadric of the settings (Shape = superquadric).
inline dem::SuperquadricBody superquadric_body(const ShearCellSettings& s) {
  return dem::SuperquadricBody::from_equivalent_diameter(s.diameter, s.aspect_ratio, s.blockiness);
}

ShearCellResult run_shear_cell(const ShearCellSettings& settings,
                               const std::function<void(const ShearCellProgress&)>& progress = {});

struct ShearCellState;  // shear_cell_state.h

// What the runner hands out while it runs. `checkpoint` is called when one is due (settings'
// intervals), `snapshot` at the start, when one is due and at the end, with the state's
// `snapshots` ending in the one to write.
struct ShearCellHooks {
  std::function<void(const ShearCellProgress&)> progress;
  std::function<void(const dem::RigidPackingProgress&)> packing;  // non-spherical shapes' packing
  std::function<void(const ShearCellState&)> checkpoint;
  std::function<void(const ShearCellState&)> snapshot;
};

// As above; with `resume`, continues from that state (a checkpoint of a run with these settings)
// instead of starting from a fresh packing.
ShearCellResult run_shear_cell(const ShearCellSettings& settings, const ShearCellHooks& hooks,
                               const ShearCellState* resume = nullptr);

}  // namespace bagnold::app
