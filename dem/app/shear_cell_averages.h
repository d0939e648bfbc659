#pragma once
// What a shear-cell run keeps of each sample and what it averages at the end, shared by the runner
// (samples of the running simulation) and `bagnold homogenize` (samples read back from particle
// snapshots), so that both give the same statistics of the same states:
//   record_sample         appends one sample of the sampler (stresses, temperatures, Z, S, A_eff)
//                         to the run's time series and per-sample stress tensors;
//   average_steady_state  one averaging window for everything, after the transients of p and tau
//                         (MSER-5) and of the microstructure (Z and S), whichever ends last, and
//                         the blocking means and standard errors over it: p, tau, mu, p*, tau*, I,
//                         T, solid fraction, the stress tensors (the total blocked as one series
//                         per component, so its error carries the covariance of its kinetic and
//                         collisional parts), and the microstructure (shear_cell_microstructure.h).
#include "bagnold/dem/lees_edwards_box.h"
#include "shear_cell.h"
#include "shear_cell_state.h"

namespace bagnold::app {

// solid_volume: the particles' volume, m^3; max_overlap: the sample's largest overlap, diameters.
void record_sample(const MicrostructureSampler::Sample& sample, const dem::LeesEdwardsBox& box, double solid_volume,
                   double max_overlap, ShearCellState& run);

// Fills result's averages, window and series from run's records.
void average_steady_state(const ShearCellSettings& settings, const ShearCellState& run,
                          const MicrostructureSampler& sampler, ShearCellResult& result);

}  // namespace bagnold::app
