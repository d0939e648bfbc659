#pragma once
// The sweep's results as one table, one row per point: DIR/sweep.h5 (group /points, one float64
// column per quantity with `unit` and `description` attributes) and DIR/sweep.csv (same columns).
//
// Columns: `point`; every swept parameter under its sanitized path ("Shear cell/Solid fraction" ->
// `shear_cell.solid_fraction`; text values such as a contact model are stored as the index into
// the column's `levels` attribute in HDF5 and as text in CSV); `status` (0 finished, 1 failed,
// 2 not run); then each shear-cell summary quantity, steady-state means with `_stderr` companions
// (NaN where a point has no result).
#include <map>
#include <string>
#include <vector>

#include "sweep_definition.h"

namespace bagnold::app {

enum class PointStatus { finished = 0, failed = 1, not_run = 2 };

struct SweepRow {
  PointStatus status = PointStatus::not_run;
  std::map<std::string, double> values;  // summary quantities by column name
  std::string error;                     // why a failed point failed
};

/// "Shear cell/Solid fraction" -> "shear_cell.solid_fraction".
std::string column_name(const std::string& parameter_path);

/// Writes both files atomically; `attributes` become attributes of "/" (provenance).
void write_sweep_table(const std::string& folder, const SweepDefinition& sweep, const std::vector<SweepRow>& rows,
                       const std::map<std::string, std::string>& attributes);

}  // namespace bagnold::app
