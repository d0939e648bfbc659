#include "bagnold/homogenization/radial_distribution.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace bagnold::homogenization {

namespace {
// g from the pair counts of `bins` equal shells of [r_min, r_max).
RadialDistribution normalise(const std::vector<double>& pairs, std::size_t particle_count, double volume, double r_min,
                             double r_max) {
  const std::size_t bins = pairs.size();
  const double width = (r_max - r_min) / double(bins);
  RadialDistribution d;
  const double pair_density = 0.5 * double(particle_count) * double(particle_count - 1) / volume;
  for (std::size_t k = 0; k < bins; ++k) {
    const double inner = r_min + double(k) * width, outer = inner + width;
    const double shell = 4.0 / 3.0 * std::numbers::pi * (outer * outer * outer - inner * inner * inner);
    d.r.push_back(inner + 0.5 * width);
    d.g.push_back(pairs[k] / (pair_density * shell));
  }
  return d;
}

void count(std::vector<double>& pairs, double r, double r_min, double r_max) {
  const double width = (r_max - r_min) / double(pairs.size());
  if (r >= r_min && r < r_max) pairs[std::min(std::size_t((r - r_min) / width), pairs.size() - 1)] += 1.0;
}
}  // namespace

RadialDistribution radial_distribution(std::size_t particle_count, double volume, const SeparationFunction& separation,
                                       double r_min, double r_max, std::size_t bins) {
  std::vector<double> pairs(bins, 0.0);
  for (std::size_t i = 0; i < particle_count; ++i)
    for (std::size_t j = i + 1; j < particle_count; ++j) count(pairs, dem::norm(separation(i, j)), r_min, r_max);
  return normalise(pairs, particle_count, volume, r_min, r_max);
}

RadialDistribution radial_distribution_of_distances(std::size_t particle_count, double volume,
                                                    std::span<const double> pair_distances, double r_min, double r_max,
                                                    std::size_t bins) {
  std::vector<double> pairs(bins, 0.0);
  for (const double r : pair_distances) count(pairs, r, r_min, r_max);
  return normalise(pairs, particle_count, volume, r_min, r_max);
}

double contact_radial_distribution(std::size_t particle_count, double volume, const SeparationFunction& separation,
                                   double contact_distance, double shell_width) {
  return radial_distribution(particle_count, volume, separation, contact_distance, contact_distance + shell_width, 1)
      .g[0];
}

}  // namespace bagnold::homogenization
