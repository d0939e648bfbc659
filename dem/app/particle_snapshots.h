#pragma once
// Particle snapshots for ParaView and h5py:
//   DIR/particles/NNNNNN.h5  one snapshot: position, velocity, angular_velocity, force, torque (N x 3),
//                            radius, diameter, tag, type, mass (N); for spheres moment_of_inertia (N),
//                            for rigid bodies orientation (N x 4, the quaternion w x y z, body -> world),
//                            axis (N x 3, the symmetry axis: the rod axis or the disk normal), length (N)
//                            and principal_moments (3, of scale 1), of several sizes scale (N: diameter
//                            and length are each body's); box_lengths, box_offset; attributes step, strain,
//                            time, shape and provenance; with contacts (Output/Snapshot contacts)
//                            /contacts/{count, tags (N_c x 2), point, normal, force, branch_i, branch_j,
//                            branch (N_c x 3)}, what `bagnold homogenize` reads back.
//   DIR/particles.h5         the index: /snapshot_NNNNNN links to each file's root (h5py follows it),
//                            /step, /strain, /time, provenance.
//   DIR/particles.xmf        XDMF 2 temporal collection of Polyvertex grids on those datasets, which
//                            ParaView opens directly; rods and disks show as oriented glyphs (Glyph
//                            filter: Cylinder, orientation `axis`, scale `length`).
// Each snapshot file is written once and replaced atomically, then the index and the XDMF (both
// small), so a kill -9 leaves every earlier snapshot readable. A snapshot per file is what makes
// that cheap: appending to one big HDF5 file is not crash-safe.
#include <filesystem>
#include <string>

#include "hdf5_file.h"
#include "shear_cell_output.h"
#include "shear_cell_state.h"

namespace bagnold::app {

struct SnapshotShape {
  std::string name = "sphere";    // sphere, spherocylinder or cylinder
  double diameter = 0, length = 0;  // m; non-spherical shapes: cross-section diameter and total length
};

class ParticleSnapshotWriter {
 public:
  // with_contacts: write state.snapshot_contacts too.
  ParticleSnapshotWriter(std::filesystem::path folder, SnapshotShape shape, Provenance provenance,
                         bool with_contacts = false);

  // Writes the last entry of state.snapshots from the state's particles, then the index and the
  // XDMF of every entry (those before were written by this or an earlier session).
  void write(const ShearCellState& state);

 private:
  void write_snapshot_file(const ShearCellState& state, std::size_t index) const;
  void write_contacts(Hdf5File& file, const ShearCellState& state) const;
  void write_index(const ShearCellState& state) const;
  void write_xdmf(const ShearCellState& state) const;

  std::filesystem::path folder_;
  SnapshotShape shape_;
  Provenance provenance_;
  bool with_contacts_;
};

// "particles/000012.h5": the snapshot file of entry `index`, relative to DIR.
std::string snapshot_file_name(std::size_t index);

}  // namespace bagnold::app
