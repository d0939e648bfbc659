#include "shear_cell_microstructure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bagnold/homogenization/coordination.h"
#include "bagnold/homogenization/engine_pair_distances.h"
#include "bagnold/homogenization/histogram_errors.h"
#include "bagnold/homogenization/snapshot_stress.h"
#include "bagnold/homogenization/time_series_statistics.h"

namespace bagnold::app {

namespace hom = homogenization;

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

hom::SteadyMean steady_mean(std::span<const double> window) {
  const hom::BlockAverage b = hom::block_average(window);
  return {b.mean, b.standard_error, double(b.samples) / (2.0 * b.correlation_time_samples)};
}

// The mean of equally long rows.
std::vector<double> mean_row(std::span<const std::vector<double>> rows) {
  std::vector<double> mean(rows.front().size(), 0.0);
  for (const std::vector<double>& row : rows)
    for (std::size_t k = 0; k < mean.size(); ++k) mean[k] += row[k] / double(rows.size());
  return mean;
}

std::vector<std::vector<double>> density_rows(std::span<const hom::AngleDensity> densities) {
  std::vector<std::vector<double>> rows;
  for (const hom::AngleDensity& d : densities) rows.push_back(d.density);
  return rows;
}

hom::AngleDensity mean_density(std::span<const hom::AngleDensity> densities) {
  return {densities.front().lower, densities.front().upper, mean_row(density_rows(densities))};
}

std::vector<double> density_errors(std::span<const hom::AngleDensity> densities) {
  return hom::bin_standard_errors(density_rows(densities));
}
}  // namespace

MicrostructureSampler::MicrostructureSampler(double diameter, bool frictional, const MicrostructureSettings& settings,
                                             MicrostructureRecords& records)
    : diameter_(diameter),
      rattler_threshold_(frictional ? hom::frictional_rattler_threshold : hom::frictionless_rattler_threshold),
      settings_(settings),
      records_(records) {}

hom::CoarseGraining MicrostructureSampler::coarse_graining(const dem::Vec3& L, double offset, double shear_rate) const {
  const CoarseGrainingSettings& s = settings_.coarse_graining;
  const double width = s.kernel_width * diameter_;
  hom::CoarseGraining cg;
  cg.kernel = hom::CoarseGrainingKernel(s.kernel, width);
  cg.grid.axes.clear();
  const double side[3] = {L.x, L.y, L.z};
  cg.grid.extent = L.x * L.y * L.z;
  for (std::size_t a = 0; a < s.axes.size(); ++a) {
    const int axis = s.axes[a];
    cg.grid.axes.push_back({axis, 0.0, side[axis], records_.field_points[a], true});
    cg.grid.extent /= side[axis];
  }
  cg.sheared_images = {offset, shear_rate * L.y};
  cg.mean_flow = hom::SimpleShearFlow{shear_rate, 0.5 * L.y};
  cg.threads = settings_.threads;
  return cg;
}

MicrostructureSampler::Sample MicrostructureSampler::add(std::span<const hom::ParticleSample> particles,
                                                         std::span<const hom::ContactSample> contacts,
                                                         const dem::LeesEdwardsBox& box) {
  const hom::SimpleShearFlow flow{box.shear_rate(), 0.5 * box.lengths().y};
  Sample s;
  s.kinetic_stress = hom::kinetic_stress(particles, box.volume(), flow);
  s.contact_stress = hom::interaction_stress(contacts, box.volume(), hom::InteractionKind::contact);
  s.microstructure = hom::measure_microstructure(particles, contacts, rattler_threshold_);
  s.translational_temperature = hom::translational_temperature(particles, flow);
  s.rotational_temperature = hom::rotational_temperature(particles, flow);

  // g(r) on shells of 0.05 d out to the radial range (or the largest whole shell within half the
  // box), on every radial_sample_interval-th sample.
  const dem::Vec3 L = box.lengths();
  const std::size_t bins = std::size_t(
      std::min(settings_.radial_range, 0.5 * std::min({L.x, L.y, L.z}) / diameter_) / radial_bin_width);
  if (records_.snapshots.empty()) records_.radial_bins = bins;
  const std::size_t radial_bins = records_.radial_bins;
  if (records_.snapshots.size() % radial_sample_interval == 0) {
    std::vector<double> g(radial_bins, nan);
    if (bins >= radial_bins && radial_bins > 0) {
      const double r_max = double(radial_bins) * radial_bin_width * diameter_;
      const std::vector<double> distances = hom::near_pair_distances(particles, box, r_max, settings_.threads);
      g = hom::radial_distribution_of_distances(particles.size(), box.volume(), distances, 0.0, r_max, radial_bins).g;
    }
    const std::size_t contact_shell = std::size_t(std::lround(1.0 / radial_bin_width));
    const bool spheres = s.microstructure.oriented_particles == 0;
    records_.radial_sample.push_back(records_.snapshots.size());
    records_.contact_g.push_back(spheres && contact_shell < g.size() ? g[contact_shell] : nan);
    records_.radial_g.push_back(std::move(g));
  }

  records_.snapshots.push_back(s.microstructure);
  records_.translational_temperature.push_back(s.translational_temperature);
  records_.rotational_temperature.push_back(s.rotational_temperature);
  records_.box_height.push_back(L.y);
  records_.polar.push_back(hom::polar_sums(contacts, polar_bins));
  records_.profiles.push_back(hom::velocity_profile(particles, 0.0, L.y, velocity_profile_bins, shear_band_threshold));
  if (s.microstructure.oriented_particles > 0) {
    records_.flow_plane_angle.push_back(hom::flow_plane_angle_density(particles, orientation_bins));
    records_.flow_polar_angle.push_back(hom::flow_polar_angle_density(particles, orientation_bins));
  }
  const CoarseGrainingSettings& cg = settings_.coarse_graining;
  if (!cg.axes.empty()) {
    if (records_.field_points.empty()) {
      const double side[3] = {L.x, L.y, L.z}, spacing = cg.node_spacing * cg.kernel_width * diameter_;
      for (const int axis : cg.axes)
        records_.field_points.push_back(std::max<std::size_t>(1, std::size_t(std::lround(side[axis] / spacing))));
      records_.field_box = L;
    }
    records_.fields.add(
        hom::coarse_grain_sample(particles, contacts, coarse_graining(L, box.offset(), box.shear_rate())));
  }
  return s;
}

