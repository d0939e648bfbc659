#include "shear_cell.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <type_traits>
#include <utility>

#include <sys/resource.h>

#include "bagnold/dem/packing.h"
#include "bagnold/dem/random.h"
#include "bagnold/dem/rigid/rigid_body_simulation.h"
#include "bagnold/dem/rigid/rigid_packing.h"
#include "bagnold/dem/sphere_simulation.h"
#include "bagnold/dem/time_step.h"
#include "bagnold/fitting/kinetic_theory.h"
#include "bagnold/homogenization/engine_contact_samples.h"
#include "bagnold/homogenization/engine_particle_samples.h"
#include "bagnold/homogenization/snapshot_stress.h"
#include "bagnold/homogenization/time_series_statistics.h"
#include "shear_cell_averages.h"
#include "shear_cell_state.h"

namespace bagnold::app {

namespace {

using Clock = std::chrono::steady_clock;
namespace hom = bagnold::homogenization;
namespace kt = bagnold::fitting::kinetic_theory;

// Typical normal speed of impacts in simple shear: at least the shear velocity across one diameter,
// and for dilute inelastic flow the thermal speed 2 sqrt(T) of smooth-sphere kinetic theory (Lun et
// al. 1984 with the Carnahan-Starling g0), which is far larger there (T/(d gamma)^2 ~ 1/(nu^2 (1-e^2))).
// Frictional spheres are cooler, so this errs on the side of a smaller time step.
double impact_speed_scale(const ShearCellSettings& s, double box_height) {
  const double shear_speed = s.shear_rate * s.diameter;
  double v = shear_speed;
  if (s.material.restitution < 1.0) {
    const double nu = s.solid_fraction;
    const auto c = kt::lun_1984(nu, s.material.restitution, kt::g0_carnahan_starling(nu));
    v = std::max(v, 2.0 * std::sqrt(kt::simple_shear(c).temperature) * shear_speed);
  }
  return std::min(v, s.shear_rate * box_height);  // no impact is faster than the box's velocity difference
}

// The particles of a sphere or rigid-body simulation as the homogenization library takes them,
// gathered on the run's threads.
template <class Simulation>
std::vector<hom::ParticleSample> particle_samples(const Simulation& sim, int threads) {
  if constexpr (requires { sim.state().orientation; })
    return hom::particle_samples(sim.state(), sim.shape(), threads);
  else
    return hom::particle_samples(sim.particles(), threads);
}

// Its contacts, re-evaluated on copies of their history (engine_contact_samples.h); called from the
// step's before_forces hook, so that they carry the forces the step applies.
template <class Simulation>
std::vector<hom::ContactSample> contact_samples(const Simulation& sim, int threads) {
  if constexpr (requires { sim.state().orientation; })
    return hom::rigid_contact_samples(sim.state(), sim.shape(), sim.box(), sim.neighbors(), sim.law(), sim.time_step(),
                                      threads);
  else
    return hom::sphere_contact_samples(sim.particles(), sim.box(), sim.neighbors(), sim.law(), sim.time_step(),
                                       threads);
}

// CPU seconds (user + system, all threads) this process has used: unlike the wall time, what a
// run costs on a machine shared with other jobs.
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto seconds = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  return seconds(u.ru_utime) + seconds(u.ru_stime);
}

double sum_volume(const dem::ParticleStore& p) {
  double v = 0.0;
  for (double r : p.radius) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return v;
}

// The simulation's part of the run's state (shear_cell_state.h), taken out for checkpoints and
// snapshots (these need no neighbour list) and put back on resuming.
template <class Simulation>
void capture_simulation(const Simulation& sim, bool with_neighbors, ShearCellState& st) {
  st.particles = sim.particles();
  if constexpr (requires { sim.state().orientation; }) {
    st.orientation = sim.state().orientation;
    st.angular_momentum = sim.state().angular_momentum;
    st.principal_moments = sim.state().inertia.moments;
    st.scale = sim.state().scale;
  }
  st.box_lengths = sim.box().lengths();
  st.box_offset = sim.box().offset();
  st.box_strain = sim.box().strain();
  if (with_neighbors) st.neighbors = sim.neighbors().state();
  if constexpr (requires { sim.capsule_candidates(); })
    if (with_neighbors) {
      st.candidates = sim.capsule_candidates().state();
      st.margins = sim.separation_margins().state();
    }
  st.steps = sim.steps();
}

// Frees the copies again: the runner's own part of the state is all it keeps between calls.
void release_simulation(ShearCellState& st) {
  st.particles = {};
  st.orientation = {};
  st.angular_momentum = {};
  st.neighbors = {};
  st.candidates.reset();
  st.margins.reset();
}

template <class Simulation>
void restore_simulation(const ShearCellState& st, Simulation& sim) {
  dem::LeesEdwardsBox box(st.box_lengths, sim.box().shear_rate());
  box.set_offset_and_strain(st.box_offset, st.box_strain);
  if constexpr (requires { sim.state().orientation; }) {
    sim.state().bodies = st.particles;
    sim.state().orientation = st.orientation;
    sim.state().angular_momentum = st.angular_momentum;
    sim.state().scale = st.scale;
    sim.restore(box, st.neighbors, st.steps, st.candidates, st.margins);
  } else {
    sim.particles() = st.particles;
    sim.restore(box, st.neighbors, st.steps);
  }
}

// Shears `sim` (a SphereSimulation or a RigidBodySimulation) to a steady state and averages. `run`
// holds the runner's state: empty for a fresh run, a checkpoint's for a resumed one.
template <class Simulation>
ShearCellResult run_steady_shear(const ShearCellSettings& s, Simulation& sim, double solid_volume,
                                 ShearCellResult result, ShearCellState& run, const ShearCellHooks& hooks) {
  const Clock::time_point start = Clock::now();
  const double cpu_start = process_cpu_seconds();
  const std::uint64_t steps_start = sim.steps();
  const double wall_time_before = run.wall_time;
  const auto wall_time = [&] { return wall_time_before + std::chrono::duration<double>(Clock::now() - start).count(); };
  const double dt = result.time_step;
  const std::uint64_t steps_per_sample =
      std::max<std::uint64_t>(1, std::llround(s.sample_strain / (s.shear_rate * dt)));
  const bool servo = s.control == ShearControl::fixed_pressure;
  const std::uint64_t servo_interval = std::min<std::uint64_t>(steps_per_sample, 10);
  const std::size_t samples_per_check = std::max<std::size_t>(1, std::llround(1.0 / s.sample_strain));

  MicrostructureSettings sampling = s.microstructure;
  sampling.threads = s.threads;
  MicrostructureSampler microstructure(s.diameter, s.material.friction > 0.0, sampling, run.microstructure);
  std::vector<hom::ContactSample> contacts;  // of the sampling step, taken where its forces are computed
  ShearCellTimeSeries& ts = run.series;
  Clock::time_point last_report = start, last_checkpoint = start;
  std::uint64_t last_checkpoint_step = sim.steps();
  std::string stop_reason;
  hom::SteadyStateAverage p_avg{}, tau_avg{};

  const auto sample_now = [&]() {
    const auto& box = sim.box();
    const dem::ContactSums& c = sim.contact_sums();
    const MicrostructureSampler::Sample m = microstructure.add(particle_samples(sim, s.threads), contacts, box);
    const Eigen::Matrix3d total = m.kinetic_stress + m.contact_stress;
    const double p = hom::pressure(total), tau = hom::shear_stress(total);
    run.max_overlap = std::max(run.max_overlap, c.max_overlap_ratio);
    run.max_approach_speed = std::max(run.max_approach_speed, c.max_approach_speed);
    if (!std::isfinite(p) || !std::isfinite(tau) || c.max_overlap_ratio > 0.05) {
      std::ostringstream m;
      m << "the run became unstable at step " << sim.steps() << " (strain " << box.strain() << "): ";
      if (!std::isfinite(p) || !std::isfinite(tau))
        m << "the stress is not finite";
      else
        m << "an overlap reached " << 100.0 * c.max_overlap_ratio << "% of a diameter (limit 5%)";
      m << ". The time step " << dt << " s resolves the contact time " << result.contact_time
        << " s at the impact speed scale " << result.impact_speed_scale << " m/s in "
        << result.contact_time / dt << " steps; the fastest impact seen was " << c.max_approach_speed << " m/s. ";
      // A Hertz contact lasts t_c ~ v^(-1/5): resolved in 10 or more steps even at the fastest impact,
      // a deep overlap is the grains' softness, delta/d ~ (rho v^2 / E*)^(2/5), not the integrator's.
      const double fastest_steps =
          result.contact_time / dt * std::pow(result.impact_speed_scale / std::max(c.max_approach_speed, 1e-300), 0.2);
      if (std::isfinite(p) && std::isfinite(tau) && s.normal_model == dem::contact::NormalModel::hertz &&
          fastest_steps >= 10.0)
        m << "That contact is resolved in " << fastest_steps << " steps: the grains are too soft for such impacts "
          << "(a Hertz impact at speed v presses them by delta/d ~ (rho v^2 / E*)^(2/5)): raise Material/Young "
          << "modulus (now " << s.material.young_modulus << " Pa) or lower Shear cell/Shear rate.";
      else {
        m << "Keep at least 20 steps per contact: lower Run/Time step factor (now " << dt / result.contact_time
          << ") or Run/Time step";
        if (s.normal_model == dem::contact::NormalModel::linear) m << ", or stiffen Material/Normal stiffness";
        m << ".";
      }
      throw NumericalInstability(m.str());
    }
    // A contact the narrow phase cannot resolve carries no force; the run goes on and reports them
    // at the end, with the first failing pose in the results (shear_cell_output.cpp).
    run.unresolved_contacts += c.unresolved_contacts;
    if (c.unresolved_pose && !run.first_unresolved) {
      run.first_unresolved = *c.unresolved_pose;
      run.first_unresolved->step = sim.steps();
      run.first_unresolved->strain = box.strain();
      if (s.shape == ParticleShape::superquadric) {
        const dem::SuperquadricBody body = superquadric_body(s);
        run.first_unresolved->half_axes = body.half_axes();
        run.first_unresolved->blockiness = body.blockiness;
      }
    }
    record_sample(m, box, solid_volume, c.max_overlap_ratio, run);
  };

  // Snapshots at the first step past each multiple of the strain interval and every so many steps,
  // with (settings' snapshot_contacts) the contacts of that step, taken where it computes its
  // forces as the sampler's are; the first snapshot's are those of the state as it starts.
  const bool snapshot_contacts = hooks.snapshot && s.snapshot_contacts;
  std::vector<hom::ContactSample> contacts_of_snapshot;
  const auto snapshot = [&]() {
    run.snapshots.push_back({sim.steps(), sim.box().strain(), sim.box().strain() / s.shear_rate});
    run.wall_time = wall_time();
    capture_simulation(sim, false, run);
    if (snapshot_contacts) run.snapshot_contacts = std::move(contacts_of_snapshot);
    hooks.snapshot(run);
    release_simulation(run);
    run.snapshot_contacts = {};
  };
  // Due after the step that ends at `steps` (the box's strain is that step's from its start).
  const auto snapshot_due = [&](std::uint64_t steps) {
    if (!hooks.snapshot) return false;
    if (run.snapshots.empty()) return true;
    const SnapshotRecord& last = run.snapshots.back();
    const double w = s.snapshot_interval_strain;
    return (s.snapshot_interval_steps > 0 && steps - last.step >= s.snapshot_interval_steps) ||
           (w > 0 && std::floor(sim.box().strain() / w) > std::floor(last.strain / w));
  };
  const auto checkpoint_due = [&]() {
    if (!hooks.checkpoint) return false;
    return (s.checkpoint_interval_steps > 0 && sim.steps() - last_checkpoint_step >= s.checkpoint_interval_steps) ||
           (s.checkpoint_interval_minutes > 0 &&
            Clock::now() - last_checkpoint > std::chrono::duration<double>(60.0 * s.checkpoint_interval_minutes));
  };

  if (snapshot_due(sim.steps())) {
    if (snapshot_contacts) contacts_of_snapshot = contact_samples(sim, s.threads);
    snapshot();
  }
  while (true) {
    for (std::uint64_t k = 1; k <= steps_per_sample; ++k) {
      const bool servo_step = servo && k % servo_interval == 0, sample_step = k == steps_per_sample;
      const auto take_contacts = [&](const Simulation& at_forces) {
        if (sample_step) contacts = contact_samples(at_forces, s.threads);
        if (snapshot_contacts && snapshot_due(at_forces.steps() + 1))
          contacts_of_snapshot = sample_step ? contacts : contact_samples(at_forces, s.threads);
      };
      if (sample_step || snapshot_contacts)
        sim.step(sample_step || servo_step, take_contacts);
      else
        sim.step(servo_step);
      if (servo_step) {
        // Height servo on sigma_yy: relative height rate = gain * shear_rate * (sigma_yy - P) / P,
        // limited to 0.1% per update so that a stress spike cannot collapse the box.
        const auto& box = sim.box();
        const hom::SimpleShearFlow flow{s.shear_rate, 0.5 * box.lengths().y};
        const double syy = hom::kinetic_stress(particle_samples(sim, s.threads), box.volume(), flow)(1, 1) +
                           sim.contact_sums().virial.a[1][1] / box.volume();
        const double rate = s.servo_gain * s.shear_rate * (syy - s.pressure) / s.pressure;
        sim.scale_height(1.0 + std::clamp(rate * dt * double(servo_interval), -1e-3, 1e-3));
      }
      if (snapshot_due(sim.steps())) snapshot();
    }
    sample_now();
    const double strain = sim.box().strain();

    if (ts.strain.size() % samples_per_check == 0) {
      p_avg = hom::steady_state_average(ts.pressure);
      tau_avg = hom::steady_state_average(ts.shear_stress);
      const bool steady = p_avg.detection.steady && tau_avg.detection.steady;
      const std::size_t first = std::max(p_avg.detection.first_steady_sample, tau_avg.detection.first_steady_sample);
      const double steady_strain = strain - ts.strain[first];
      if (steady && steady_strain >= s.min_steady_strain && p_avg.average.plateau && tau_avg.average.plateau &&
          p_avg.relative_error() <= s.target_relative_error && tau_avg.relative_error() <= s.target_relative_error) {
        result.converged = true;
        stop_reason = "target relative error reached";
      }
    }
    if (hooks.progress && (Clock::now() - last_report > std::chrono::seconds(2) || !stop_reason.empty())) {
      last_report = Clock::now();
      hooks.progress({sim.steps(), strain, strain / s.shear_rate, s.max_strain, ts.pressure.back(),
                      ts.shear_stress.back(), wall_time()});
    }
    if (!stop_reason.empty()) break;
    if (strain >= s.max_strain) { stop_reason = "maximum strain reached"; break; }
    if (sim.steps() >= s.max_steps) { stop_reason = "maximum number of steps reached"; break; }
    if (checkpoint_due()) {
      run.wall_time = wall_time();
      capture_simulation(sim, true, run);
      hooks.checkpoint(run);
      release_simulation(run);
      last_checkpoint = Clock::now();
      last_checkpoint_step = sim.steps();
    }
    contacts = std::vector<hom::ContactSample>();  // 13 MB at 40k spheres: not held until the next sample
  }
  if (hooks.snapshot && run.snapshots.back().step != sim.steps()) {
    contacts_of_snapshot = contacts;  // the run ends on a sample
    snapshot();
  }
  contacts = std::vector<hom::ContactSample>();  // before the averages: the run's peak memory is otherwise here

  average_steady_state(s, run, microstructure, result);
  result.stop_reason = stop_reason;
  result.strain = sim.box().strain();
  result.steps = sim.steps();
  result.neighbor_builds = sim.neighbors().builds();
  result.box_lengths = sim.box().lengths();
  result.max_overlap = run.max_overlap;
  result.max_approach_speed = run.max_approach_speed;
  result.unresolved_contacts = run.unresolved_contacts;
  result.first_unresolved = run.first_unresolved;
  result.wall_time = wall_time();
  result.particle_steps_per_second = double(result.steps) * double(s.number) / result.wall_time;
  result.shear_cpu_time = process_cpu_seconds() - cpu_start;
  result.particle_steps_per_cpu_second = double(result.steps - steps_start) * double(s.number) / result.shear_cpu_time;
  return result;
}

// Time step and contact law from the impact of two bodies of effective mass m_eff on the effective
// radius r_eff, at the impact speed scale.
dem::contact::PresetLaw choose_time_step_and_law(const ShearCellSettings& s, double m_eff, double r_eff,
                                                 double box_height, ShearCellResult& result) {
  const double r = 0.5 * s.diameter;
  const double e_star = dem::contact::effective_modulus(s.material);
  result.impact_speed_scale = impact_speed_scale(s, box_height);
  result.rayleigh_time = dem::rayleigh_time(r, s.material.density, s.material.young_modulus, s.material.poisson_ratio);
  if (s.normal_model == dem::contact::NormalModel::hertz) {
    result.contact_time = dem::hertz_contact_time(m_eff, r_eff, e_star, result.impact_speed_scale);
  } else {
    result.normal_stiffness = s.normal_stiffness > 0.0
                                  ? s.normal_stiffness
                                  : dem::hertz_equivalent_stiffness(m_eff, r_eff, e_star, result.impact_speed_scale);
    result.contact_time = dem::linear_contact_time(m_eff, result.normal_stiffness);
  }
  result.time_step = s.time_step > 0.0 ? s.time_step : s.time_step_factor * result.contact_time;
  const dem::contact::PresetLaw law = dem::contact::make_contact_law(s.normal_model, s.material, result.normal_stiffness);
  result.contact_law = dem::contact::describe(law);
  return law;
}

// Start from the mean shear flow plus small random fluctuations (10% of the shear velocity across a
// diameter), so the first collisions are not all synchronous.
void set_initial_velocities(const ShearCellSettings& s, double box_height, dem::ParticleStore& p) {
  dem::Random rng(s.seed ^ 0x5DEECE66DULL);
  const double fluctuation = 0.1 * s.shear_rate * s.diameter;
  std::vector<Vec3> noise(p.size());
  Vec3 mean{};
  for (Vec3& n : noise) {
    n = fluctuation * Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    mean += (1.0 / double(p.size())) * n;
  }
  // Zero momentum relative to the mean flow: Lees-Edwards dynamics conserve it, so the mean flow
  // cannot drift.
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.velocity[i] = Vec3{s.shear_rate * (p.position[i].y - 0.5 * box_height), 0, 0} + noise[i] - mean;
    p.angular_velocity[i] = {0, 0, -0.5 * s.shear_rate};
  }
}

