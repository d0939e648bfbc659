#pragma once
// Reads the sweep table that `bagnold sweep` writes, into the plain DataTable the fitting library
// takes: DIR/sweep.h5 (group /points, one 1-D float64 dataset per column with string attributes
// `unit` and `description`; file attributes code_version, git_hash, sweep_parameters on "/") or
// DIR/sweep.csv (header line of column names, '#' comment lines). Read through the HDF5 C API.
#include <filesystem>
#include <string>

#include "bagnold/fitting/data_table.h"

namespace bagnold::app {

/// By extension: .h5/.hdf5 as HDF5, anything else as CSV. Throws fitting::FitInputError naming
/// the file and what is wrong (missing group, a column of the wrong type or length).
fitting::DataTable read_sweep_table(const std::filesystem::path& path);
fitting::DataTable read_sweep_hdf5(const std::filesystem::path& path);

}  // namespace bagnold::app
