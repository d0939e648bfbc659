/**
 * @file
 * @brief Steady-state detection and blocking error estimates on synthetic series with known
 *        statistics. All random series come from fixed seeds, so every run sees the same numbers.
 */
#include "bagnold/homogenization/time_series_statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <vector>

namespace bagnold::homogenization {
namespace {

std::vector<double> white_noise(std::size_t n, double mean, double sigma, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::normal_distribution<double> noise(mean, sigma);
  std::vector<double> series(n);
  for (double& x : series) x = noise(generator);
  return series;
}

// x_{k+1} = a x_k + w_k with unit-variance Gaussian w, started from the stationary distribution
// (variance 1/(1-a^2)) so that the series has no transient.
std::vector<double> ar1_process(std::size_t n, double a, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> series(n);
  series[0] = noise(generator) / std::sqrt(1.0 - a * a);
  for (std::size_t k = 1; k < n; ++k) series[k] = a * series[k - 1] + noise(generator);
  return series;
}

TEST(BlockAverage, LevelEstimatesMatchHandComputation) {
  // python3: x=[3,1,4,1,5,9,2,6,5,3,5,8,9,7,9,3]; per level sqrt(c/(n-1)) with c the 1/n variance,
  // then x=[(x[2i]+x[2i+1])/2 ...]: 0.695221787153807, 0.773443136703847, 0.9947780321927768, 1.125
  const std::vector<double> series{3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5, 8, 9, 7, 9, 3};
  const BlockAverage average = block_average(series);
  ASSERT_EQ(average.level_standard_errors.size(), 4u);
  EXPECT_NEAR(average.level_standard_errors[0], 0.695221787153807, 1e-14);
  EXPECT_NEAR(average.level_standard_errors[1], 0.773443136703847, 1e-14);
  EXPECT_NEAR(average.level_standard_errors[2], 0.9947780321927768, 1e-14);
  EXPECT_NEAR(average.level_standard_errors[3], 1.125, 1e-14);
  EXPECT_DOUBLE_EQ(average.mean, 80.0 / 16.0);
  EXPECT_EQ(average.samples, 16u);
  // 16 samples are too few for a plateau; the answer is the larger of the two levels with at
  // least 8 blocks (levels 0 and 1).
  EXPECT_FALSE(average.plateau);
  EXPECT_EQ(average.standard_error, average.level_standard_errors[1]);
  EXPECT_NEAR(average.standard_error_uncertainty, 0.773443136703847 / std::sqrt(2.0 * 7.0), 1e-14);
}

TEST(BlockAverage, WhiteNoiseGivesNaiveStandardError) {
  constexpr std::size_t n = 10000;
  constexpr double sigma = 2.0;
  const BlockAverage average = block_average(white_noise(n, 3.0, sigma, 20240601));
  const double expected = sigma / std::sqrt(static_cast<double>(n));
  EXPECT_TRUE(average.plateau);
  EXPECT_NEAR(average.standard_error, expected, 0.15 * expected);
  // tau is proportional to se^2, so the 15% band on se becomes about 30% on tau = 1/2.
  EXPECT_NEAR(average.correlation_time_samples, 0.5, 0.3 * 0.5);
  EXPECT_NEAR(average.mean, 3.0, 3.0 * expected);
}

TEST(BlockAverage, Ar1ProcessMatchesExactAsymptoticError) {
  constexpr std::size_t n = 4'000'000;  // not a power of two: odd levels drop their last block
  constexpr double a = 0.9;
  const BlockAverage average = block_average(ar1_process(n, a, 7));

  const double sigma_x = 1.0 / std::sqrt(1.0 - a * a);
  const double exact_error = sigma_x * std::sqrt((1.0 + a) / ((1.0 - a) * static_cast<double>(n)));
  const double exact_tau = (1.0 + a) / (2.0 * (1.0 - a));

  ASSERT_TRUE(average.plateau);
  // Tolerance: the reported estimate scatters with its own standard deviation
  // standard_error_uncertainty = se/sqrt(2(n_k-1)); 3 of them is a 99.7% band. Blocks of b samples
  // also bias se^2 low by 2a/(b(1-a)(1+a)) = 9.5/b relative (exact AR(1) block-mean variance);
  // block_average reports two levels past Jonsson's, where this is a fraction of the scatter (see
  // its documentation), so no allowance is added. The band must be tight for the test to mean
  // anything: below 5% of the value here.
  const double tolerance = 3.0 * average.standard_error_uncertainty;
  ASSERT_LT(tolerance, 0.05 * exact_error);
  EXPECT_NEAR(average.standard_error, exact_error, tolerance);
  // tau = n se^2/(2 s^2) carries twice the relative error of se (s^2 is far more precise).
  EXPECT_NEAR(average.correlation_time_samples, exact_tau, 2.0 * tolerance / exact_error * exact_tau);
  // The naive estimate (level 0) is too small by sqrt(2 tau): blocking has to matter here.
  EXPECT_LT(average.level_standard_errors.front(), 0.4 * average.standard_error);
}

TEST(BlockAverage, CorrelationLongerThanSeriesGivesNoPlateau) {
  // a = 0.999: tau = 999.5 samples, while 2000 samples leave only 2 correlation times.
  const BlockAverage average = block_average(ar1_process(2000, 0.999, 11));
  EXPECT_FALSE(average.plateau);
  // The reported value is the largest of the levels with at least 8 blocks (levels 0..7 here).
  double largest = 0.0;
  for (std::size_t level = 0; level <= 7; ++level)
    largest = std::max(largest, average.level_standard_errors[level]);
  EXPECT_DOUBLE_EQ(average.standard_error, largest);
}

TEST(BlockAverage, ConstantSeriesHasZeroErrorAndNoNaN) {
  const std::vector<double> series(1000, 4.2);
  const BlockAverage average = block_average(series);
  EXPECT_DOUBLE_EQ(average.mean, 4.2);
  EXPECT_EQ(average.standard_error, 0.0);
  EXPECT_EQ(average.standard_error_uncertainty, 0.0);
  EXPECT_EQ(average.correlation_time_samples, 0.5);
  EXPECT_TRUE(average.plateau);
  for (const double level_error : average.level_standard_errors) EXPECT_EQ(level_error, 0.0);

  const SteadyStateAverage steady = steady_state_average(series);
  EXPECT_TRUE(steady.detection.steady);
  EXPECT_EQ(steady.detection.first_steady_sample, 0u);
  EXPECT_EQ(steady.relative_error(), 0.0);
}

TEST(BlockAverage, TooShortSeriesHasNoPlateau) {
  const std::vector<double> series{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  const BlockAverage average = block_average(series);
  EXPECT_FALSE(average.plateau);
  EXPECT_DOUBLE_EQ(average.mean, 5.5);
  // Only level 0 has 8 blocks: s/sqrt(n) with s^2 = 55/6 (variance of 1..10).
  EXPECT_NEAR(average.standard_error, std::sqrt(55.0 / 6.0 / 10.0), 1e-14);
  EXPECT_NEAR(average.correlation_time_samples, 0.5, 1e-14);
  EXPECT_EQ(detect_steady_state(series).steady, false);

  const BlockAverage single = block_average(std::vector<double>{2.5});
  EXPECT_FALSE(single.plateau);
  EXPECT_EQ(single.mean, 2.5);
  EXPECT_TRUE(std::isinf(single.standard_error));

  EXPECT_THROW(block_average(std::vector<double>{}), std::invalid_argument);
}

TEST(SteadyState, WhiteNoiseIsSteadyFromNearTheStart) {
  // Without a transient MSER(d) rises on average like 1/(m - d) and only the scatter of the first
  // few batch means can pull its minimum away from d = 0; 1000 samples (200 batches) is far out.
  const SteadyStateDetection detection = detect_steady_state(white_noise(20000, 1.0, 1.0, 99));
  EXPECT_TRUE(detection.steady);
  EXPECT_LT(detection.first_steady_sample, 1000u);
}

TEST(SteadyState, DriftThroughoutIsNotSteady) {
  // A ramp never settles: MSER keeps falling as more of it is cut, so the minimum lies late.
  std::vector<double> series = white_noise(20000, 0.0, 0.1, 5);
  for (std::size_t k = 0; k < series.size(); ++k) series[k] += 1e-4 * static_cast<double>(k);
  EXPECT_FALSE(detect_steady_state(series).steady);
}

TEST(SteadyState, ExponentialTransientIsCutAndMeanIsUnbiased) {
  constexpr std::size_t n = 20000;
  constexpr double amplitude = 5.0;
  constexpr double decay_samples = 200.0;
  std::vector<double> series = white_noise(n, 0.0, 1.0, 31415);
  for (std::size_t k = 0; k < n; ++k)
    series[k] += amplitude * std::exp(-static_cast<double>(k) / decay_samples);

  const SteadyStateAverage result = steady_state_average(series);
  const std::size_t cut = result.detection.first_steady_sample;
  ASSERT_TRUE(result.detection.steady);
  EXPECT_LT(cut, n / 2);
  // MSER balances the remaining bias against the lost samples; balancing the derivative of MSER(d)
  // puts the cut where the transient has fallen to about the scatter of a batch mean (1/sqrt(5)),
  // i.e. past 200 ln(5 sqrt(5)) = 483 samples. We require at least that the transient is below the
  // single-sample noise (k > 200 ln 5 = 322).
  EXPECT_GT(static_cast<double>(cut), decay_samples * std::log(amplitude));
  // What matters downstream: the bias the kept transient adds to the mean,
  // sum_{k >= cut} 5 exp(-k/200) / (n - cut), stays below one standard error...
  const double kept_bias = amplitude * std::exp(-static_cast<double>(cut) / decay_samples) /
                           (1.0 - std::exp(-1.0 / decay_samples)) / static_cast<double>(n - cut);
  EXPECT_LT(kept_bias, result.average.standard_error);
  // ...and the measured mean agrees with the true steady mean 0 within 3 standard errors.
  EXPECT_NEAR(result.average.mean, 0.0, 3.0 * result.average.standard_error);
  EXPECT_EQ(result.average.samples, n - cut);
  // Without the cut the mean is off by 5*200/n = 0.05, about 7 standard errors: the test
  // discriminates.
  EXPECT_GT(std::abs(block_average(series).mean), 5.0 * result.average.standard_error);
}

}  // namespace
}  // namespace bagnold::homogenization
