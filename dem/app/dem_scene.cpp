#include "dem_scene.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

#include "bagnold/dem/gravity.h"
#include "bagnold/dem/outflow.h"
#include "bagnold/dem/sphere_simulation.h"
#include "bagnold/dem/time_step.h"
#include "bagnold/dem/random_orientation.h"
#include "bagnold/dem/rigid/rigid_body_simulation.h"
#include "bagnold/dem/walls/rigid_wall_contacts.h"
#include "bagnold/dem/walls/wall_contacts.h"
#include "bagnold/homogenization/time_series_statistics.h"
#include "scene_time_step.h"
#include "shear_cell.h"

namespace bagnold::app {

namespace {

using Clock = std::chrono::steady_clock;
using dem::Vec3;

std::uint32_t largest_type(const DemScene& sc) {
  std::uint32_t t = 0;
  for (const auto& q : sc.insertions)
    if (const auto* mix = std::get_if<dem::DiscreteMix>(&q.sizes))
      for (const auto& k : mix->kinds) t = std::max(t, k.type);
  return t;
}

// The steady window of the rate series and its mean (see dem_scene.h).
void discharge_statistics(const DemScene& sc, double interval, DemSceneResult& r) {
  std::size_t end = r.rate.size();
  if (!sc.refill)
    for (std::size_t k = 0; k < r.particles.size(); ++k)
      if (r.particles[k] < 0.4 * double(r.filled_particles)) {
        end = k;
        break;
      }
  if (end == 0) return;
  const std::span<const double> rates(r.rate.data(), end);
  const homogenization::SteadyStateAverage a = homogenization::steady_state_average(rates);
  r.discharge_rate = a.average.mean;
  r.discharge_rate_stderr = a.average.standard_error;
  r.steady = a.detection.steady && a.average.plateau;
  r.window_start = double(a.detection.first_steady_sample) * interval;
  r.window_end = double(end) * interval;
}

// The time step from the shortest contact (effective mass m*, radius R*) at the free-fall speed
// across the box height, and the law (scene_time_step.h).
dem::contact::PresetLaw choose_time_step_and_law(const DemScene& sc, const DemSceneRun& run, double m_eff,
                                                 double r_eff, DemSceneResult& res) {
  res.impact_speed_scale = std::sqrt(2.0 * norm(sc.gravity) * sc.box.y);
  return app::choose_time_step_and_law(run, m_eff, r_eff, res);
}

// The spheres' engine of a scene: the sphere simulation with its wall loops (the walls and the
// gate, which opens at the discharge) and gravity as external forces.
template <class Law>
class SphereEngine {
 public:
  SphereEngine(const DemScene& sc, const DemSceneRun& run, const Law& law, double dt, double d)
      : sim_(dem::ParticleStore{}, dem::LeesEdwardsBox(sc.box, 0.0), law, dt, run.neighbor_skin * d, run.threads),
        walls_(std::make_shared<dem::WallContacts<Law>>(sc.walls, dem::with_wall_friction(law, sc.wall_friction),
                                                        run.threads)),
        gate_(std::make_shared<dem::WallContacts<Law>>(sc.gate, dem::with_wall_friction(law, sc.wall_friction),
                                                       run.threads)) {
    sim_.add_external_force([walls = walls_, gate = gate_, open = gate_open_, gravity = dem::Gravity{sc.gravity},
                             dt](dem::ParticleStore& p, double t) {
      walls->apply(p, dt, t);
      if (!*open) gate->apply(p, dt, t);
      gravity.apply(p);
    });
  }

