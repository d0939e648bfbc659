#include "shear_cell_microstructure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bagnold/homogenization/coordination.h"
#include "bagnold/homogenization/engine_pair_distances.h"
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

hom::AngleDensity mean_density(std::span<const hom::AngleDensity> densities) {
  std::vector<std::vector<double>> rows;
  for (const hom::AngleDensity& d : densities) rows.push_back(d.density);
  return {densities.front().lower, densities.front().upper, mean_row(rows)};
}
}  // namespace

MicrostructureSampler::MicrostructureSampler(double diameter, bool frictional)
    : diameter_(diameter),
      rattler_threshold_(frictional ? hom::frictional_rattler_threshold : hom::frictionless_rattler_threshold) {}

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

  // g(r) on shells of 0.05 d out to 1.5 d (or the largest whole shell within half the box), on
  // every radial_sample_interval-th sample.
  const dem::Vec3 L = box.lengths();
  const std::size_t bins =
      std::size_t(std::min(radial_range, 0.5 * std::min({L.x, L.y, L.z}) / diameter_) / radial_bin_width);
  if (snapshots_.empty()) radial_bins_ = bins;
  if (snapshots_.size() % radial_sample_interval == 0) {
    std::vector<double> g(radial_bins_, nan);
    if (bins >= radial_bins_ && radial_bins_ > 0) {
      const double r_max = double(radial_bins_) * radial_bin_width * diameter_;
      const std::vector<double> distances = hom::near_pair_distances(particles, box, r_max);
      g = hom::radial_distribution_of_distances(particles.size(), box.volume(), distances, 0.0, r_max, radial_bins_).g;
    }
    const std::size_t contact_shell = std::size_t(std::lround(1.0 / radial_bin_width));
    radial_sample_.push_back(snapshots_.size());
    contact_g_.push_back(s.microstructure.oriented_particles == 0 && contact_shell < g.size() ? g[contact_shell] : nan);
    radial_g_.push_back(std::move(g));
  }

  snapshots_.push_back(s.microstructure);
  translational_temperature_.push_back(s.translational_temperature);
  rotational_temperature_.push_back(s.rotational_temperature);
  box_height_.push_back(L.y);
  polar_.push_back(hom::polar_sums(contacts, polar_bins));
  profiles_.push_back(hom::velocity_profile(particles, 0.0, L.y, velocity_profile_bins, shear_band_threshold));
  if (s.microstructure.oriented_particles > 0) {
    flow_plane_angle_.push_back(hom::flow_plane_angle_density(particles, orientation_bins));
    flow_polar_angle_.push_back(hom::flow_polar_angle_density(particles, orientation_bins));
  }
  return s;
}

hom::SteadyStateDetection MicrostructureSampler::steady_state() const {
  return hom::detect_microstructure_steady_state(snapshots_);
}

ShearCellMicrostructure MicrostructureSampler::summarize(const hom::SteadyStateDetection& window) const {
  const std::size_t first = window.first_steady_sample;
  const auto from_first = [first](const std::vector<double>& series) { return std::span<const double>(series).subspan(first); };
  ShearCellMicrostructure m;
  m.summary = hom::summarize_microstructure(snapshots_, window);
  m.translational_temperature = steady_mean(from_first(translational_temperature_));
  m.rotational_temperature = steady_mean(from_first(rotational_temperature_));
  // The radial samples in the window (the last one if the window is shorter than their interval).
  const std::size_t first_radial = std::min<std::size_t>(
      std::lower_bound(radial_sample_.begin(), radial_sample_.end(), first) - radial_sample_.begin(),
      radial_sample_.size() - 1);
  m.contact_radial_distribution = std::isnan(contact_g_[first_radial])
                                      ? hom::SteadyMean{nan, nan, nan}
                                      : steady_mean(std::span<const double>(contact_g_).subspan(first_radial));

  hom::PolarSums pooled = polar_[first];
  for (std::size_t k = first + 1; k < polar_.size(); ++k) pooled += polar_[k];
  m.contacts = hom::polar_distributions(pooled);

  // The window's mean profile: each bin's height and velocity weighted by its particle counts.
  hom::VelocityProfile& profile = m.velocity_profile;
  profile.y.assign(velocity_profile_bins, 0.0);
  profile.mean_velocity_x.assign(velocity_profile_bins, 0.0);
  profile.particle_count.assign(velocity_profile_bins, 0.0);
  double height = 0.0;
  for (std::size_t s = first; s < profiles_.size(); ++s) {
    height += box_height_[s];
    for (std::size_t k = 0; k < velocity_profile_bins; ++k) {
      const double n = profiles_[s].particle_count[k];
      profile.y[k] += n * profiles_[s].y[k];
      profile.mean_velocity_x[k] += n * profiles_[s].mean_velocity_x[k];
      profile.particle_count[k] += n;
    }
  }
  const double window_samples = double(profiles_.size() - first);
  height /= window_samples;
  for (std::size_t k = 0; k < velocity_profile_bins; ++k) {
    const double n = profile.particle_count[k];
    profile.y[k] = n > 0 ? profile.y[k] / n : (double(k) + 0.5) * height / double(velocity_profile_bins);
    profile.mean_velocity_x[k] = n > 0 ? profile.mean_velocity_x[k] / n : 0.0;
    profile.particle_count[k] = n / window_samples;  // mean particles per bin per sample
  }
  hom::fit_velocity_profile(profile, 0.0, height, shear_band_threshold);

  const double width = radial_bin_width * diameter_;
  m.radial_distribution.g = mean_row(std::span(radial_g_).subspan(first_radial));
  for (std::size_t k = 0; k < radial_bins_; ++k) m.radial_distribution.r.push_back((double(k) + 0.5) * width);
  if (!flow_plane_angle_.empty()) {
    m.flow_plane_angle = mean_density(std::span(flow_plane_angle_).subspan(first));
    m.flow_polar_angle = mean_density(std::span(flow_polar_angle_).subspan(first));
  }
  return m;
}

}  // namespace bagnold::app
