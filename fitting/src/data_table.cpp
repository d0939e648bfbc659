#include "bagnold/fitting/data_table.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace bagnold::fitting {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(trim(item));
  if (!s.empty() && s.back() == sep) out.push_back("");
  return out;
}

// One CSV line into fields: commas separate, a field in double quotes may hold commas and "" for a
// quote (RFC 4180), as an error message column would.
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') { fields.back() += '"'; ++i; }
      else if (c == '"') quoted = false;
      else fields.back() += c;
    } else if (c == '"') quoted = true;
    else if (c == ',') fields.emplace_back();
    else fields.back() += c;
  }
  for (auto& f : fields) f = trim(f);
  return fields;
}

bool parse_double(const std::string& text, double& x) {
  const std::string t = trim(text);
  if (t.empty()) return false;
  std::string lower = t;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (lower == "nan") { x = std::numeric_limits<double>::quiet_NaN(); return true; }
  if (lower == "inf" || lower == "+inf") { x = std::numeric_limits<double>::infinity(); return true; }
  if (lower == "-inf") { x = -std::numeric_limits<double>::infinity(); return true; }
  char* end = nullptr;
  x = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size();
}

}  // namespace

bool DataTable::has(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<double>& DataTable::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end() && non_numeric.count(name)) throw FitInputError(non_numeric.at(name));
  if (it == names.end()) {
    std::string present;
    for (const auto& n : names) present += (present.empty() ? "" : ", ") + n;
    throw FitInputError("the sweep table has no column '" + name + "' (columns: " + present + ")");
  }
  return columns[static_cast<std::size_t>(it - names.begin())];
}

void DataTable::add(const std::string& name, std::vector<double> values, const std::string& unit) {
  if (has(name)) throw std::invalid_argument("duplicate column " + name);
  if (!columns.empty() && values.size() != rows())
    throw std::invalid_argument("column " + name + " has " + std::to_string(values.size()) + " rows, table has " +
                                std::to_string(rows()));
  names.push_back(name);
  columns.push_back(std::move(values));
  if (!unit.empty()) units[name] = unit;
}

bool RowCondition::accepts(double x) const {
  const double tolerance = 1e-9 * std::max(std::abs(value), std::abs(x)) + 1e-300;
  const bool equal = std::abs(x - value) <= tolerance;
  if (op == "=" || op == "==") return equal;
  if (op == "!=") return !equal;
  if (op == "<") return x < value && !equal;
  if (op == "<=") return x <= value || equal;
  if (op == ">") return x > value && !equal;
  if (op == ">=") return x >= value || equal;
  return false;
}

std::vector<RowCondition> parse_filter(const std::string& text) {
  std::vector<RowCondition> conditions;
  std::string normalized = text;
  std::replace(normalized.begin(), normalized.end(), ',', ';');
  for (const std::string& part : split(normalized, ';')) {
    if (part.empty()) continue;
    const auto at = part.find_first_of("=!<>");
    if (at == std::string::npos || at == 0)
      throw FitInputError("filter condition \"" + part + "\" is not of the form 'column = value' (operators = != < <= > >=)");
    std::size_t end = at + 1;
    if (end < part.size() && part[end] == '=') ++end;
    RowCondition c;
    c.column = trim(part.substr(0, at));
    c.op = part.substr(at, end - at);
    if (c.op == "!") throw FitInputError("filter condition \"" + part + "\": '!' must be '!='");
    if (!parse_double(part.substr(end), c.value) || !std::isfinite(c.value))
      throw FitInputError("filter condition \"" + part + "\": \"" + trim(part.substr(end)) + "\" is not a finite number");
    conditions.push_back(c);
  }
  return conditions;
}

DataTable read_csv_table(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw FitInputError(path.string() + ": cannot open the sweep table");
  DataTable table;
  std::vector<std::vector<double>> columns;
  std::vector<std::string> text_reason;  // why a column is not numeric; empty while it is
  std::string line;
  int line_number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto fields = split_csv(t);
    if (!header) {
      for (const auto& f : fields) {
        if (f.empty()) throw FitInputError(path.string() + " line " + std::to_string(line_number) + ": empty column name");
        if (std::find(table.names.begin(), table.names.end(), f) != table.names.end())
          throw FitInputError(path.string() + " line " + std::to_string(line_number) + ": duplicate column '" + f + "'");
        table.names.push_back(f);
      }
      columns.resize(fields.size());
      text_reason.resize(fields.size());
      header = true;
      continue;
    }
    if (fields.size() != table.names.size())
      throw FitInputError(path.string() + " line " + std::to_string(line_number) + ": " +
                          std::to_string(fields.size()) + " fields, the header has " +
                          std::to_string(table.names.size()));
    for (std::size_t k = 0; k < fields.size(); ++k) {
      double x = std::numeric_limits<double>::quiet_NaN();
      // A text column (an error message, say) is kept out of the numeric table; asking for it
      // later names the first value that is not a number.
      if (!parse_double(fields[k], x) && text_reason[k].empty() && !fields[k].empty())
        text_reason[k] = path.string() + " line " + std::to_string(line_number) + ": column '" + table.names[k] +
                         "' holds \"" + fields[k] + "\", not a number";
      columns[k].push_back(x);
    }
  }
  if (!header) throw FitInputError(path.string() + ": no header line (the file is empty)");
  DataTable numeric;
  for (std::size_t k = 0; k < table.names.size(); ++k) {
    if (text_reason[k].empty()) numeric.add(table.names[k], std::move(columns[k]));
    else numeric.non_numeric[table.names[k]] = text_reason[k];
  }
  return numeric;
}

void write_csv_table(const DataTable& table, const std::filesystem::path& path) {
  std::ofstream out(path);
  for (std::size_t k = 0; k < table.names.size(); ++k) out << (k ? "," : "") << table.names[k];
  out << '\n' << std::setprecision(17);
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t k = 0; k < table.columns.size(); ++k) out << (k ? "," : "") << table.columns[k][r];
    out << '\n';
  }
  if (!out.flush()) throw std::runtime_error(path.string() + ": write failed");
}

}  // namespace bagnold::fitting