  void step(bool sample) { sim_.step(sample); }
  std::uint64_t steps() const { return sim_.steps(); }
  std::uint64_t neighbor_builds() const { return sim_.neighbors().builds(); }
  dem::ParticleStore& particles() { return sim_.particles(); }
  double max_overlap_ratio() const {
    return std::max(sim_.contact_sums().max_overlap_ratio,
                    std::max(walls_->loads().max_overlap_ratio, gate_->loads().max_overlap_ratio));
  }
  void open_gate() { *gate_open_ = true; }
  const dem::WallLoads& wall_loads() const { return walls_->loads(); }
  std::size_t remove(dem::Outflow& outflow, double t) { return outflow.remove(sim_.particles(), sim_.neighbors(), t); }
  void insert(dem::Inserter& in, double t) { in.insert(sim_.particles(), sim_.neighbors(), sim_.box(), t); }

 private:
  dem::SphereSimulation<Law> sim_;
  std::shared_ptr<dem::WallContacts<Law>> walls_, gate_;
  std::shared_ptr<bool> gate_open_ = std::make_shared<bool>(false);
};

// The rigid bodies' engine: the same for bodies of one shape, which are poured as their bounding
// spheres (run_dem_scene) with random orientations drawn from the insertion's seed. With `sized`,
// each body is the shape scaled by its bounding radius over the shape's (RigidBodyStore::scale).
template <class Shape, class Law>
class RigidEngine {
 public:
  RigidEngine(const DemScene& sc, const DemSceneRun& run, const Shape& shape, double density, const Law& law, double dt,
              double d, bool sized)
      : sized_(sized), sim_(empty_store(shape, density), shape, dem::LeesEdwardsBox(sc.box, 0.0), law, dt, run.neighbor_skin * d,
             run.threads),
        walls_(std::make_shared<dem::RigidWallContacts<Shape, Law>>(
            sc.walls, shape, dem::with_wall_friction(law, sc.wall_friction), run.threads)),
        gate_(std::make_shared<dem::RigidWallContacts<Shape, Law>>(
            sc.gate, shape, dem::with_wall_friction(law, sc.wall_friction), run.threads)),
        random_(sc.insertions.front().seed + 7) {
    sim_.add_external_force([walls = walls_, gate = gate_, open = gate_open_, gravity = dem::Gravity{sc.gravity},
                             dt](dem::RigidBodyStore& s, double t) {
      walls->apply(s, dt, t);
      if (!*open) gate->apply(s, dt, t);
      gravity.apply(s.bodies);
    });
  }

  void step(bool sample) { sim_.step(sample); }
  std::uint64_t steps() const { return sim_.steps(); }
  std::uint64_t neighbor_builds() const { return sim_.neighbors().builds(); }
  dem::ParticleStore& particles() { return sim_.state().bodies; }
  double max_overlap_ratio() const {
    return std::max(sim_.contact_sums().max_overlap_ratio,
                    std::max(walls_->loads().max_overlap_ratio, gate_->loads().max_overlap_ratio));
  }
  void open_gate() { *gate_open_ = true; }
  const dem::WallLoads& wall_loads() const { return walls_->loads(); }
  // The outflow removes the centre-of-mass columns; the orientations and angular momenta of the
  // same bodies go with them.
  std::size_t remove(dem::Outflow& outflow, double t) {
    dem::RigidBodyStore& s = sim_.state();
    s.keep_rigid_columns([&](std::size_t i) {
      return std::none_of(outflow.regions().begin(), outflow.regions().end(),
                          [&](const dem::Region& r) { return r.contains(s.bodies.position[i]); });
    });
    return outflow.remove(s.bodies, sim_.neighbors(), t);
  }
  void insert(dem::Inserter& in, double t) {
    dem::RigidBodyStore& s = sim_.state();
    const std::size_t first = s.size();
    in.insert(s.bodies, sim_.neighbors(), sim_.box(), t);
    for (std::size_t i = first; i < s.size(); ++i) {
      s.orientation.push_back(dem::random_orientation(random_));
      s.angular_momentum.push_back({});
      if (sized_) s.scale.push_back(s.bodies.radius[i] / unit_radius_);
    }
  }

 private:
  static dem::RigidBodyStore empty_store(const Shape& shape, double density) {
    dem::RigidBodyStore s;
    s.inertia = shape.principal_inertia(density);
    return s;
  }

