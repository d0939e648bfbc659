#pragma once
// Particle snapshots read back (particle_snapshots.h writes them) as the homogenization library
// takes its samples: the particles (centre-of-mass motion, mass, inertia, axis and extent, as
// engine_particle_samples.h fills them from the engine, bit for bit), the contacts the snapshot
// carries (Output/Snapshot contacts; pairs by tag, mapped to the snapshot's particle order) and
// the Lees-Edwards box. Unreadable or inconsistent files throw std::runtime_error naming the file.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/homogenization/snapshot.h"

namespace bagnold::app {

struct SavedSnapshot {
  std::filesystem::path file;
  std::vector<homogenization::ParticleSample> particles;
  std::vector<double> radius;  // m (spheres: what their volume is summed from)
  std::vector<double> scale;   // rigid bodies of several sizes: each body's factor; empty: one size
  bool has_contacts = false;   // written with Output/Snapshot contacts
  std::vector<homogenization::ContactSample> contacts;
  dem::Vec3 box_lengths;
  double box_offset = 0.0, strain = 0.0, time = 0.0;
  std::uint64_t step = 0;
  std::string shape;       // the root's shape attribute: sphere, spherocylinder, cylinder, ...
  std::string parameters;  // the run's parameter text (provenance)

  // The box as the run had it at this snapshot (shear_rate: the run's).
  dem::LeesEdwardsBox box(double shear_rate) const;
};

SavedSnapshot read_saved_snapshot(const std::filesystem::path& file);

// The snapshot files of a source, in order: a run folder (DIR/particles/*.h5), its index
// DIR/particles.h5, or one snapshot file. Throws std::runtime_error if there is none.
std::vector<std::filesystem::path> saved_snapshot_files(const std::filesystem::path& source);

}  // namespace bagnold::app
