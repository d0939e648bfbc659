#pragma once
// The microstructure of a shear-cell run, measured by the homogenization library on every sample
// of the time series from the sample's particles and contacts (engine_*_samples.h), and averaged
// over the run's steady window with blocking standard errors:
//   per sample      coordination and rattlers, contact and branch fabric, the Fourier anisotropies
//                   a_c, a_n, a_t, a_ln, a_lt, orientation order and A_eff (non-spherical bodies),
//                   translational and rotational temperature, g at contact (spheres; every
//                   10th sample);
//   pooled          the polar distributions of the contacts (their contacts summed over the
//                   window), the mean velocity profile across y with its shear-band flag, g(r),
//                   and the orientation densities (non-spherical bodies), averaged over the window,
//                   each bin with its blocking standard error;
//   fields          coarse-grained density, momentum, velocity, kinetic and contact stress on a
//                   grid that follows the box (nodes at fixed fractions of its sides), with the
//                   Lees-Edwards images and the fluctuations about the imposed shear, averaged
//                   node by node with blocking errors (homogenization/coarse_grained_average.h).
// Everything here is O(N + contacts) per sample (the fields: times the nodes within a kernel's
// reach); samples come every Run/Sample strain only.
#include <span>
#include <vector>

#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/homogenization/coarse_grained_average.h"
#include "bagnold/homogenization/contact_fabric.h"
#include "bagnold/homogenization/microstructure_summary.h"
#include "bagnold/homogenization/orientation_order.h"
#include "bagnold/homogenization/radial_distribution.h"
#include "bagnold/homogenization/snapshot.h"
#include "bagnold/homogenization/velocity_profile.h"
#include "sample_chunks.h"

namespace bagnold::app {

// Resolution of the pooled distributions.
inline constexpr std::size_t polar_bins = 18;           // 10 degrees
inline constexpr std::size_t velocity_profile_bins = 10;
inline constexpr std::size_t orientation_bins = 18;
inline constexpr double radial_bin_width = 0.05;        // in diameters: g at contact is g on [d, 1.05 d)
// g(r) is measured on every 10th sample only: its pair search costs some tens of steps' worth of
// pair work, and successive samples of it are strongly correlated anyway.
inline constexpr std::size_t radial_sample_interval = 10;
// A window-averaged profile that leaves the fitted line by more than this fraction of the velocity
// difference across the cell is flagged as shear-banded. The sampling noise of a bin averaged over
// the window, sqrt(T / (particles per bin x independent samples)) / (shear_rate L_y), is far below
// it in any run long enough to average; a shear band bends the profile by tens of per cent.
inline constexpr double shear_band_threshold = 0.1;

// Coarse-grained fields of the cell (Output/Coarse graining).
struct CoarseGrainingSettings {
  std::vector<int> axes{1};  // grid axes in increasing order, 0 x, 1 y, 2 z; empty: no fields
  homogenization::KernelShape kernel = homogenization::KernelShape::gaussian;
  double kernel_width = 1.0;  // w, in diameters
  double node_spacing = 0.5;  // in kernel widths, rounded to whole cells per box side
};

struct MicrostructureSettings {
  double radial_range = 1.5;  // of g(r), in diameters (at most half the shortest box side)
  CoarseGrainingSettings coarse_graining;
  int threads = 1;  // OpenMP threads of the coarse graining and the pair distances (the run's)
};

struct ShearCellMicrostructure {
  homogenization::MicrostructureSummary summary;  // the window, Z, rattlers, fabrics, anisotropies, S, A_eff
  homogenization::SteadyMean translational_temperature, rotational_temperature;  // m^2/s^2
  homogenization::SteadyMean contact_radial_distribution;  // g on [d, 1.05 d); NaN for non-spherical bodies
  homogenization::PolarDistributions contacts;               // pooled over the window
  homogenization::VelocityProfile velocity_profile;          // averaged over the window, then fitted
  homogenization::PolarDistributions contacts_stderr;        // blocking errors of each bin
  homogenization::RadialDistribution radial_distribution;    // r from 0 to the radial range, averaged over the window
  std::vector<double> radial_distribution_stderr;
  // Non-spherical bodies only (empty densities for spheres), averaged over the window.
  homogenization::AngleDensity flow_plane_angle, flow_polar_angle;
  std::vector<double> flow_plane_angle_stderr, flow_polar_angle_stderr;
  // Coarse-grained fields (no nodes when switched off), on the grid of the window's mean box.
  homogenization::CoarseGraining coarse_graining;
  homogenization::CoarseGrainedAverage fields;
};

// What the sampler has recorded so far: per sample, and per radial sample for g. Part of the run's
// state (shear_cell_state.h), so that a checkpoint holds it and a resumed run averages over the
// samples taken before the interruption too.
struct MicrostructureRecords {
  std::size_t radial_bins = 0;  // fixed by the first sample's box
  std::vector<homogenization::MicrostructureSnapshot> snapshots;
  std::vector<double> translational_temperature, rotational_temperature, box_height;
  std::vector<std::size_t> radial_sample;  // the samples g was measured on
  std::vector<double> contact_g;
  std::vector<std::vector<double>> radial_g;
  std::vector<homogenization::PolarSums> polar;
  std::vector<homogenization::VelocityProfile> profiles;
  // Non-spherical bodies only (empty for spheres).
  std::vector<homogenization::AngleDensity> flow_plane_angle, flow_polar_angle;
  // Coarse-grained fields: nodes per grid axis and the box's sides, both from the first sample
  // (the nodes then keep their fractions of the sides), and the samples' deposits in chunks (the one
  // record whose size grows with the box: bounded memory in long runs, sample_chunks.h).
  std::vector<std::size_t> field_points;
  dem::Vec3 field_box;
  SampleChunks<homogenization::CoarseGrainedSample> fields;
};

class MicrostructureSampler {
 public:
  // diameter: the (equivalent) particle diameter, the unit of the radial distribution;
  // frictional: rattlers are bodies with fewer than 2 contacts, else fewer than 4;
  // records: where the samples go, empty for a fresh run (it must outlive the sampler).
  MicrostructureSampler(double diameter, bool frictional, const MicrostructureSettings& settings,
                        MicrostructureRecords& records);

  // What the runner's time series takes from one sample.
  struct Sample {
    Eigen::Matrix3d kinetic_stress, contact_stress;  // Pa (snapshot_stress.h)
    homogenization::MicrostructureSnapshot microstructure;
    double translational_temperature, rotational_temperature;
  };

  Sample add(std::span<const homogenization::ParticleSample> particles,
             std::span<const homogenization::ContactSample> contacts, const dem::LeesEdwardsBox& box);

  // MSER-5 on the order parameter and the coordination number (microstructure_summary.h).
  homogenization::SteadyStateDetection steady_state() const;

  // Averages over the samples from window.first_steady_sample on.
  ShearCellMicrostructure summarize(const homogenization::SteadyStateDetection& window) const;

 private:
  // The coarse graining of a box: its grid, kernel, Lees-Edwards images and mean shear flow.
  homogenization::CoarseGraining coarse_graining(const dem::Vec3& lengths, double offset, double shear_rate) const;

  double diameter_;
  std::size_t rattler_threshold_;
  MicrostructureSettings settings_;
  MicrostructureRecords& records_;
};

}  // namespace bagnold::app
