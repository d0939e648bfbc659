/**
 * @file
 * @brief MSER-5 steady-state detection and Flyvbjerg–Petersen blocking with Jonsson's plateau rule.
 */
#include "bagnold/homogenization/time_series_statistics.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace bagnold::homogenization {

namespace {

constexpr std::size_t mser_batch_size = 5;
// Truncations that keep fewer batches than this are not candidates (see the header).
constexpr std::size_t mser_minimum_kept_batches = 10;
// Blocking levels with fewer blocks give too noisy an estimate to be reported as a result.
constexpr std::size_t minimum_blocks_for_estimate = 8;
// Levels between the first one whose blocks test as uncorrelated and the reported one (header).
constexpr std::size_t plateau_safety_levels = 2;

constexpr double infinity = std::numeric_limits<double>::infinity();

// Summing deviations from the first value keeps a constant series exactly constant (no rounding
// residue that would look like a correlated signal) and reduces cancellation in general.
double mean_of(std::span<const double> values) {
  const double reference = values.front();
  double sum_of_deviations = 0.0;
  for (const double value : values) sum_of_deviations += value - reference;
  return reference + sum_of_deviations / static_cast<double>(values.size());
}

// Sum of squared deviations from the mean of the values.
double sum_of_squared_deviations(std::span<const double> values, double mean) {
  double sum = 0.0;
  for (const double value : values) sum += (value - mean) * (value - mean);
  return sum;
}

// Upper 99% quantile of the chi^2 distribution with the given degrees of freedom, by the
// Wilson–Hilferty cube-root normal approximation (Wilson & Hilferty 1931, PNAS 17:684):
// q = k (1 - 2/(9k) + z sqrt(2/(9k)))^3 with z the standard normal 99% quantile. Its relative
// error is below 1% already at k = 1 (6.59 against the exact 6.63) and shrinks with k.
double chi_squared_quantile_99(std::size_t degrees_of_freedom) {
  constexpr double normal_quantile_99 = 2.3263478740408408;
  const double k = static_cast<double>(degrees_of_freedom);
  const double h = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - h + normal_quantile_99 * std::sqrt(h), 3);
}

// One blocking level: its number of blocks, standard-error estimate and the Jonsson statistic
// term n_k r_k^2 (r_k the lag-1 autocorrelation of the blocks).
struct BlockingLevel {
  std::size_t blocks;
  double standard_error;
  double correlation_statistic;
};

BlockingLevel analyse_level(std::span<const double> blocks) {
  const std::size_t n = blocks.size();
  const double mean = mean_of(blocks);
  const double variance = sum_of_squared_deviations(blocks, mean) / static_cast<double>(n);
  double lag_one_covariance = 0.0;
  for (std::size_t i = 0; i + 1 < n; ++i) lag_one_covariance += (blocks[i] - mean) * (blocks[i + 1] - mean);
  lag_one_covariance /= static_cast<double>(n);
  // Identical blocks show no correlation; this keeps a constant series free of 0/0.
  const double autocorrelation = variance > 0.0 ? lag_one_covariance / variance : 0.0;
  return {n, std::sqrt(variance / static_cast<double>(n - 1)),
          static_cast<double>(n) * autocorrelation * autocorrelation};
}

// All levels with at least two blocks; level k+1 averages neighbour pairs of level k.
std::vector<BlockingLevel> blocking_levels(std::span<const double> series) {
  std::vector<BlockingLevel> levels;
  std::vector<double> blocks(series.begin(), series.end());
  while (blocks.size() >= 2) {
    levels.push_back(analyse_level(blocks));
    const std::size_t pairs = blocks.size() / 2;  // an odd last block is dropped
    for (std::size_t i = 0; i < pairs; ++i) blocks[i] = 0.5 * (blocks[2 * i] + blocks[2 * i + 1]);
    blocks.resize(pairs);
  }
  return levels;
}

