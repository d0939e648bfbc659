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
#include "scene_time_step.h"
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

// n steps of `sim` that nothing observes in between: fused where the simulation can fuse them
// (SphereSimulation::advance), one step() after another otherwise.
template <class Simulation>
void advance_unobserved(Simulation& sim, std::uint64_t n) {
  if constexpr (requires { sim.advance(n); })
    sim.advance(n);
  else
    for (std::uint64_t k = 0; k < n; ++k) sim.step();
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
  // Due after the step that ends at `steps` with the box at `strain`.
  const auto snapshot_due_at = [&](std::uint64_t steps, double strain) {
    if (!hooks.snapshot) return false;
    if (run.snapshots.empty()) return true;
    const SnapshotRecord& last = run.snapshots.back();
    const double w = s.snapshot_interval_strain;
    return (s.snapshot_interval_steps > 0 && steps - last.step >= s.snapshot_interval_steps) ||
           (w > 0 && std::floor(strain / w) > std::floor(last.strain / w));
  };
  // Due after the step that ends at `steps` (the box's strain is that step's from its start).
  const auto snapshot_due = [&](std::uint64_t steps) { return snapshot_due_at(steps, sim.box().strain()); };
  // How many of the sample's steps from the k-th on nothing looks at: not the sample step, no servo
  // update, no snapshot after them. Those run back to back (advance_unobserved). The box's strain
  // after each is found by advancing a copy, the same arithmetic as the simulation's.
  const auto unobserved_steps = [&](std::uint64_t k) {
    dem::LeesEdwardsBox box = sim.box();
    std::uint64_t n = 0;
    for (; k + n < steps_per_sample && !(servo && (k + n) % servo_interval == 0); ++n) {
      box.advance(sim.time_step());
      if (snapshot_due_at(sim.steps() + n + 1, box.strain())) break;
    }
    return n;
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
      if (const std::uint64_t quiet = unobserved_steps(k); quiet > 0) {
        advance_unobserved(sim, quiet);
        k += quiet - 1;
        continue;
      }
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
  result.impact_speed_scale = impact_speed_scale(s, box_height);
  result.rayleigh_time =
      dem::rayleigh_time(0.5 * s.diameter, s.material.density, s.material.young_modulus, s.material.poisson_ratio);
  return app::choose_time_step_and_law(s, m_eff, r_eff, result);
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
        const double solid_volume = dem::sphere_volume_in_tag_order(sim.particles().radius, sim.particles().tag);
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
    request.progress = hooks.packing;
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
  const double solid_volume = dem::solid_volume(bodies, shape.volume());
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

// A resumed run continues the checkpoint's, with its bodies: their scales must be ones the settings
// draw (one size without a spread, within 1 +- spread with one), or the time step, which the
// smallest scale the spread allows sets, would not resolve their contacts. (The command compares
// all the parameters with the checkpoint's before: shear_cell_command.cpp.)
void check_resumed_scales(const ShearCellSettings& s, const ShearCellState& resume) {
  const std::vector<double>& scale = resume.scale;
  const auto [lo, hi] = std::minmax_element(scale.begin(), scale.end());
  const double tolerance = 1e-12;
  if (scale.empty() == (s.size_spread == 0.0) &&
      (scale.empty() || (*lo >= 1.0 - s.size_spread - tolerance && *hi <= 1.0 + s.size_spread + tolerance)))
    return;
  std::ostringstream m;
  m << "Particles/Size spread = " << s.size_spread << " does not hold the checkpoint's bodies (";
  if (scale.empty()) m << "all of one size";
  else m << "scales " << *lo << " to " << *hi;
  if (scale.empty())
    m << "): bodies of one size resume with Particles/Size spread = 0";
  else
    m << "): they resume with Particles/Size spread >= " << std::max(1.0 - *lo, *hi - 1.0) << " and > 0";
  throw std::invalid_argument(m.str());
}

}  // namespace

ShearCellResult run_shear_cell(const ShearCellSettings& s, const ShearCellHooks& hooks, const ShearCellState* resume) {
  if (resume && resume->rigid() != (s.shape != ParticleShape::sphere))
    throw std::invalid_argument("the checkpoint holds " + std::string(resume->rigid() ? "rigid bodies" : "spheres") +
                                ", the settings ask for the other");
  if (resume && resume->rigid()) check_resumed_scales(s, *resume);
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
  ShearCellHooks hooks;
  hooks.progress = progress;
  return run_shear_cell(s, hooks);
}

}  // namespace bagnold::app
