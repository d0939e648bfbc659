#pragma once
// Time average of coarse-grained samples (coarse_graining.h) over a steady window, node by node,
// with blocking standard errors (time_series_statistics.h) that account for the correlation of
// successive samples:
//   density, momentum density, contact stress: means of the samples;
//   velocity V = <p> / <rho>: mass-weighted, its error that of the linearised ratio,
//     (p_t - V rho_t) / <rho> (the delta method);
//   kinetic stress: <flux> about the mean flow; without one <flux> - <p><p>/<rho>, fluctuations
//     about the window's local mean velocity, so the temporal fluctuations of the local velocity
//     count as kinetic stress; its error from the linearised series
//     flux_t - p_t V - V p_t + rho_t V V;
//   total stress: kinetic + contact, its error from blocking the sum of the two linearised series
//     (the parts are correlated: a denser, more agitated moment carries more of both).
// Every sample must have the grid's node count: a grid that follows a box changing in height keeps
// its nodes at fixed fractions of it, and `grid` gives the positions to report.
#include <span>

#include "bagnold/homogenization/coarse_graining.h"

namespace bagnold::homogenization {

struct CoarseGrainedAverage {
  CoarseGrainedFields mean;
  CoarseGrainedFields standard_error;  // position: the nodes again
  std::vector<Eigen::Matrix3d> stress_standard_error;  // of kinetic + contact stress, Pa
  std::size_t samples = 0;
  // n / (2 tau) of the density at the node of largest mean density: how many independent samples
  // the window is worth where the material is.
  double effective_samples = 0.0;
};

// Throws std::invalid_argument for an empty window or samples of different node counts.
CoarseGrainedAverage average_coarse_grained(std::span<const CoarseGrainedSample> window,
                                            const CoarseGrainingGrid& grid);

}  // namespace bagnold::homogenization
