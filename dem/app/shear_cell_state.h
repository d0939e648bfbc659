#pragma once
// The whole dynamic state of a shear-cell run between two samples: what a checkpoint stores, what
// a resumed run starts from and what a particle snapshot shows. Everything that decides the rest
// of the run is here, so a run resumed from it continues bitwise as if it had never stopped (the
// run draws no random numbers after the set-up).
#include <cstdint>
#include <vector>

#include "bagnold/dem/neighbor_list.h"
#include "bagnold/dem/rigid/capsule_candidates.h"
#include "bagnold/dem/rigid/separation_margins.h"
#include "bagnold/dem/particles.h"
#include "bagnold/dem/quaternion.h"
#include "shear_cell.h"

namespace bagnold::app {

// A particle snapshot written so far.
struct SnapshotRecord {
  std::uint64_t step = 0;
  double strain = 0, time = 0;  // time in s since the start of shear
};

struct ShearCellState {
  // ---- the simulation ----
  dem::ParticleStore particles;                // spheres, or the rigid bodies' centre-of-mass columns
  std::vector<dem::Quaternion> orientation;    // rigid bodies only: body -> world
  std::vector<Vec3> angular_momentum;          // rigid bodies only: world frame, kg m^2/s
  Vec3 principal_moments;                      // rigid bodies only: body frame, kg m^2 (of scale 1)
  std::vector<double> scale;                   // rigid bodies of several sizes: each body's; else empty
  Vec3 box_lengths;                            // m
  double box_offset = 0, box_strain = 0;       // Lees-Edwards image offset (m) and accumulated strain
  dem::NeighborList::State neighbors;          // pairs, contact history and rebuild bookkeeping
  std::optional<dem::CapsuleCandidates::State> candidates;  // rigid bodies only: the pairs the loop visits
  std::optional<dem::SeparationMargins::State> margins;     // rigid bodies only: those it passes over
  std::uint64_t steps = 0;

  // ---- the runner ----
  double initial_box_height = 0;               // m; the impact speed scale, hence the time step, derive from it
  ShearCellTimeSeries series;
  std::vector<Tensor3> stress_kinetic, stress_collisional;  // per sample, Pa
  MicrostructureRecords microstructure;        // the sampler's records (shear_cell_microstructure.h)
  double max_overlap = 0, max_approach_speed = 0;
  std::uint64_t unresolved_contacts = 0;                    // narrow-phase failures so far
  std::optional<dem::NarrowPhaseFailure> first_unresolved;  // and the first one's pose
  double wall_time = 0;                        // s, summed over the sessions so far
  std::vector<SnapshotRecord> snapshots;
  // The contacts of the snapshot being written (settings' snapshot_contacts), indices into
  // `particles`; empty otherwise, and between snapshots.
  std::vector<homogenization::ContactSample> snapshot_contacts;

  bool rigid() const { return !orientation.empty(); }
};

}  // namespace bagnold::app
