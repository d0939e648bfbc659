#pragma once
// The DEM chute (Silbert et al. 2001, Phys. Rev. E 64:051302): monodisperse frictional spheres, or
// rigid bodies of one shape and size (Particles/Shape), flowing down a rough base of fixed spheres
// (for rigid bodies of their smallest dimension's diameter, so that none falls through it)
// inclined at theta, periodic along the flow (x) and across it (z), with y the depth direction
// (normal to the base). Gravity is tilted instead of the geometry: g = g (sin theta, -cos theta, 0).
//
// The engine's box is periodic in y as well; the box is made tall enough that nothing interacts
// across that boundary: the base sits at the bottom on a guard plane, and a reflecting lid plane
// lies above the fill height (the initial loose layer is twice as tall as the settled one, so
// saltating grains never reach it in a steady flow), two diameters below the top of the box.
//
// Protocol: the particles are placed at random (random sequential addition of their bounding
// spheres at solid fraction 0.3; rigid bodies with random orientations) above the base, settle
// under gravity normal to the base, then flow with gravity tilted. Depth profiles of the
// coarse-grained density, velocity and stress (homogenization/coarse_graining.h; the base's spheres
// count as solid and their contacts with the flow as contacts), a binned v_x(y)
// (homogenization/velocity_profile.h) and, for rigid bodies, the binned order parameter S(y) of
// their axes (homogenization/orientation_order.h) are averaged over the last part of the run.
// Times are in units of sqrt(d/g), d the (equivalent) diameter.
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "bagnold/dem/contact/presets.h"
#include "bagnold/homogenization/coarse_grained_average.h"
#include "particle_shape.h"

namespace bagnold::app {

struct DemChuteSettings {
  double diameter = 1e-3;                    // m; of the sphere of equal volume for rigid bodies
  ParticleShapeSettings shape;               // spheres, or rigid bodies of this shape
  dem::contact::Material material;           // density included
  dem::contact::NormalModel normal_model = dem::contact::NormalModel::hertz;
  double normal_stiffness = 0.0;             // linear model, N/m; 0: Hertz-equivalent at the impact speed scale
  double inclination = 0.4189;               // theta, rad (24 degrees)
  double depth = 20.0;                       // H, in d: the layer's height at solid fraction 0.6
  double length = 10.0, width = 10.0;        // periods along x and z, in d
  double base_thickness = 0.5;               // spread of the base sphere heights, in d
  bool flat_base = false;                    // no base spheres: the bed rests on the guard plane
  double gravity = 9.81;                     // m/s^2
  double wall_friction = 0.5;                // of the guard plane and the lid
  double time_step_factor = 0.02;            // of the pair contact time at the free-fall speed from the fill top
  double time_step = 0.0;                    // s; > 0 imposes dt
  double neighbor_skin = 0.2;                // in d
  double settle_time = 20.0, flow_time = 200.0, average_time = 100.0, sample_interval = 1.0;  // in sqrt(d/g)
  homogenization::KernelShape kernel = homogenization::KernelShape::gaussian;  // of the coarse graining
  double kernel_width = 0.5;                 // coarse-graining kernel width w, in d
  double bin_width = 1.0;                    // of the binned velocity profile, in d
  std::uint64_t seed = 1;
  int threads = 1;
};

struct DemChuteResult {
  // Depth profiles, averaged over the last average_time; heights above the base surface (the mean
  // height of the base sphere tops), m.
  std::vector<double> height, solid_fraction, velocity_x;       // coarse-grained, at the nodes
  std::vector<double> solid_fraction_stderr, velocity_x_stderr; // their blocking standard errors
  std::vector<Eigen::Vector3d> velocity;                        // m/s
  std::vector<Eigen::Matrix3d> kinetic_stress, contact_stress;  // Pa, compressive positive
  std::vector<double> bin_height, bin_velocity_x, bin_particles;  // binned v_x of the flowing particles
  // Rigid bodies: the order parameter S of the axes in each bin, the largest eigenvalue of the
  // bin's order tensor Q averaged over the window (empty for spheres).
  std::vector<double> bin_order_parameter;
  // The same fields as the library gives them (the profiles above are these, heights shifted).
  homogenization::CoarseGraining coarse_graining;
  homogenization::CoarseGrainedAverage fields;
  // Time series, one sample per sample_interval from the start of the flow.
  std::vector<double> time, kinetic_energy, mean_velocity_x;    // s, J per flowing sphere, m/s
  // Run facts.
  std::string contact_law;
  std::string shape;                         // the rigid bodies' shape name; empty for spheres
  std::size_t flowing = 0, base = 0;
  double base_surface = 0.0;                 // y of the base surface, m
  double box_height = 0.0, lid_height = 0.0; // m
  double time_step = 0.0, contact_time = 0.0, impact_speed_scale = 0.0, max_overlap = 0.0;
  double mean_velocity = 0.0, kinetic_energy_relative_change = 0.0;  // over the averaging window
  // The normal force of the base's contacts on the flowing particles per area of the base, Pa, mean
  // over the averaging window's samples and its blocking standard error.
  double basal_normal_stress = 0.0, basal_normal_stress_stderr = 0.0;
  std::uint64_t steps = 0, neighbor_builds = 0, samples = 0;
  double wall_time = 0.0, particle_steps_per_second = 0.0;
};

struct DemChuteProgress {
  double time, end_time, mean_velocity_x, elapsed_seconds;  // time in sqrt(d/g)
  const char* phase;
};

// Throws NumericalInstability (shear_cell.h) when an overlap exceeds 5% of a diameter (of the
// smallest dimension for rigid bodies) or a velocity is not finite; std::invalid_argument from the
// shape's own range checks.
DemChuteResult run_dem_chute(const DemChuteSettings& settings,
                             const std::function<void(const DemChuteProgress&)>& progress = {});

}  // namespace bagnold::app
