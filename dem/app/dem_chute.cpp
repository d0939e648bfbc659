#include "dem_chute.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

#include "bagnold/dem/packing.h"
#include "bagnold/dem/rough_base.h"
#include "bagnold/homogenization/coarse_graining.h"
#include "bagnold/homogenization/orientation_order.h"
#include "bagnold/homogenization/time_series_statistics.h"
#include "bagnold/homogenization/velocity_profile.h"
#include "dem_chute_engines.h"
#include "particle_shape.h"
#include "scene_time_step.h"
#include "shear_cell.h"
#include "sample_chunks.h"

namespace bagnold::app {

namespace {

using Clock = std::chrono::steady_clock;
namespace hom = bagnold::homogenization;
using dem::Vec3;

constexpr double nominal_solid_fraction = 0.6;  // defines the particle number from Chute/Depth
constexpr double fill_solid_fraction = 0.3;     // of the random initial placement

// The base of spheres of diameter `base_diameter` (none for a flat base: the guard plane y = 0 is
// the base surface), and the fill of particles of volume `volume` placed as spheres of the diameter
// `bounding` (a rigid body's bounding sphere; d for spheres).
ChuteLayout lay_out(const DemChuteSettings& s, double volume, double bounding, double base_diameter) {
  const double d = s.diameter, r = s.flat_base ? 0.0 : 0.5 * base_diameter, b = 0.5 * bounding;
  ChuteLayout c;
  const double lx = s.length * d, lz = s.width * d;
  double top = 0.0;
  if (!s.flat_base) {
    dem::RoughBaseRequest base;
    base.length_x = lx;
    base.length_z = lz;
    base.diameter = base_diameter;
    base.density = s.material.density;
    base.height = r;
    base.thickness = s.base_thickness * base_diameter;
    base.seed = s.seed;
    const std::size_t n_base = dem::add_rough_base(c.base, base);
    double mean = 0.0;
    for (const Vec3& x : c.base.position) top = std::max(top, x.y), mean += x.y / double(n_base);
    c.base_surface = mean + r;
  }

  // Flowing particles: random sequential addition of their bounding spheres in a periodic box
  // with the chute's periods, lifted above the base. Its box is (lx, fill height, lz) exactly, by
  // the packing's scaling rule.
  const std::size_t flowing = std::size_t(std::llround(nominal_solid_fraction * lx * lz * s.depth * d / volume));
  const double fill = double(flowing) * (std::numbers::pi / 6.0 * bounding * bounding * bounding) /
                      (fill_solid_fraction * lx * lz);
  dem::PackingRequest fill_request;
  fill_request.number = flowing;
  fill_request.diameter = bounding;
  fill_request.density = s.material.density;
  fill_request.solid_fraction = fill_solid_fraction;
  fill_request.box_aspect = {lx / bounding, fill / bounding, lz / bounding};
  fill_request.seed = s.seed + 1;
  fill_request.threads = s.threads;
  dem::Packing packing = dem::generate_packing(fill_request);
  const double lift = top + (r + b) * 1.01;
  for (std::size_t k = 0; k < packing.particles.size(); ++k) {
    Vec3 x = packing.particles.position[k];
    x.y += lift;
    c.fill.push_back(x);
  }
  c.lid = lift + fill + b;
  c.box = {lx, c.lid + 2.0 * std::max(d, bounding), lz};
  return c;
}

// The binned profiles' sums over the averaging window: the velocity's and, for rigid bodies, the
// order tensor's (the count-weighted sum of each bin's Q, homogenization/orientation_order.h).
struct BinSums {
  std::vector<double> momentum, mass, height;
  std::vector<Eigen::Matrix3d> order;
};

// Settle, flow and average (dem_chute.h) with either engine (dem_chute_engines.h).
template <class Engine>
DemChuteResult run_protocol(const DemChuteSettings& s, Engine& sim, const ChuteLayout& layout, DemChuteResult result,
                            const std::function<void(const DemChuteProgress&)>& progress) {
  const Clock::time_point start = Clock::now();
  const double d = s.diameter, dt = result.time_step;
  const double tau = std::sqrt(d / s.gravity);
  const std::size_t flowing_count = layout.fill.size();
  const bool rigid = !result.shape.empty();

  const std::uint64_t settle_steps = std::llround(s.settle_time * tau / dt);
  const std::uint64_t flow_steps = std::llround(s.flow_time * tau / dt);
  const std::uint64_t sample_steps = std::max<std::uint64_t>(1, std::llround(s.sample_interval * tau / dt));
  const std::uint64_t average_from = settle_steps + flow_steps - std::min<std::uint64_t>(
                                                                     flow_steps, std::llround(s.average_time * tau / dt));
  const std::uint64_t total = settle_steps + flow_steps;

  // Depth profiles: a grid along y, not periodic (nothing interacts across the box's y boundary),
  // nodes every half kernel width; velocity fluctuations about the local mean flow.
  hom::CoarseGraining& cg = result.coarse_graining;
  cg.grid.axes = {hom::GridAxis{1, 0.0, layout.box.y,
                                std::size_t(std::ceil(layout.box.y / (0.5 * s.kernel_width * d))), false}};
  cg.grid.extent = layout.box.x * layout.box.z;
  cg.kernel = hom::CoarseGrainingKernel(s.kernel, s.kernel_width * d);
  cg.threads = s.threads;
  SampleChunks<hom::CoarseGrainedSample> samples;  // bounded memory however long the run
  const double profile_top = layout.lid;
  const std::size_t bins = std::max<std::size_t>(2, std::size_t((profile_top - layout.base_surface) / (s.bin_width * d)));
  BinSums sums{std::vector<double>(bins, 0.0), std::vector<double>(bins, 0.0), std::vector<double>(bins, 0.0),
               std::vector<Eigen::Matrix3d>(bins, Eigen::Matrix3d::Zero())};
  std::vector<std::vector<hom::ParticleSample>> in_bin(bins);
  std::vector<double> base_load;  // of each sample of the window, N

  Clock::time_point last_report = start;
  // Wall (and base) overlaps are watched at every step, the pairs' at the sample steps that gather
  // them (as in the hopper scenes, dem_scene.cpp).
  double wall_overlap = 0.0;  // the largest since the last check
  const auto check = [&](const dem::ParticleStore& p) {
    const double max_overlap = std::max(sim.pair_overlap_ratio(), wall_overlap);
    wall_overlap = 0.0;
    result.max_overlap = std::max(result.max_overlap, max_overlap);
    bool finite = true;
    for (const Vec3& v : p.velocity) finite = finite && std::isfinite(v.x + v.y + v.z);
    if (!finite || max_overlap > 0.05) {
      std::ostringstream m;
      m << "the chute became unstable at step " << sim.steps() << ": "
        << (finite ? "an overlap reached " + std::to_string(100.0 * max_overlap) + "% of a diameter (limit 5%" +
                         (rigid ? "; of the bodies' smallest dimension)" : ")")
                   : std::string("a velocity is not finite"))
        << ". The time step " << dt << " s resolves the contact time " << result.contact_time << " s in "
        << result.contact_time / dt << " steps; lower Run/Time step factor or Run/Time step.";
      throw NumericalInstability(m.str());
    }
  };

  for (std::uint64_t step = 1; step <= total; ++step) {
    if (step == settle_steps + 1) sim.set_gravity(dem::inclined_gravity(s.gravity, s.inclination));
    const bool sample = step % sample_steps == 0;
    sim.step(sample);
    wall_overlap = std::max(wall_overlap, sim.wall_overlap_ratio());
    if (!sample) continue;
    const dem::ParticleStore& p = sim.particles();
    check(p);
    if (step > settle_steps) {
      double ke = 0.0, vx = 0.0;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (!dem::is_fixed(p, i)) ke += 0.5 * p.mass[i] * norm2(p.velocity[i]), vx += p.velocity[i].x;
      result.time.push_back(double(step - settle_steps) * dt);
      result.kinetic_energy.push_back(ke / double(flowing_count));
      result.mean_velocity_x.push_back(vx / double(flowing_count));
    }
    if (step > average_from) {
      const ChuteSample now = sim.sample();
      base_load.push_back(now.base_load);
      samples.add(hom::coarse_grain_sample(now.particles, now.contacts, cg));
      const hom::VelocityProfile vp = hom::velocity_profile(now.flowing, layout.base_surface, profile_top, bins, 1.0);
      for (std::size_t b = 0; b < bins; ++b) {
        sums.momentum[b] += vp.mean_velocity_x[b] * vp.particle_count[b];
        sums.mass[b] += vp.particle_count[b];
        sums.height[b] += vp.y[b] * vp.particle_count[b];
      }
      if (rigid) {
        for (auto& list : in_bin) list.clear();
        for (const hom::ParticleSample& q : now.flowing) {
          const double at = (q.position.y - layout.base_surface) / (profile_top - layout.base_surface) * double(bins);
          if (at >= 0.0 && at < double(bins)) in_bin[std::size_t(at)].push_back(q);
        }
        for (std::size_t b = 0; b < bins; ++b)
          if (!in_bin[b].empty()) sums.order[b] += double(in_bin[b].size()) * hom::orientation_order(in_bin[b]).order_tensor;
      }
    }
    if (progress && (Clock::now() - last_report > std::chrono::seconds(2) || step == total)) {
      last_report = Clock::now();
      progress({double(step) * dt / tau, double(total) * dt / tau,
                result.mean_velocity_x.empty() ? 0.0 : result.mean_velocity_x.back(),
                std::chrono::duration<double>(last_report - start).count(),
                step <= settle_steps ? "settling" : (step <= average_from ? "flowing" : "averaging")});
    }
  }

  // Time averages (coarse_grained_average.h): velocity as averaged momentum over averaged density.
  const double n = double(std::max<std::size_t>(1, samples.samples()));
  result.fields = hom::average_coarse_grained(samples.window(0), cg.grid);
  const hom::CoarseGrainedFields& mean = result.fields.mean;
  for (std::size_t k = 0; k < mean.density.size(); ++k) {
    result.height.push_back(mean.position[k].y() - layout.base_surface);
    result.solid_fraction.push_back(mean.density[k] / s.material.density);
    result.solid_fraction_stderr.push_back(result.fields.standard_error.density[k] / s.material.density);
    result.velocity.push_back(mean.velocity[k]);
    result.velocity_x.push_back(mean.velocity[k].x());
    result.velocity_x_stderr.push_back(result.fields.standard_error.velocity[k].x());
    result.kinetic_stress.push_back(mean.kinetic_stress[k]);
    result.contact_stress.push_back(mean.contact_stress[k]);
  }
  for (std::size_t b = 0; b < bins; ++b) {
    const double count = sums.mass[b];
    result.bin_height.push_back(
        (count > 0 ? sums.height[b] / count : layout.base_surface + (b + 0.5) * (profile_top - layout.base_surface) / bins) -
        layout.base_surface);
    result.bin_velocity_x.push_back(count > 0 ? sums.momentum[b] / count : 0.0);
    result.bin_particles.push_back(count / n);
    if (rigid)
      result.bin_order_parameter.push_back(
          count > 0 ? Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(sums.order[b] / count).eigenvalues().maxCoeff()
                    : 0.0);
  }
  // Steadiness: change of the mean kinetic energy between the halves of the averaging window.
  const std::size_t window = std::min(result.kinetic_energy.size(), samples.samples());
  if (window >= 2) {
    const auto first = result.kinetic_energy.end() - std::ptrdiff_t(window);
    const auto half = first + std::ptrdiff_t(window / 2);
    double a = 0.0, b = 0.0, v = 0.0;
    for (auto it = first; it != half; ++it) a += *it / double(half - first);
    for (auto it = half; it != result.kinetic_energy.end(); ++it) b += *it / double(result.kinetic_energy.end() - half);
    for (auto it = result.mean_velocity_x.end() - std::ptrdiff_t(window); it != result.mean_velocity_x.end(); ++it)
      v += *it / double(window);
    result.kinetic_energy_relative_change = (b - a) / (0.5 * (a + b));
    result.mean_velocity = v;
  }
  // The basal normal stress from the base's contact forces themselves, free of the profile's
  // kernel (which spreads them, and the base's mass, over its width about the base spheres).
  if (!base_load.empty()) {
    const hom::BlockAverage load = hom::block_average(base_load);
    const double area = layout.box.x * layout.box.z;
    result.basal_normal_stress = load.mean / area;
    result.basal_normal_stress_stderr = load.standard_error / area;
  }
  result.samples = samples.samples();
  result.flowing = flowing_count;
  result.base = layout.base.size();
  result.base_surface = layout.base_surface;
  result.box_height = layout.box.y;
  result.lid_height = layout.lid - layout.base_surface;
  result.steps = sim.steps();
  result.neighbor_builds = sim.neighbor_builds();
  result.wall_time = std::chrono::duration<double>(Clock::now() - start).count();
  result.particle_steps_per_second = double(result.steps) * double(sim.particles().size()) / result.wall_time;
  return result;
}

}  // namespace

DemChuteResult run_dem_chute(const DemChuteSettings& s, const std::function<void(const DemChuteProgress&)>& progress) {
  // Time step from the fastest impacts, free fall from the top of the loose fill onto the base, of
  // the shortest contact (m*, R*): for spheres a pair's (shorter than a sphere's on a wall or a
  // fixed sphere), for rigid bodies that of the shear cell and the scenes, two bodies meeting at
  // their tips, 1/m* = 2/m + 2 b^2 / I_1 (b the bounding radius), R* the cross-section radius.
  const double d = s.diameter;
  const auto impact_speed = [&](const ChuteLayout& layout) {
    return std::sqrt(2.0 * s.gravity * (layout.lid - layout.base_surface));
  };
  DemChuteResult result;
  if (s.shape.shape == ParticleShape::sphere) {
    const double volume = std::numbers::pi / 6.0 * d * d * d, m = s.material.density * std::numbers::pi / 6.0 * d * d * d;
    const ChuteLayout layout = lay_out(s, volume, d, d);
    result.impact_speed_scale = impact_speed(layout);
    const dem::contact::PresetLaw law = choose_time_step_and_law(s, 0.5 * m, 0.25 * d, result);
    return std::visit(
        [&](const auto& l) {
          SphereChuteEngine engine(layout, s, l, result.time_step);
          return run_protocol(s, engine, layout, std::move(result), progress);
        },
        law);
  }
  return with_body_shape(s.shape, d, [&](const auto& shape) {
    const double m = s.material.density * shape.volume(), b = shape.bounding_radius();
    // The base's spheres have the bodies' smallest dimension as their diameter: no body passes
    // through their saturated layer (rough_base.h), not even a rod end on.
    const ChuteLayout layout = lay_out(s, shape.volume(), 2.0 * b, shape.smallest_dimension());
    const dem::PrincipalInertia inertia = shape.principal_inertia(s.material.density);
    const double m_eff = 1.0 / (2.0 / m + 2.0 * b * b / inertia.moments.x);
    result.impact_speed_scale = impact_speed(layout);
    const dem::contact::PresetLaw law = choose_time_step_and_law(s, m_eff, shape.radius, result);
    result.shape = std::decay_t<decltype(shape)>::name;
    result.contact_law += " on " + result.shape + "s";
    return std::visit(
        [&](const auto& l) {
          RigidChuteEngine engine(layout, s, shape, l, result.time_step);
          return run_protocol(s, engine, layout, std::move(result), progress);
        },
        law);
  });
}

}  // namespace bagnold::app
