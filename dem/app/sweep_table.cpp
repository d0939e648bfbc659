#include "sweep_table.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>

#include "durable_file.h"
#include "hdf5_file.h"
#include "shear_cell_parameters.h"

namespace bagnold::app {

namespace {

struct Quantity {
  const char* name;
  const char* unit;
  const char* description;
  bool has_stderr;
};

// The summary.json fields of a shear-cell run, in table order.
constexpr Quantity summary_quantities[] = {
    {"shear_rate", "1/s", "imposed shear rate", false},
    {"diameter", "m", "(equivalent) particle diameter", false},
    {"density", "kg/m^3", "particle material density", false},
    {"friction", "1", "particle-particle Coulomb friction coefficient", false},
    {"restitution", "1", "normal restitution coefficient", false},
    {"aspect_ratio", "1", "particle aspect ratio L/d (1 for spheres)", false},
    {"a_eff", "1", "mean projected area normal to the flow over that of the equal-volume sphere", true},
    {"number", "1", "number of particles", false},
    {"pressure", "Pa", "steady mean of tr(sigma)/3", true},
    {"shear_stress", "Pa", "steady mean of -sigma_xy", true},
    {"normalized_pressure", "1", "pressure / (rho d^2 shear_rate^2)", true},
    {"normalized_shear_stress", "1", "shear stress / (rho d^2 shear_rate^2)", true},
    {"friction_coefficient", "1", "shear stress / pressure", true},
    {"inertial_number", "1", "shear_rate d / sqrt(pressure / rho)", true},
    {"normal_stress_yy", "Pa", "steady mean of sigma_yy, the normal stress on the shear plane", true},
    {"friction_coefficient_yy", "1", "shear stress / sigma_yy", true},
    {"inertial_number_yy", "1", "shear_rate d / sqrt(sigma_yy / rho)", true},
    {"solid_fraction", "1", "steady mean solid fraction", true},
    {"granular_temperature", "m^2/s^2", "translational granular temperature", true},
    {"rotational_temperature", "m^2/s^2", "rotational granular temperature, per unit mass", true},
    {"coordination_number", "1", "mean contacts per particle, Z = 2 N_contacts / N", true},
    {"rattler_fraction", "1", "fraction of particles outside the load-bearing contact network", true},
    {"a_c", "1", "second-order anisotropy of the contact normals in the flow-gradient plane", true},
    {"a_n", "1", "second-order anisotropy of the mean normal contact force", true},
    {"a_t", "1", "second-order anisotropy of the mean tangential contact force", true},
    {"a_ln", "1", "second-order anisotropy of the mean normal branch length", true},
    {"a_lt", "1", "second-order anisotropy of the mean tangential branch length", true},
    {"contact_radial_distribution", "1", "g at contact, on [d, 1.05 d) (NaN for non-spherical bodies)", true},
    {"shear_banded", "1", "1 if the mean velocity profile departs from a line (shear band)", false},
    {"order_parameter", "1", "order parameter S of the symmetry axes (NaN for spheres)", true},
    {"director_angle", "rad", "director angle to the flow in the flow-gradient plane (NaN for spheres)", true},
    {"converged", "1", "1 if the target relative error was reached", false},
    {"unresolved_contacts", "1", "contacts of the sampling steps the narrow phase could not resolve (no force)", false},
    {"strain", "1", "accumulated shear strain at the end", false},
    {"steady_from_strain", "1", "strain from which the flow was steady", false},
    {"wall_time", "s", "run time of the point", false},
};

std::optional<double> as_number(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

struct Column {
  std::string name, unit, description;
  std::vector<double> values;
  std::vector<std::string> text;  // CSV form of each value
  std::string levels;             // for text-valued inputs: "a, b, c" (values are indices)
};

std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// RFC 4180 quoting for text values that hold a comma or a quote (e.g. a "1, 1, 1" box aspect).
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char ch : text) quoted += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return quoted + "\"";
}

std::vector<Column> build_columns(const SweepDefinition& sweep, const std::vector<SweepRow>& rows) {
  const std::size_t n = rows.size();
  std::vector<Column> columns;
  Column point{"point", "1", "index of the point; its files are in points/NNNN", {}, {}, {}};
  for (std::size_t p = 0; p < n; ++p) {
    point.values.push_back(double(p));
    point.text.push_back(std::to_string(p));
  }
  columns.push_back(std::move(point));

  // A point that does not set a swept parameter runs at the base file's value.
  cli::ParameterHandler base;
  declare_shear_cell_parameters(base);
  base.parse_file(sweep.base_file);
  for (const std::string& path : sweep.swept) {
    Column c{column_name(path), base.unit(path), "swept parameter " + path + ": " + base.documentation(path), {}, {}, {}};
    if (c.unit.empty()) c.unit = "1";
    std::vector<std::string> raw;
    for (const auto& point : sweep.points) {
      std::string v = base.get(path);
      for (const auto& [p, value] : point)
        if (p == path) v = value;
      raw.push_back(v);
    }
    bool numeric = true;
    for (const std::string& v : raw) numeric = numeric && as_number(v).has_value();
    std::vector<std::string> levels;
    for (const std::string& v : raw) {
      c.text.push_back(v);
      if (numeric) {
        c.values.push_back(*as_number(v));
        continue;
      }
      auto it = std::find(levels.begin(), levels.end(), v);
      if (it == levels.end()) it = levels.insert(levels.end(), v);
      c.values.push_back(double(it - levels.begin()));
    }
    for (std::size_t k = 0; k < levels.size(); ++k) c.levels += (k ? ", " : "") + levels[k];
    columns.push_back(std::move(c));
  }

  Column status{"status", "1", "0 finished, 1 failed, 2 not run", {}, {}, {}};
  for (const SweepRow& r : rows) {
    status.values.push_back(double(static_cast<int>(r.status)));
    status.text.push_back(std::to_string(static_cast<int>(r.status)));
  }
  columns.push_back(std::move(status));

  const auto add = [&](const std::string& name, const std::string& unit, const std::string& description) {
    Column c{name, unit, description, {}, {}, {}};
    for (const SweepRow& r : rows) {
      const auto it = r.values.find(name);
      c.values.push_back(it == r.values.end() ? std::numeric_limits<double>::quiet_NaN() : it->second);
      c.text.push_back(csv_number(c.values.back()));
    }
    columns.push_back(std::move(c));
  };
  for (const Quantity& q : summary_quantities) {
    add(q.name, q.unit, q.description);
    if (q.has_stderr) add(std::string(q.name) + "_stderr", q.unit, std::string("standard error of ") + q.name);
  }
  return columns;
}

}  // namespace