// A fresh run starts from a packing; a resumed one from the checkpoint's particles (the packing
// is not redone), which the simulation is then rewound to.
ShearCellResult run_spheres(const ShearCellSettings& s, const ShearCellHooks& hooks, const ShearCellState* resume) {
  ShearCellState run;
  dem::ParticleStore particles;
  Vec3 box_lengths;
  if (resume) {
    run = *resume;
    particles = resume->particles;
    box_lengths = resume->box_lengths;
  } else {
    dem::PackingRequest request;
    request.number = s.number;
    request.diameter = s.diameter;
    request.size_spread = s.size_spread;
    request.density = s.material.density;
    request.solid_fraction = s.solid_fraction;
    request.box_aspect = s.box_aspect;
    request.seed = s.seed;
    request.threads = s.threads;
    dem::Packing packing = dem::generate_packing(request);
    particles = std::move(packing.particles);
    box_lengths = packing.box_lengths;
    run.initial_box_height = box_lengths.y;
    set_initial_velocities(s, box_lengths.y, particles);
  }

  ShearCellResult result;
  result.shear_rate = s.shear_rate;
  const double m = s.material.density * std::numbers::pi / 6.0 * s.diameter * s.diameter * s.diameter;
  const dem::contact::PresetLaw law =
      choose_time_step_and_law(s, 0.5 * m, 0.25 * s.diameter, run.initial_box_height, result);
  return std::visit(
      [&](const auto& l) {
        dem::SphereSimulation sim(std::move(particles), dem::LeesEdwardsBox(box_lengths, s.shear_rate), l,
                                  result.time_step, s.neighbor_skin * s.diameter, s.threads);
        if (resume) restore_simulation(*resume, sim);
        const double solid_volume = sum_volume(sim.particles());
        release_simulation(run);
        return run_steady_shear(s, sim, solid_volume, std::move(result), run, hooks);
      },
      law);
}

