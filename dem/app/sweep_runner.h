#pragma once
// Runs the points of a sweep, resumably, and gathers them into the sweep table.
//
// Folder layout: DIR/points/NNNN/ per point, holding point.json (the point's overrides; a rerun with
// a different sweep into the same DIR is refused), log.txt, results.h5 and summary.json (written
// last and atomically: its presence means finished) or failed.json (the error). A rerun skips
// finished points, resumes interrupted ones from their checkpoint.h5 (bitwise as if never
// interrupted; from the start if they had none yet) and, with Sweep/Retry failed, reruns failed ones.
//
// Two ways to run points in parallel, with the same files:
//  - local processes: each point is a child `bagnold shear-cell` process (a crash or a numerical
//    failure of one point cannot take the sweep down), Sweep/Workers at a time;
//  - under mpirun with more than one rank: an MPI task farm; rank 0 hands out points and records
//    results, every other rank runs points in-process. No code change from a laptop to Slurm.
#include <map>
#include <string>
#include <vector>

#include "sweep_definition.h"
#include "sweep_table.h"

namespace bagnold::app {

struct SweepRunOptions {
  std::string output;                          // DIR
  std::string executable;                      // this program, for child processes
  std::map<std::string, std::string> provenance;  // attributes of sweep.h5
};

struct SweepOutcome {
  std::size_t finished = 0, failed = 0, not_run = 0;
  bool is_manager = true;  // false on MPI worker ranks (they write nothing)
};

/// Throws cli::ParameterError if DIR holds points of a different sweep definition.
SweepOutcome run_sweep(const SweepDefinition& sweep, const SweepRunOptions& options);

}  // namespace bagnold::app
