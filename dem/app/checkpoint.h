#pragma once
// DIR/checkpoint.h5: the whole state of a shear-cell run (shear_cell_state.h) with the parameter
// text it belongs to and provenance, so that `bagnold shear-cell ... --resume` continues a killed
// run bitwise as if it had not stopped (at the same thread count).
//
// Layout (h5py-readable; doubles stored as doubles, indices and tags as unsigned integers):
//   /particles/{position, velocity, angular_velocity, force, torque (N x 3), radius, mass, inertia,
//               type, tag (N)}
//   /rigid/{orientation (N x 4, w x y z), angular_momentum (N x 3), principal_moments (3)}   rigid bodies
//   /rigid/scale (N)   rigid bodies of several sizes (RigidBodyStore::scale); absent: one size
//   /box/{lengths (3), offset, strain}
//   /neighbors/{row_begin, neighbor, history, displacement (N x 3), max_displacement2,
//               strain_at_build, height_at_build, pair_range, builds}
//   /run/{steps, initial_box_height, max_overlap, max_approach_speed, wall_time,
//         stress_kinetic, stress_collisional (samples x 9), series/*, snapshots/{step, strain, time},
//         microstructure/*}
//   /run/microstructure/: the sampler's records (MicrostructureRecords), one row per sample:
//         radial_bins; snapshots/{oriented_particles, order_tensor, director, fabrics (x 9, x 3;
//         column-major), harmonics/* (moments as real, imaginary), anisotropies/*, ...};
//         translational_temperature, rotational_temperature, box_height; polar/*, profiles/*;
//         per radial sample radial_sample, contact_g, radial_g (x radial_bins); non-spherical
//         bodies flow_plane_angle/, flow_polar_angle/{lower, upper, density}
//   attributes of /: format_version, parameters and the provenance of results.h5.
// Every dataset carries a Fletcher-32 checksum and the metadata their own, so that a damaged file
// is refused on reading.
#include <filesystem>
#include <string>

#include "shear_cell_output.h"
#include "shear_cell_state.h"

namespace bagnold::app {

inline constexpr const char* checkpoint_file_name = "checkpoint.h5";

// Written to a temporary file beside `path`, forced to disk and renamed over it (durable_file.h).
void write_checkpoint(const std::filesystem::path& path, const ShearCellState& state, const Provenance& provenance);

struct Checkpoint {
  ShearCellState state;
  std::string parameters;  // the parameter text of the run that wrote it
  std::string start_time;  // of that run's first session
};

// Throws std::runtime_error when the file cannot be read or is not a consistent checkpoint.
Checkpoint read_checkpoint(const std::filesystem::path& path);

// A resumed run must have the parameters of the checkpoint's run, except those that only say when
// to write checkpoints and snapshots. Throws cli::ParameterError naming the first that differs.
void check_resume_parameters(const std::string& checkpoint_parameters, const std::string& parameters);

}  // namespace bagnold::app
