/**
 * @file
 * @brief Statistics of correlated time series: steady-state detection (MSER-5) and the standard
 *        error of a time average by blocking (Flyvbjerg & Petersen 1989, plateau chosen by
 *        Jonsson 2018).
 *
 * Shear-cell observables (stress, solid fraction, granular temperature) are sampled every few
 * steps, so consecutive samples are correlated and the naive sigma/sqrt(n) understates the error
 * of their mean. The functions here turn such a series into a mean with an honest error bar.
 */
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace bagnold::homogenization {

/// Where the initial transient of a series ends.
struct SteadyStateDetection {
  std::size_t first_steady_sample;  ///< index of the first sample of the steady part
  bool steady;                      ///< false: the transient fills more than half of the series
};

/**
 * @brief Marginal Standard Error Rule on batch means of 5 samples (MSER-5; White 1997,
 *        Simulation 69:323, doi:10.1177/003754979706900601).
 *
 * With Z_j the means of consecutive batches of 5 samples (j = 0..m-1; an incomplete last batch is
 * left out), the truncation d* (in batches) minimises
 * \f[ \mathrm{MSER}(d) = \frac{1}{(m-d)^2} \sum_{j=d}^{m-1} \left(Z_j - \bar Z_d\right)^2, \f]
 * the squared standard error of the mean of the kept batches, which grows both when a transient is
 * kept (bias inflates the spread) and when steady data are thrown away (fewer batches).
 *
 * The last 10 batches are never candidates: there the statistic rests on a handful of batch means
 * and can be small by chance. If d* lies in the second half of the series the run is too short to
 * have reached a steady state: steady = false, first_steady_sample still reports 5 d*. Series of
 * fewer than 100 samples (20 batches) are too short to judge: {0, false}.
 *
 * @param[in] series samples in time order
 */
SteadyStateDetection detect_steady_state(std::span<const double> series);

/// Mean of a correlated series with its blocking error estimate.
struct BlockAverage {
  double mean;                         ///< mean of all samples
  double standard_error;               ///< standard error of the mean at the reported level
  double standard_error_uncertainty;   ///< standard_error / sqrt(2 (n_level - 1)), random part
  /// Integrated autocorrelation time in samples, tau = n se^2 / (2 s^2) with s^2 the unbiased
  /// sample variance: about 0.5 for uncorrelated samples (exactly 0.5, by convention, for a
  /// constant series).
  double correlation_time_samples;
  std::size_t samples;                 ///< n
  bool plateau;                        ///< false: the series is too short for its correlation time
  std::vector<double> level_standard_errors;  ///< estimate at each level with >= 2 blocks
};

/**
 * @brief Standard error of the mean by blocking (Flyvbjerg & Petersen 1989, J. Chem. Phys.
 *        91:461, doi:10.1063/1.457480).
 *
 * Level 0 is the series; level k+1 averages neighbour pairs of level k (an odd last block is
 * dropped). With n_k blocks of variance c_k (normalised by n_k), the estimate at level k is
 * \f[ \sigma_k = \sqrt{c_k/(n_k-1)}, \qquad \delta\sigma_k = \sigma_k/\sqrt{2(n_k-1)} . \f]
 * It rises with k while the blocks are shorter than the correlation time and then stays on a
 * plateau.
 *
 * Plateau rule, after Jonsson (2018), Phys. Rev. E 98:043304, doi:10.1103/PhysRevE.98.043304.
 * Blocks of level k are uncorrelated when their lag-1 autocorrelation r_k vanishes; under that
 * hypothesis n_k r_k^2 is asymptotically chi^2 with one degree of freedom, so
 * M_j = sum_{k >= j} n_k r_k^2 is chi^2 with (number of levels from j on) degrees of freedom.
 * j* is the first level at which M_j lies below the 99% quantile. A correlation just too weak to
 * be detected there still biases sigma_j* low by about r_j* ~ 1/sqrt(n_j*), as much as its random
 * error: on AR(1) series (a = 0.9 and 0.99, 2e4 to 1e6 samples, a few hundred seeds each) the band
 * of 3 delta-sigma around sigma_j* misses the exact value in 30–60% of the cases. We therefore
 * report level j* + 2. The bias falls like 1/(block size) and the random error grows like
 * sqrt(block size), so two levels shrink their ratio 8-fold, and the same AR(1) series are then
 * covered in 97–100% of the cases.
 *
 * plateau = true when level j* + 2 exists and has at least 8 blocks. Otherwise (the series is too
 * short for its correlation time, or has fewer than 32 samples) plateau = false and the largest
 * estimate of the levels with >= 8 blocks is returned (level 0 for fewer than 8 samples):
 * correlated blocks bias every estimate low, the largest least.
 *
 * A single sample gives standard error, its uncertainty and the correlation time +infinity.
 *
 * @param[in] series samples in time order, at least one
 * @throws std::invalid_argument for an empty series
 */
BlockAverage block_average(std::span<const double> series);

/// Mean of the steady part of a series, as the run controller needs it.
struct SteadyStateAverage {
  SteadyStateDetection detection;
  BlockAverage average;  ///< of the samples from detection.first_steady_sample on
  /// standard_error / |mean|; 0 when both vanish, +infinity for a zero mean with a nonzero error.
  double relative_error() const;
};

/**
 * @brief Detects the end of the transient (detect_steady_state) and block-averages the rest
 *        (block_average). The average is formed even when detection.steady is false (it then
 *        describes the tail after the MSER minimum); callers check detection.steady.
 * @param[in] series samples in time order, at least one
 */
SteadyStateAverage steady_state_average(std::span<const double> series);

}  // namespace bagnold::homogenization