hom::SteadyStateDetection MicrostructureSampler::steady_state() const {
  return hom::detect_microstructure_steady_state(records_.snapshots);
}

ShearCellMicrostructure MicrostructureSampler::summarize(const hom::SteadyStateDetection& window) const {
  const std::size_t first = window.first_steady_sample;
  const auto from_first = [first](const std::vector<double>& series) { return std::span<const double>(series).subspan(first); };
  ShearCellMicrostructure m;
  m.summary = hom::summarize_microstructure(records_.snapshots, window);
  m.translational_temperature = steady_mean(from_first(records_.translational_temperature));
  m.rotational_temperature = steady_mean(from_first(records_.rotational_temperature));
  // The radial samples in the window (the last one if the window is shorter than their interval).
  const std::vector<std::size_t>& radial = records_.radial_sample;
  const std::size_t first_radial =
      std::min<std::size_t>(std::lower_bound(radial.begin(), radial.end(), first) - radial.begin(), radial.size() - 1);
  m.contact_radial_distribution = std::isnan(records_.contact_g[first_radial])
                                      ? hom::SteadyMean{nan, nan, nan}
                                      : steady_mean(std::span<const double>(records_.contact_g).subspan(first_radial));

  hom::PolarSums pooled = records_.polar[first];
  for (std::size_t k = first + 1; k < records_.polar.size(); ++k) pooled += records_.polar[k];
  m.contacts = hom::polar_distributions(pooled);
  m.contacts_stderr = hom::polar_distribution_errors(std::span(records_.polar).subspan(first));

  // The window's mean profile: each bin's height and velocity weighted by its particle counts.
  hom::VelocityProfile& profile = m.velocity_profile;
  profile.y.assign(velocity_profile_bins, 0.0);
  profile.mean_velocity_x.assign(velocity_profile_bins, 0.0);
  profile.particle_count.assign(velocity_profile_bins, 0.0);
  double height = 0.0;
  for (std::size_t s = first; s < records_.profiles.size(); ++s) {
    height += records_.box_height[s];
    for (std::size_t k = 0; k < velocity_profile_bins; ++k) {
      const double n = records_.profiles[s].particle_count[k];
      profile.y[k] += n * records_.profiles[s].y[k];
      profile.mean_velocity_x[k] += n * records_.profiles[s].mean_velocity_x[k];
      profile.particle_count[k] += n;
    }
  }
  const double window_samples = double(records_.profiles.size() - first);
  height /= window_samples;
  for (std::size_t k = 0; k < velocity_profile_bins; ++k) {
    const double n = profile.particle_count[k];
    profile.y[k] = n > 0 ? profile.y[k] / n : (double(k) + 0.5) * height / double(velocity_profile_bins);
    profile.mean_velocity_x[k] = n > 0 ? profile.mean_velocity_x[k] / n : 0.0;
    profile.particle_count[k] = n / window_samples;  // mean particles per bin per sample
  }
  hom::fit_velocity_profile(profile, 0.0, height, shear_band_threshold);

  const double width = radial_bin_width * diameter_;
  m.radial_distribution.g = mean_row(std::span(records_.radial_g).subspan(first_radial));
  m.radial_distribution_stderr = hom::bin_standard_errors(std::span(records_.radial_g).subspan(first_radial));
  for (std::size_t k = 0; k < records_.radial_bins; ++k) m.radial_distribution.r.push_back((double(k) + 0.5) * width);
  if (!records_.flow_plane_angle.empty()) {
    m.flow_plane_angle = mean_density(std::span(records_.flow_plane_angle).subspan(first));
    m.flow_polar_angle = mean_density(std::span(records_.flow_polar_angle).subspan(first));
    m.flow_plane_angle_stderr = density_errors(std::span(records_.flow_plane_angle).subspan(first));
    m.flow_polar_angle_stderr = density_errors(std::span(records_.flow_polar_angle).subspan(first));
  }
  if (!records_.fields.empty()) {
    // Positions on the window's mean box (its height changes under the pressure servo).
    const dem::Vec3 box{records_.field_box.x, height, records_.field_box.z};
    m.coarse_graining = coarse_graining(box, 0.0, 0.0);  // images and shear rate do not enter the averages
    m.fields = hom::average_coarse_grained(records_.fields.window(first), m.coarse_graining.grid);
  }
  return m;
}

}  // namespace bagnold::app
