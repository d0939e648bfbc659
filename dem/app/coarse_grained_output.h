#pragma once
// Writes time-averaged coarse-grained fields (homogenization/coarse_grained_average.h) into a run's
// HDF5 file, and the XDMF description that lets ParaView open them (File > Open the .xmf, XDMF
// reader) as a structured grid: a 3DCoRectMesh of the grid's nodes, one node thick along the
// directions averaged over.
//   GROUP/{density, momentum_density, velocity, kinetic_stress, contact_stress, stress} and
//   GROUP/*_stderr (stress_stderr: blocking of the total's series) and GROUP/position, each shaped [n_z, n_y, n_x] or
//   [n_z, n_y, n_x, 3 | 9] (x fastest; tensors as row-major sigma_ij), with unit and definition
//   attributes; the group carries the kernel, its width and cutoff, the grid and the window.
#include <array>
#include <string>

#include "bagnold/homogenization/coarse_grained_average.h"
#include "hdf5_file.h"

namespace bagnold::app {

// [n_z, n_y, n_x]: the XDMF order of the mesh sizes, 1 along the directions averaged over.
std::array<std::size_t, 3> mesh_shape(const homogenization::CoarseGrainingGrid& grid);

void write_coarse_grained_fields(Hdf5File& file, const homogenization::CoarseGrainedAverage& fields,
                                 const homogenization::CoarseGraining& cg, const std::string& group = "/fields");

// An XDMF 3 file describing GROUP's datasets in `hdf5_file_name` (as the XDMF file will find it,
// usually the bare file name).
void write_coarse_grained_xdmf(const std::string& xdmf_path, const std::string& hdf5_file_name,
                               const homogenization::CoarseGrainingGrid& grid, const std::string& group = "/fields");

}  // namespace bagnold::app
