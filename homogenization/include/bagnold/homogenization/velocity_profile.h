#pragma once
// Mean flow velocity across the gradient direction, to show that a Lees-Edwards cell shears
// homogeneously. Homogeneous simple shear has a linear profile v_x(y); a shear band (the shear
// concentrated in a layer, the rest moving nearly rigidly) bends it. The profile is binned in y,
// fitted by least squares with each bin weighted by its particle count, and its largest deviation
// from the line is compared with the velocity difference the line spans across the cell.
// Choose the threshold above the sampling noise of a bin, sqrt(T / particles per bin) relative to
// that difference, or average the profile over snapshots first.
#include <span>
#include <vector>

#include "bagnold/homogenization/snapshot.h"

namespace bagnold::homogenization {

struct VelocityProfile {
  // Mass-weighted mean height of the bin's particles (the centre of an empty bin), m: the mean
  // velocity belongs there, so a linear profile is fitted exactly however the bin is filled.
  std::vector<double> y;
  std::vector<double> mean_velocity_x;  // mass-weighted mean v_x in the bin, m/s (0 if empty)
  std::vector<double> particle_count;   // particles in the bin
  double fitted_shear_rate = 0.0;       // slope of the least-squares line, 1/s
  double fitted_velocity_at_centre = 0.0;  // the line at the middle of [y_min, y_max], m/s
  // max over occupied bins of |mean v_x - line| / |fitted_shear_rate (y_max - y_min)|.
  double relative_deviation = 0.0;
  bool shear_banded = false;            // relative_deviation > banding_threshold
};

// Particles outside [y_min, y_max) are left out; at least two bins must be occupied.
VelocityProfile velocity_profile(std::span<const ParticleSample> particles, double y_min, double y_max,
                                 std::size_t bins, double banding_threshold);

// The fit of a profile whose y, mean_velocity_x and particle_count are filled (e.g. averaged over
// snapshots): sets the fitted line, relative_deviation and shear_banded. Throws
// std::invalid_argument for fewer than two occupied bins.
void fit_velocity_profile(VelocityProfile& profile, double y_min, double y_max, double banding_threshold);

}  // namespace bagnold::homogenization
