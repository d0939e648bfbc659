#pragma once
// A DEM scene assembled from parts: a box, walls (some of them a gate removed when the discharge
// starts), gravity, insertion regions and outflow regions. The hopper preset builds one
// (dem_hopper.h); Scene/Preset = none reads one from the parameter file.
//
// The engine's box is periodic in every direction: a scene bounds what must not cross it with
// walls, and removes particles through outflow regions before they could wrap.
//
// Protocol (times in sqrt(d/g), d the largest diameter):
//   fill      the insertions pour until each has placed its count (at most fill_time);
//   settle    until the mean speed falls below 0.01 sqrt(g d) (at most settle_time);
//   discharge the gate walls are taken away and the run goes on for discharge_time; with refill,
//             every particle that leaves is poured in again by insertion 0, so the fill level
//             and the flow stay steady.
// Every particle that enters an outflow region is removed and recorded. The discharge rate is the
// mean of the mass discharged per sample interval over the steady window: from the end of the
// start-up transient (MSER-5 on the rate series) to the end of the run, or (without refill) to
// the first sample at which the particles left in the scene fall below 40% of the fill, after
// which the fill is too low for a steady flow. Its standard error is the blocking estimate.
#include <functional>
#include <string>
#include <vector>

#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/insertion.h"
#include "bagnold/dem/outflow.h"
#include "bagnold/dem/walls/wall.h"
#include "particle_shape.h"

namespace bagnold::app {

struct DemScene {
  std::string name;                              // "hopper", "none"
  dem::Vec3 box;                                 // periodic box lengths, m
  std::vector<dem::Wall> walls, gate;
  dem::Vec3 gravity;                             // m/s^2
  std::vector<dem::InsertionRequest> insertions;
  std::vector<dem::Region> outflows;
  bool refill = false;
  double wall_friction = 0.5;
  // Where the bulk density of the fill is measured when the discharge starts (mass of the centres
  // inside the box over bulk_volume, the part of the box inside the silo); volume 0: not measured.
  dem::Region bulk_region;
  double bulk_volume = 0.0;
};

struct DemSceneRun {
  dem::contact::Material material;
  dem::contact::NormalModel normal_model = dem::contact::NormalModel::hertz;
  double normal_stiffness = 0.0;           // linear model, N/m; 0: Hertz-equivalent at the impact speed scale
  double time_step_factor = 0.02, time_step = 0.0;
  double neighbor_skin = 0.2;               // in largest diameters
  double fill_time = 100.0;                 // the longest fill: an insertion not done by then stops, sqrt(d/g)
  double settle_time = 50.0, discharge_time = 100.0, sample_interval = 1.0;  // sqrt(d/g)
  double exchange_interval = 0.05;          // between insertions and removals, sqrt(d/g)
  int threads = 1;
  // Spheres, or rigid bodies of this shape with the insertions' diameters as their equivalent
  // diameters (each body the shape scaled, RigidBodyStore::scale), poured with random orientations;
  // they touch every kind of wall (walls/rigid_wall_touches.h, walls/rigid_cone_touches.h).
  ParticleShapeSettings shape;
};

struct DemSceneResult {
  // Time series of the discharge, one sample per interval from the start of the discharge.
  std::vector<double> time, discharged_mass, particles;  // s, kg (cumulative), count in the scene
  std::vector<double> rate;                             // mass discharged in the interval / interval, kg/s
  std::vector<std::vector<double>> discharged_mass_by_type;  // [type][sample], kg, cumulative
  // [sample][wall]: the force and the torque the particles exert on each of the scene's walls (the
  // gate's not), at the sample's last force evaluation; torques about each wall's reference point
  // (dem::WallLoads).
  std::vector<std::vector<dem::Vec3>> wall_force, wall_torque;  // N, N m
  std::vector<double> inserted_mass_by_type;            // kg over the whole run
  std::vector<dem::Departure> departures;               // of the discharge, times from the gate's opening
  double discharge_rate = 0.0, discharge_rate_stderr = 0.0;  // kg/s
  double window_start = 0.0, window_end = 0.0;          // s from the start of the discharge
  bool steady = false;
  // Mass balance: inserted = in the scene + removed, at the end.
  double inserted_mass = 0.0, mass_in_scene = 0.0, removed_mass = 0.0;
  double fill_mass = 0.0;                               // in the scene when the discharge started
  double bulk_density = 0.0;                            // kg/m^3, of the fill (DemScene::bulk_region)
  std::size_t filled_particles = 0, inserted = 0, removed = 0;
  double fill_end_time = 0.0, settle_end_time = 0.0;    // s
  std::string contact_law;
  double time_step = 0.0, contact_time = 0.0, impact_speed_scale = 0.0, max_overlap = 0.0;
  std::uint64_t steps = 0, neighbor_builds = 0;
  double wall_time = 0.0, particle_steps_per_second = 0.0;
  double max_diameter = 0.0;
};

struct DemSceneProgress {
  double time, elapsed_seconds;  // time in sqrt(d/g)
  std::size_t particles;
  double discharged_mass;
  const char* phase;
};

// Throws NumericalInstability (shear_cell.h) when an overlap exceeds 5% of a diameter (of the
// smallest dimension for rigid bodies) or a velocity is not finite, std::invalid_argument for a
// scene the engine cannot hold (rigid bodies: several densities).
DemSceneResult run_dem_scene(const DemScene& scene, const DemSceneRun& run,
                             const std::function<void(const DemSceneProgress&)>& progress = {});

}  // namespace bagnold::app