std::string column_name(const std::string& parameter_path) {
  std::string name;
  for (const char ch : parameter_path) {
    if (ch == '/') name += '.';
    else if (ch == ' ') name += '_';
    else name += static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  }
  return name;
}

void write_sweep_table(const std::string& folder, const SweepDefinition& sweep, const std::vector<SweepRow>& rows,
                       const std::map<std::string, std::string>& attributes) {
  const std::vector<Column> columns = build_columns(sweep, rows);
  const std::filesystem::path dir(folder);

  write_hdf5_durably(dir / "sweep.h5", [&](Hdf5File& f) {
    for (const Column& c : columns) {
      const std::string path = "/points/" + c.name;
      f.write(path, c.values, c.unit);
      f.attribute(path, "description", c.description);
      if (!c.levels.empty()) f.attribute(path, "levels", c.levels);
    }
    std::string errors;
    for (std::size_t p = 0; p < rows.size(); ++p)
      if (rows[p].status == PointStatus::failed) errors += "point " + std::to_string(p) + ": " + rows[p].error + "\n";
    f.attribute("/points", "errors", errors);
    for (const auto& [key, value] : attributes) f.attribute("/", key, value);
  });

  std::ostringstream out;
  {
    out << "# bagnold sweep table; units:";
    for (const Column& c : columns) out << ' ' << c.name << '[' << c.unit << ']';
    out << '\n';
    for (std::size_t k = 0; k < columns.size(); ++k) out << (k ? "," : "") << columns[k].name;
    out << '\n';
    for (std::size_t p = 0; p < rows.size(); ++p) {
      for (std::size_t k = 0; k < columns.size(); ++k) out << (k ? "," : "") << csv_field(columns[k].text[p]);
      out << '\n';
    }
  }
  write_text_durably(dir / "sweep.csv", out.str());
}

}  // namespace bagnold::app
