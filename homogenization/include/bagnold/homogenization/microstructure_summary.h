#pragma once
// The microstructure of one snapshot, and its time average over the steady part of a run with
// standard errors that account for the correlation of successive snapshots (blocking, see
// time_series_statistics.h).
#include <array>
#include <span>
#include <vector>

#include "bagnold/homogenization/contact_fabric.h"
#include "bagnold/homogenization/coordination.h"
#include "bagnold/homogenization/orientation_order.h"
#include "bagnold/homogenization/snapshot.h"

namespace bagnold::homogenization {

struct MicrostructureSnapshot {
  OrientationOrder order;
  double effective_projected_area = 0.0;
  Coordination coordination;
  Eigen::Matrix3d contact_fabric = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d branch_fabric = Eigen::Matrix3d::Zero();
  ContactAnisotropies anisotropies;
};

// Everything above for a snapshot of non-spherical particles (a sphere's axis is arbitrary),
// A_eff across the flow direction x.
MicrostructureSnapshot measure_microstructure(std::span<const ParticleSample> particles,
                                              std::span<const ContactSample> contacts,
                                              std::size_t rattler_threshold);

// Time average of one observable over the averaging window.
struct SteadyMean {
  double mean = 0.0;
  double standard_error = 0.0;
  double effective_samples = 0.0;  // n / (2 tau): the number of independent snapshots it is worth
};

struct SteadyTensor {
  Eigen::Matrix3d mean = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d standard_error = Eigen::Matrix3d::Zero();
};

struct SteadyAnisotropy {
  SteadyMean magnitude, direction;
};

// The five anisotropies in the order a_c, a_n, a_t, a_ln, a_lt.
inline constexpr std::array<PlaneAnisotropy ContactAnisotropies::*, 5> anisotropy_kinds{
    &ContactAnisotropies::contact, &ContactAnisotropies::normal_force, &ContactAnisotropies::tangential_force,
    &ContactAnisotropies::normal_branch, &ContactAnisotropies::tangential_branch};

struct MicrostructureSummary {
  // The averaging window: snapshots [first_steady_snapshot, snapshots). steady = false when the
  // transient of the order parameter or the coordination number (the slowest to settle) fills more
  // than half the run, or the run has fewer than 100 snapshots to judge by.
  std::size_t first_steady_snapshot = 0, snapshots = 0;
  bool steady = false;
  // Angles (director, anisotropy directions) are averaged as numbers in [-pi/2, pi/2): meaningful
  // while they stay away from the fold at +-pi/2, as the directions of shear flows do.
  SteadyMean order_parameter, director_angle, effective_projected_area;
  SteadyMean coordination_number, rattler_fraction, network_coordination_number;
  // Principal axis of the time-averaged order tensor (the per-snapshot director has no sign to
  // average).
  Eigen::Vector3d director = Eigen::Vector3d::UnitX();
  SteadyTensor contact_fabric, branch_fabric;
  std::array<SteadyAnisotropy, 5> anisotropies;  // in the order of anisotropy_kinds
};

// Throws std::invalid_argument for an empty series.
MicrostructureSummary summarize_microstructure(std::span<const MicrostructureSnapshot> series);

}  // namespace bagnold::homogenization