// Rigid bodies of one shape. The time step resolves the shortest contact: the capped effective
// radius r (rigid_contact_force_loop.h), the largest any contact uses, and the smallest effective
// mass, that of a tip-to-tip impact with both lever arms (the bounding radius b) perpendicular to
// the normal, 1/m* = 2/m + 2 b^2/I_perp. Initial orientations are isotropic (the packing's), spins
// those of the mean flow. A size spread scales each body (RigidBodyStore::scale).
template <class Shape>
ShearCellResult run_rigid_bodies(const ShearCellSettings& s, const Shape& shape, const ShearCellHooks& hooks,
                                 const ShearCellState* resume) {
  ShearCellState run;
  dem::RigidBodyStore bodies;
  Vec3 box_lengths;
  if (resume) {
    run = *resume;
    bodies = {resume->particles, resume->orientation, resume->angular_momentum, {resume->principal_moments},
              resume->scale};
    box_lengths = resume->box_lengths;
  } else {
    dem::RigidPackingRequest request;
    request.number = s.number;
    request.density = s.material.density;
    request.solid_fraction = s.solid_fraction;
    request.box_aspect = s.box_aspect;
    request.seed = s.seed;
    request.threads = s.threads;
    request.start = s.packing_start;
    request.size_spread = s.size_spread;
    dem::RigidPacking packing = dem::generate_rigid_packing(shape, request);
    bodies = std::move(packing.bodies);
    box_lengths = packing.box_lengths;
    run.initial_box_height = box_lengths.y;
    set_initial_velocities(s, box_lengths.y, bodies.bodies);
    for (std::size_t k = 0; k < bodies.size(); ++k) bodies.set_angular_velocity(k, bodies.bodies.angular_velocity[k]);
  }

  ShearCellResult result;
  result.shear_rate = s.shear_rate;
  // With a size spread the smallest body, the shape scaled by 1 - spread (mass s^3, moments s^5),
  // has the shortest contact; the shape itself for one size.
  const double s_min = 1.0 - s.size_spread;
  const Shape smallest = shape.scaled(s_min);
  const double m = s.material.density * smallest.volume(), b = smallest.bounding_radius();
  const double m_eff = 1.0 / (2.0 / m + 2.0 * b * b / (std::pow(s_min, 5) * bodies.inertia.moments.x));
  const dem::contact::PresetLaw law =
      choose_time_step_and_law(s, m_eff, smallest.radius, run.initial_box_height, result);
  // Summed in tag order, so that a resumed run (its bodies in the checkpoint's order) has the same.
  double solid_volume = double(s.number) * shape.volume();
  if (bodies.sized()) {
    std::vector<std::pair<std::uint64_t, double>> by_tag;
    for (std::size_t k = 0; k < bodies.size(); ++k) by_tag.emplace_back(bodies.bodies.tag[k], bodies.scale[k]);
    std::sort(by_tag.begin(), by_tag.end());
    solid_volume = 0.0;
    for (const auto& [tag, k] : by_tag) solid_volume += k * k * k * shape.volume();
  }
  result.contact_law += std::string(" on ") + Shape::name + "s";
  return std::visit(
      [&](const auto& l) {
        dem::RigidBodySimulation sim(std::move(bodies), shape, dem::LeesEdwardsBox(box_lengths, s.shear_rate), l,
                                     result.time_step, s.neighbor_skin * s.diameter, s.threads);
        if (resume) restore_simulation(*resume, sim);
        release_simulation(run);
        return run_steady_shear(s, sim, solid_volume, std::move(result), run, hooks);
      },
      law);
}

}  // namespace