// Jonsson's choice: the first level j with M_j = sum_{k >= j} n_k r_k^2 below the chi^2 99%
// quantile for (levels.size() - j) degrees of freedom. The last level (2 or 3 blocks) always
// qualifies: |r| <= cos(pi/(n+1)) bounds n r^2 by 3/2, below the one-degree quantile 6.6.
std::size_t first_uncorrelated_level(const std::vector<BlockingLevel>& levels) {
  std::vector<double> tail_statistic(levels.size());
  double sum = 0.0;
  for (std::size_t k = levels.size(); k-- > 0;) {
    sum += levels[k].correlation_statistic;
    tail_statistic[k] = sum;
  }
  for (std::size_t j = 0; j + 1 < levels.size(); ++j)
    if (tail_statistic[j] < chi_squared_quantile_99(levels.size() - j)) return j;
  return levels.size() - 1;
}

}  // namespace

SteadyStateDetection detect_steady_state(std::span<const double> series) {
  const std::size_t batches = series.size() / mser_batch_size;
  if (batches < 2 * mser_minimum_kept_batches) return {0, false};

  std::vector<double> batch_means(batches);
  for (std::size_t j = 0; j < batches; ++j)
    batch_means[j] = mean_of(series.subspan(j * mser_batch_size, mser_batch_size));

  // Welford's running mean and sum of squared deviations, accumulated from the end, give
  // MSER(d) for every truncation d in one pass without cancellation.
  const std::size_t last_candidate = batches - mser_minimum_kept_batches;
  double running_mean = 0.0;
  double squared_deviations = 0.0;
  double smallest_mser = infinity;
  std::size_t best_truncation = 0;
  for (std::size_t d = batches; d-- > 0;) {
    const double kept = static_cast<double>(batches - d);
    const double delta = batch_means[d] - running_mean;
    running_mean += delta / kept;
    squared_deviations += delta * (batch_means[d] - running_mean);
    // "<=" while walking backwards keeps the earliest truncation among equal minima.
    if (d <= last_candidate && squared_deviations / (kept * kept) <= smallest_mser) {
      smallest_mser = squared_deviations / (kept * kept);
      best_truncation = d;
    }
  }
  return {best_truncation * mser_batch_size, 2 * best_truncation <= batches};
}

BlockAverage block_average(std::span<const double> series) {
  if (series.empty()) throw std::invalid_argument("block_average: the series is empty");
  const std::size_t n = series.size();
  const double mean = mean_of(series);
  if (n == 1) return {mean, infinity, infinity, infinity, 1, false, {}};

  const std::vector<BlockingLevel> levels = blocking_levels(series);
  BlockAverage result{mean, 0.0, 0.0, 0.0, n, false, {}};
  for (const BlockingLevel& level : levels) result.level_standard_errors.push_back(level.standard_error);

  const std::size_t plateau_level = first_uncorrelated_level(levels) + plateau_safety_levels;
  result.plateau =
      plateau_level < levels.size() && levels[plateau_level].blocks >= minimum_blocks_for_estimate;
  const BlockingLevel* reported = result.plateau ? &levels[plateau_level] : &levels.front();
  if (!result.plateau) {
    // The largest estimate among the levels with enough blocks (level 0 alone for a series
    // shorter than that): correlated blocks bias every estimate low, the largest least.
    for (const BlockingLevel& level : levels)
      if (level.blocks >= minimum_blocks_for_estimate && level.standard_error > reported->standard_error)
        reported = &level;
  }
  result.standard_error = reported->standard_error;
  result.standard_error_uncertainty =
      reported->standard_error / std::sqrt(2.0 * static_cast<double>(reported->blocks - 1));

  // tau = n se^2 / (2 s^2): the level-0 estimate se^2 = s^2/n gives exactly 1/2.
  const double sample_variance = sum_of_squared_deviations(series, mean) / static_cast<double>(n - 1);
  result.correlation_time_samples =
      sample_variance > 0.0
          ? static_cast<double>(n) * result.standard_error * result.standard_error / (2.0 * sample_variance)
          : 0.5;
  return result;
}

double SteadyStateAverage::relative_error() const {
  if (average.standard_error == 0.0) return 0.0;
  return average.standard_error / std::abs(average.mean);
}

SteadyStateAverage steady_state_average(std::span<const double> series) {
  const SteadyStateDetection detection = detect_steady_state(series);
  return {detection, block_average(series.subspan(detection.first_steady_sample))};
}

}  // namespace bagnold::homogenization