  bool sized_;
  dem::RigidBodySimulation<Shape, Law> sim_;
  std::shared_ptr<dem::RigidWallContacts<Shape, Law>> walls_, gate_;
  std::shared_ptr<bool> gate_open_ = std::make_shared<bool>(false);
  dem::Random random_;
  double unit_radius_ = sim_.shape().bounding_radius();
};

// Fill, settle and discharge (dem_scene.h) with either engine.
template <class Engine>
DemSceneResult run_protocol(const DemScene& sc, const DemSceneRun& run, Engine& sim, DemSceneResult res,
                            const std::function<void(const DemSceneProgress&)>& progress) {
  const Clock::time_point start = Clock::now();
  const double d = res.max_diameter, dt = res.time_step;
  const double g = norm(sc.gravity);
  const double tau = std::sqrt(d / g);

  std::vector<dem::Inserter> inserters;
  for (const auto& q : sc.insertions) inserters.emplace_back(q);
  dem::Outflow outflow(sc.outflows);
  const std::size_t types = std::size_t(largest_type(sc)) + 1;
  res.discharged_mass_by_type.assign(types, {});
  res.inserted_mass_by_type.assign(types, 0.0);

  const std::uint64_t exchange_steps = std::max<std::uint64_t>(1, std::llround(run.exchange_interval * tau / dt));
  const std::uint64_t sample_steps = std::max<std::uint64_t>(1, std::llround(run.sample_interval * tau / dt));
  const double interval = double(sample_steps) * dt;
  enum class Phase { fill, settle, discharge } phase = Phase::fill;
  double phase_start = 0.0, removed_before = 0.0;
  std::size_t departures_before = 0, first_departure = 0;
  std::vector<double> by_type(types, 0.0);
  Clock::time_point last_report = start;

  const auto check = [&](const dem::ParticleStore& p) {
    const double overlap = sim.max_overlap_ratio();
    res.max_overlap = std::max(res.max_overlap, overlap);
    bool finite = true;
    for (const Vec3& v : p.velocity) finite = finite && std::isfinite(v.x + v.y + v.z);
    if (!finite || overlap > 0.05) {
      std::ostringstream m;
      m << "the " << sc.name << " scene became unstable at step " << sim.steps() << ": "
        << (finite ? "an overlap reached " + std::to_string(100.0 * overlap) + "% of a diameter (limit 5%)"
                   : std::string("a velocity is not finite"))
        << ". The time step " << dt << " s resolves the contact time " << res.contact_time << " s in "
        << res.contact_time / dt << " steps; lower Run/Time step factor or Run/Time step.";
      throw NumericalInstability(m.str());
    }
  };

  double particle_steps = 0.0;
  for (;;) {
    const bool sample = (sim.steps() + 1) % sample_steps == 0;
    particle_steps += double(sim.particles().size());
    sim.step(sample);
    const double t = double(sim.steps()) * dt;
    dem::ParticleStore& p = sim.particles();
    if (sim.steps() % exchange_steps == 0) {
      const std::size_t left = sim.remove(outflow, t);
      if (phase == Phase::discharge && sc.refill && left > 0 && !inserters.empty()) inserters[0].add_to_count(left);
      for (auto& in : inserters) {
        const std::size_t first = p.size();
        sim.insert(in, t);
        for (std::size_t i = first; i < p.size(); ++i) res.inserted_mass_by_type[p.type[i]] += p.mass[i];
      }
    }
    if (!sample) continue;
    check(p);
    if (phase == Phase::fill) {
      const bool done = std::all_of(inserters.begin(), inserters.end(), [](const auto& in) { return in.done(); });
      if (done || t > run.fill_time * tau) {
        phase = Phase::settle;
        phase_start = res.fill_end_time = t;
      }
    } else if (phase == Phase::settle) {
      double v2 = 0.0;
      for (const Vec3& v : p.velocity) v2 += norm2(v);
      const bool still = p.size() == 0 || std::sqrt(v2 / double(p.size())) < 0.01 * std::sqrt(g * d);
      if (still || t - phase_start > run.settle_time * tau) {
        phase = Phase::discharge;
        phase_start = res.settle_end_time = t;
        sim.open_gate();
        removed_before = outflow.removed_mass();
        departures_before = first_departure = outflow.departures().size();
        res.filled_particles = p.size();
        for (std::size_t i = 0; i < p.size(); ++i) {
          res.fill_mass += p.mass[i];
          if (sc.bulk_volume > 0.0 && sc.bulk_region.contains(p.position[i])) res.bulk_density += p.mass[i];
        }
        if (sc.bulk_volume > 0.0) res.bulk_density /= sc.bulk_volume;
      }
    } else {
      const auto& dep = outflow.departures();
      for (std::size_t k = departures_before; k < dep.size(); ++k) by_type[dep[k].type] += dep[k].mass;
      departures_before = dep.size();
      const double mass = outflow.removed_mass() - removed_before;
      res.rate.push_back((mass - (res.discharged_mass.empty() ? 0.0 : res.discharged_mass.back())) / interval);
      res.time.push_back(t - phase_start);
      res.discharged_mass.push_back(mass);
      res.particles.push_back(double(p.size()));
      for (std::size_t k = 0; k < types; ++k) res.discharged_mass_by_type[k].push_back(by_type[k]);
      res.wall_force.push_back(sim.wall_loads().force);
      res.wall_torque.push_back(sim.wall_loads().torque);
      if (t - phase_start >= run.discharge_time * tau - 0.5 * dt) break;
    }
    if (progress && Clock::now() - last_report > std::chrono::seconds(2)) {
      last_report = Clock::now();
      progress({t / tau, std::chrono::duration<double>(last_report - start).count(), p.size(),
                res.discharged_mass.empty() ? 0.0 : res.discharged_mass.back(),
                phase == Phase::fill ? "filling" : (phase == Phase::settle ? "settling" : "discharge")});
    }
  }

  discharge_statistics(sc, interval, res);
  for (const auto& in : inserters) res.inserted_mass += in.inserted_mass(), res.inserted += in.inserted();
  for (double m : sim.particles().mass) res.mass_in_scene += m;
  res.removed_mass = outflow.removed_mass();
  for (std::size_t k = first_departure; k < outflow.departures().size(); ++k) {
    res.departures.push_back(outflow.departures()[k]);
    res.departures.back().time -= res.settle_end_time;
  }
  res.removed = outflow.departures().size();
  res.steps = sim.steps();
  res.neighbor_builds = sim.neighbor_builds();
  res.wall_time = std::chrono::duration<double>(Clock::now() - start).count();
  res.particle_steps_per_second = particle_steps / res.wall_time;
  return res;
}

// The sizes of the bounding spheres of bodies whose equivalent diameters are drawn from `sizes`:
// the diameters times `ratio` (the bounding diameter over the equivalent one, the same for every
// scale), each of the density that gives the body's mass (`density`, which the caller gives the
// request for uniform and log-normal sizes); a mix keeps its kinds' types.
dem::SizeDistribution bounding_sphere_sizes(const dem::SizeDistribution& sizes, double ratio, double density) {
  if (const auto* u = std::get_if<dem::UniformDiameters>(&sizes)) return dem::UniformDiameters{ratio * u->min, ratio * u->max};
  if (const auto* l = std::get_if<dem::LogNormalDiameters>(&sizes))
    return dem::LogNormalDiameters{ratio * l->median, l->sigma, ratio * l->min, ratio * l->max};
  dem::DiscreteMix mix = std::get<dem::DiscreteMix>(sizes);
  for (dem::ParticleKind& k : mix.kinds) k.diameter *= ratio, k.density = density;
  return mix;
}

}  // namespace

DemSceneResult run_dem_scene(const DemScene& sc, const DemSceneRun& run,
                             const std::function<void(const DemSceneProgress&)>& progress) {
  if (sc.insertions.empty()) throw std::invalid_argument("a DEM scene needs an insertion region");
  if (!(norm(sc.gravity) > 0.0)) throw std::invalid_argument("a DEM scene needs gravity (its time unit is sqrt(d/g))");
  DemSceneResult res;
  double d_min = std::numeric_limits<double>::infinity(), rho_min = std::numeric_limits<double>::infinity();
  double rho_max = 0.0;
  for (const auto& q : sc.insertions) {
    const dem::DiameterRange range = dem::diameter_range(q.sizes);
    d_min = std::min(d_min, range.min);
    res.max_diameter = std::max(res.max_diameter, range.max);
    if (const auto* mix = std::get_if<dem::DiscreteMix>(&q.sizes))
      for (const auto& k : mix->kinds) rho_min = std::min(rho_min, k.density), rho_max = std::max(rho_max, k.density);
    else
      rho_min = std::min(rho_min, q.density), rho_max = std::max(rho_max, q.density);
  }
  if (run.shape.shape == ParticleShape::sphere) {
    // The shortest contact: a pair of the smallest, lightest spheres.
    const double m = rho_min * std::numbers::pi / 6.0 * d_min * d_min * d_min;
    const dem::contact::PresetLaw law = choose_time_step_and_law(sc, run, 0.5 * m, 0.25 * d_min, res);
    return std::visit(
        [&](const auto& l) {
          SphereEngine engine(sc, run, l, res.time_step, res.max_diameter);
          return run_protocol(sc, run, engine, std::move(res), progress);
        },
        law);
  }
  if (rho_min != rho_max)
    throw std::invalid_argument("non-spherical bodies are poured at one density (the insertions ask for densities " +
                                std::to_string(rho_min) + " to " + std::to_string(rho_max) + " kg/m^3)");
  // Rigid bodies of equivalent diameters from d_min up: the scene's lengths and times are in the
  // largest, the insertions pour bounding spheres of the bodies' mass (so that the inserters' and
  // outflows' mass balance holds), and the shortest contact is that of the shear cell for the
  // smallest body (the shape at d_min, the unit of the scales): two bodies meeting at their tips,
  // 1/m* = 2/m + 2 b^2 / I_1 (b the bounding radius), R* the cross-section radius (the cap). A body
  // of scale s has mass s^3 m and moments s^5 I, so its contact time (~ m*^(2/5) R*^(-1/5) for
  // Hertz) and its rotation per step (the spin a contact gives it, ~ b m* v / I_1) grow with s:
  // the smallest pair is the shortest and the fastest to turn.
  return with_body_shape(run.shape, d_min, [&](const auto& shape) {
    const double rho = rho_min, m = rho * shape.volume(), b = shape.bounding_radius();
    const dem::PrincipalInertia inertia = shape.principal_inertia(rho);
    const double m_eff = 1.0 / (2.0 / m + 2.0 * b * b / inertia.moments.x);
    const dem::contact::PresetLaw law = choose_time_step_and_law(sc, run, m_eff, shape.radius, res);
    res.contact_law += std::string(" on ") + std::decay_t<decltype(shape)>::name + "s";
    const bool sized = d_min != res.max_diameter;
    DemScene bodies = sc;
    const double bounding_density = m / (4.0 / 3.0 * std::numbers::pi * b * b * b);
    for (dem::InsertionRequest& q : bodies.insertions) {
      q.sizes = sized ? bounding_sphere_sizes(q.sizes, 2.0 * b / d_min, bounding_density)
                      : dem::DiscreteMix{{{2.0 * b, bounding_density, 0}}, {1.0}};
      if (sized) q.density = bounding_density;
    }
    return std::visit(
        [&](const auto& l) {
          RigidEngine engine(bodies, run, shape, rho, l, res.time_step, res.max_diameter, sized);
          return run_protocol(bodies, run, engine, std::move(res), progress);
        },
        law);
  });
}

}  // namespace bagnold::app
