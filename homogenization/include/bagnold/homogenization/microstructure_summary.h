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
#include "bagnold/homogenization/time_series_statistics.h"

namespace bagnold::homogenization {

struct MicrostructureSnapshot {
  std::size_t oriented_particles = 0;  // the non-spherical ones, whose axes `order` describes
  OrientationOrder order;
  double effective_projected_area = 0.0;
  Coordination coordination;
  double contacts = 0.0;  // the fabrics' weight when snapshots are pooled
  Eigen::Matrix3d contact_fabric = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d branch_fabric = Eigen::Matrix3d::Zero();
  ContactAnisotropies anisotropies;
  ContactHarmonics harmonics;  // what the anisotropies are made of
};

// Everything above for a snapshot, A_eff across the flow direction x. The order tensor and A_eff
// are those of the non-spherical particles (a sphere's axis is arbitrary); without any, the order
// is left at zero and A_eff = 1, the sphere's.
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
  // The averaging window: snapshots [first_steady_snapshot, snapshots), and whether the run had
  // reached a steady state there (detect_microstructure_steady_state, or the caller's window).
  std::size_t first_steady_snapshot = 0, snapshots = 0;
  bool steady = false;
  // Orientation statistics (order_parameter, director_angle, director) are NaN without
  // non-spherical particles.
  // Angles (director, anisotropy directions) are averaged as numbers in [-pi/2, pi/2): meaningful
  // while they stay away from the fold at +-pi/2, as the directions of shear flows do.
  SteadyMean order_parameter, director_angle, effective_projected_area;
  SteadyMean coordination_number, rattler_fraction, network_coordination_number;
  // Principal axis of the time-averaged order tensor (the per-snapshot director has no sign to
  // average).
  Eigen::Vector3d director = Eigen::Vector3d::UnitX();
  // Fabrics and anisotropies pool the contacts of the window's snapshots (each snapshot's fabric
  // weighted by its contacts; the anisotropies of the summed ContactHarmonics), so that snapshots
  // with few contacts or none do not bias them; their standard errors are the blocking errors of
  // the linearised ratio estimators (the delta method on the per-snapshot sums).
  SteadyTensor contact_fabric, branch_fabric;
  std::array<SteadyAnisotropy, 5> anisotropies;  // in the order of anisotropy_kinds
};

// The end of the transient by MSER-5 (time_series_statistics.h) on the order parameter and the
// coordination number, the slowest to settle: the later of the two; steady = false when either
// transient fills more than half the run or the run has fewer than 100 snapshots to judge by.
SteadyStateDetection detect_microstructure_steady_state(std::span<const MicrostructureSnapshot> series);

// Block averages over the snapshots from window.first_steady_sample on (a scene may widen the
// detected transient to that of its other observables, so that every average shares one window).
// Throws std::invalid_argument for an empty window.
MicrostructureSummary summarize_microstructure(std::span<const MicrostructureSnapshot> series,
                                               const SteadyStateDetection& window);

}  // namespace bagnold::homogenization
