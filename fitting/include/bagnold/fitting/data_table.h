/**
 * @file
 * @brief A column table of doubles (the sweep table's /points group, or sweep.csv), row filters
 *        ("friction = 0.5; aspect_ratio >= 2") and the CSV reader/writer.
 *
 * The fitting library takes this plain struct; the command layer fills it from sweep.h5 (HDF5) or
 * sweep.csv. Column names are the sweep's sanitized names (`shear_cell.solid_fraction`,
 * `friction_coefficient`, `friction_coefficient_stderr`, ...).
 */
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace bagnold::fitting {

/// Bad input data: a missing column, a malformed file or filter, too few or degenerate points.
class FitInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DataTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;    // columns[k] belongs to names[k]; all of length rows()
  std::map<std::string, std::string> units;    // optional, by column name
  std::map<std::string, std::string> attributes;  // file-level metadata (code_version, git_hash, ...)
  /// Columns of the file that are not numbers (an error message column): name -> why, which
  /// column() reports when such a column is asked for.
  std::map<std::string, std::string> non_numeric;

  std::size_t rows() const { return columns.empty() ? 0 : columns.front().size(); }
  bool has(const std::string& name) const;
  /// The column; throws FitInputError naming the column and listing those present.
  const std::vector<double>& column(const std::string& name) const;
  /// Appends a column (throws std::invalid_argument on a duplicate name or wrong length).
  void add(const std::string& name, std::vector<double> values, const std::string& unit = "");
};

/// One condition of a row filter: `column op value` with op one of = == != < <= > >=.
/// Equality is relative to 1e-9 (values written as text round-trip).
struct RowCondition {
  std::string column;
  std::string op;
  double value = 0.0;
  bool accepts(double x) const;
};

/// Parses "friction = 0.5; aspect_ratio >= 2" (';' or ',' between conditions; empty = no filter).
std::vector<RowCondition> parse_filter(const std::string& text);

/// Reads a CSV table: one header line of names, then one line per row; lines starting with '#'
/// and blank lines are skipped; "nan", "inf" and empty fields (NaN) are accepted, fields may be
/// double-quoted (RFC 4180). A column holding text goes to non_numeric. Throws FitInputError with
/// the file and line on malformed input (wrong number of fields, duplicate names).
DataTable read_csv_table(const std::filesystem::path& path);
void write_csv_table(const DataTable& table, const std::filesystem::path& path);

}  // namespace bagnold::fitting
