#pragma once
// Writes a shear-cell result as DIR/results.h5, atomically (a temporary file renamed into place, so a
// crash never leaves a half-written results file).
#include <string>

#include "hdf5_file.h"
#include "shear_cell.h"

namespace bagnold::app {

struct Provenance {
  std::string parameters;  // the full parameter text, in prm syntax
  std::string command_line, host, start_time, end_time;
  int threads = 1;
  unsigned long long seed = 0;
};

// The provenance attributes of every file a run writes, on its root group: program, version, git
// hash, parameters, command line, host, start and end times, threads, seed.
void write_provenance(Hdf5File& file, const std::string& program, const Provenance& provenance);

void write_shear_cell_results(const std::string& path, const ShearCellResult& result, const Provenance& provenance);

}  // namespace bagnold::app