ShearCellResult run_shear_cell(const ShearCellSettings& s, const ShearCellHooks& hooks, const ShearCellState* resume) {
  if (resume && resume->rigid() != (s.shape != ParticleShape::sphere))
    throw std::invalid_argument("the checkpoint holds " + std::string(resume->rigid() ? "rigid bodies" : "spheres") +
                                ", the settings ask for the other");
  switch (s.shape) {
    case ParticleShape::spherocylinder:
      return run_rigid_bodies(s, dem::SpherocylinderBody::from_equivalent_diameter(s.diameter, s.aspect_ratio), hooks,
                              resume);
    case ParticleShape::cylinder:
      return run_rigid_bodies(s, dem::CylinderBody::from_equivalent_diameter(s.diameter, s.aspect_ratio), hooks,
                              resume);
    case ParticleShape::glued_spheres:
      return run_rigid_bodies(s, glued_sphere_rod(s), hooks, resume);
    case ParticleShape::superquadric:
      return run_rigid_bodies(s, superquadric_body(s), hooks, resume);
    default:
      return run_spheres(s, hooks, resume);
  }
}

ShearCellResult run_shear_cell(const ShearCellSettings& s, const std::function<void(const ShearCellProgress&)>& progress) {
  return run_shear_cell(s, ShearCellHooks{progress, {}, {}});
}

}  // namespace bagnold::app
