#include "fit_command.h"


#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <gsl/gsl_cdf.h>

#include "bagnold/cli/command_line.h"
#include "bagnold/fitting/closure_file.h"
#include "bagnold/fitting/fit.h"
#include "bagnold/version.h"
#include "fit_plot_script.h"
#include "sha256.h"
#include "sweep_table_reader.h"

namespace bagnold::app {

namespace fs = std::filesystem;
using cli::Pattern;
namespace bf = bagnold::fitting;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
using enum cli::ExitCode;

const char* fit_usage =
    "usage: bagnold fit FILE.prm [--set \"Fit/Key=value\"]... [--output DIR]\n"
    "  fits a closure law to a sweep table; writes DIR/closure.json, DIR/fit-report.txt and the plot\n"
    "  DIR/fit-report.{png,pdf} (DIR defaults to the parameter file's name without .prm).\n"
    "  bagnold params fit lists every parameter.\n";

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(text);
  while (std::getline(in, item, ',')) {
    const auto b = item.find_first_not_of(" \t");
    if (b == std::string::npos) continue;
    out.push_back(item.substr(b, item.find_last_not_of(" \t") - b + 1));
  }
  return out;
}

std::string fmt(double x, int precision = 6) {
  std::ostringstream s;
  s << std::setprecision(precision) << x;
  return s.str();
}

// The first Python with matplotlib: the system one (Debian python3-matplotlib) before whatever
// python3 comes first on PATH (a virtual environment or pyenv may lack it). Empty if none.
std::string python_with_matplotlib() {
  for (const std::string python : {"/usr/bin/python3", "python3"})
    if (std::system((python + " -c 'import matplotlib' > /dev/null 2>&1").c_str()) == 0) return python;
  return "";
}

// Columns whose range the fitted data covered (closure.json "validity").
const std::vector<std::string> validity_columns = {
    "solid_fraction", "inertial_number",      "inertial_number_yy",     "aspect_ratio", "a_eff",
    "friction",       "restitution",          "friction_coefficient",   "friction_coefficient_yy"};

struct Curve {
  int group;
  std::vector<double> x, value, stderr_;
};

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// An output folder that cannot be created or written to fails now, before the fit, and without
// creating it (a rejected fit leaves nothing behind). Throws OutputError naming the folder.
void check_output_folder(const fs::path& dir) {
  std::error_code ec;
  fs::path existing = fs::absolute(dir, ec);
  while (!fs::exists(existing, ec) && existing.has_relative_path()) existing = existing.parent_path();
  if (!fs::is_directory(existing, ec))
    throw OutputError("cannot create output folder \"" + dir.string() + "\": " + existing.string() + " is not a folder");
  if (access(existing.c_str(), W_OK | X_OK) != 0)
    throw OutputError("cannot write to output folder \"" + dir.string() + "\": " + existing.string() + ": " +
                      std::strerror(errno));
}

struct FitSetup {
  const cli::ParameterHandler& prm;
  const bf::DataTable& table;
  fs::path sweep;
  const bf::Law& law;
  bf::LawSpec spec;
  bf::FitOptions options;
  std::string command_line;
  std::string start_time;
};

// Fits the rows the selection picks and writes closure.json, the report, the plot inputs and the
// plot script into dir (created only now, so a rejected fit leaves nothing). Throws FitInputError,
// FitError or OutputError.
bf::FitResult fit_and_write(const FitSetup& s, const bf::SelectionOptions& selection, const std::string& filter_text,
                            const fs::path& dir) {
  const bf::Law& law = s.law;
  const auto names = law.parameter_names();
  const bf::Selection sel = bf::select_points(s.table, law, selection);
  std::cerr << "bagnold fit: " << s.spec.law << " on " << sel.data.size() << " of " << s.table.rows() << " rows of "
            << s.sweep.string() << "\n";
  const bf::FitResult r = bf::fit(law, sel.data, s.options);
  const bf::FitData& data = sel.data;

  // ---- closure.json ----
  bf::Closure c;
  c.law = law.name();
  c.parameter_order = names;
  for (std::size_t k = 0; k < names.size(); ++k) {
    bf::FittedParameter p{r.values[k], r.standard_errors[k]};
    if (!r.bootstrap_standard_errors.empty()) p.bootstrap_standard_error = r.bootstrap_standard_errors[k];
    c.parameters[names[k]] = p;
  }
  c.covariance = r.covariance;
  c.chi2_reduced = r.chi2_reduced;
  c.aic = r.aic;
  c.bic = r.bic;
  c.points = static_cast<int>(r.points);
  c.options = law.options();
  if (!filter_text.empty()) c.options["filter"] = filter_text;
  std::vector<std::string> warnings;
  for (const std::string& col : validity_columns) {
    if (!s.table.has(col)) continue;
    const auto& v = s.table.column(col);
    bf::ValidityRange range{inf, -inf};
    for (std::size_t row : data.rows) {
      range.min = std::min(range.min, v[row]);
      range.max = std::max(range.max, v[row]);
    }
    if (std::isfinite(range.min) && std::isfinite(range.max)) c.validity[col] = range;
  }
  for (const std::string col : {"diameter", "density"}) {
    if (!s.table.has(col)) continue;
    const auto& v = s.table.column(col);
    const double first = v[data.rows.front()];
    bool uniform = true;
    for (std::size_t row : data.rows) uniform = uniform && std::abs(v[row] - first) <= 1e-9 * std::abs(first);
    c.constants[col] = first;
    if (!uniform)
      warnings.push_back("the fitted rows have more than one " + std::string(col) +
                         "; closure.json records the first (" + fmt(first) + ")");
  }
  if (c.options.count("form") && c.options.at("form") == "chialvo-sun-sundaresan" && s.table.has("shear_rate")) {
    const auto& v = s.table.column("shear_rate");
    const auto [lo, hi] = std::minmax_element(data.rows.begin(), data.rows.end(),
                                              [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    if (v[*hi] > v[*lo] * (1 + 1e-9))
      warnings.push_back("the fitted points span shear rates " + fmt(v[*lo]) + " to " + fmt(v[*hi]) +
                         " 1/s: the intermediate branch a_int of the blend is a constant only at one shear rate");
  }
  c.provenance["sweep_file"] = fs::absolute(s.sweep).lexically_normal().string();
  c.provenance["sweep_sha256"] = sha256_file(s.sweep);
  c.provenance["code_version"] = bagnold::version;
  c.provenance["git_hash"] = bagnold::git_hash;
  if (s.table.attributes.count("code_version")) c.provenance["sweep_code_version"] = s.table.attributes.at("code_version");
  if (s.table.attributes.count("git_hash")) c.provenance["sweep_git_hash"] = s.table.attributes.at("git_hash");
  c.provenance["command_line"] = s.command_line;
  c.provenance["created"] = cli::now_iso();
  c.provenance["start_time"] = s.start_time;
  c.provenance["end_time"] = c.provenance["created"];
  c.provenance["host"] = cli::hostname();
  c.provenance["seed"] = std::to_string(s.options.seed);
  c.provenance["threads"] = "1";
  c.provenance["fit_parameters"] = s.prm.print_parameters();

  // ---- write (the folder is created only now: a rejected or failed fit leaves nothing) ----
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw OutputError("cannot create output folder \"" + dir.string() + "\"" + (ec ? ": " + ec.message() : ""));
  bf::write_closure(c, dir / "closure.json");

  // Points and curves for the plot: one curve per distinct combination of the other inputs.
  std::map<std::vector<double>, int> group_of;
  std::vector<int> point_group;
  for (const auto& x : data.inputs) {
    const std::vector<double> others(x.begin() + (x.empty() ? 0 : 1), x.end());
    const auto [it, inserted] = group_of.emplace(others, static_cast<int>(group_of.size()));
    point_group.push_back(it->second);
  }
  const std::string abscissa = data.input_names.empty() ? "point" : data.input_names[0];
  double x_min = inf, x_max = -inf;
  for (std::size_t i = 0; i < data.size(); ++i) {
    const double x = data.inputs[i].empty() ? double(i) : data.inputs[i][0];
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
  }
  const bool log_x = x_min > 0 && x_max / x_min > 20;
  {
    std::ofstream out(dir / "fit-data.csv");
    out << "# response: " << law.response() << "\n# abscissa: " << abscissa << "\n# log_x: " << (log_x ? 1 : 0)
        << "\n";
    for (const auto& [others, g] : group_of) {
      std::string label;
      for (std::size_t k = 1; k < data.input_names.size(); ++k)
        label += (label.empty() ? "" : ", ") + data.input_names[k] + " = " + fmt(others[k - 1], 4);
      out << "# group " << g << ": " << label << "\n";
    }
    out << "x,y,stderr,prediction,group,row\n" << std::setprecision(12);
    for (std::size_t i = 0; i < data.size(); ++i)
      out << (data.inputs[i].empty() ? double(i) : data.inputs[i][0]) << ',' << data.y[i] << ','
          << (r.effective_sigma.empty() ? data.sigma[i] : r.effective_sigma[i])
          << ',' << law.predict(r.values.data(), data.inputs[i]) << ',' << point_group[i] << ',' << data.rows[i]
          << '\n';
  }
  {
    std::ofstream out(dir / "fit-curves.csv");
    out << "group,x,value,stderr\n" << std::setprecision(12);
    for (const auto& [others, g] : group_of) {
      double lo = inf, hi = -inf;
      for (std::size_t i = 0; i < data.size(); ++i)
        if (point_group[i] == g && !data.inputs[i].empty()) {
          lo = std::min(lo, data.inputs[i][0]);
          hi = std::max(hi, data.inputs[i][0]);
        }
      if (!(lo <= hi)) continue;
      for (int j = 0; j <= 100; ++j) {
        const double t = j / 100.0;
        const double x = log_x ? lo * std::pow(hi / lo, t) : lo + (hi - lo) * t;
        std::vector<double> in{x};
        in.insert(in.end(), others.begin(), others.end());
        const bf::Prediction p = bf::predict(law, r, in);
        if (std::isfinite(p.value)) out << g << ',' << x << ',' << p.value << ',' << p.standard_error << '\n';
      }
    }
  }

  // ---- report ----
  std::ostringstream rep;
  rep << "bagnold fit report (" << bagnold::version << ", " << bagnold::git_hash << ", " << cli::now_iso() << ")\n\n";
  rep << "law          " << law.name() << ": " << law.formula() << "\n";
  rep << "sweep        " << c.provenance["sweep_file"] << "\n             sha256 " << c.provenance["sweep_sha256"]
      << "\n";
  rep << "points       " << data.size() << " fitted of " << s.table.rows() << " rows (" << sel.failed << " failed, "
      << sel.unconverged << " unconverged, " << sel.filtered << " filtered out, " << sel.non_finite
      << " non-finite skipped)\n";
  rep << "weights      " << (selection.weighted ? "1/stderr^2 of " + law.response() + "_stderr" : "none")
      << ", robust loss " << s.options.robust_loss
      << (s.options.robust_loss != "none" ? " (scale " + fmt(s.options.robust_scale) + (selection.weighted ? " stderr)" : " in units of the response)") : "") << "\n";
  if (!r.effective_sigma.empty())
    rep << "abscissa     " << data.input_names[0] << "_stderr propagated (effective variance)\n";
  rep << "covariance   " << (s.options.scale_covariance ? "scaled by chi2_reduced" : "absolute (stderr taken as exact)")
      << "\n\n";
  rep << std::left << std::setw(12) << "parameter" << std::right << std::setw(14) << "value" << std::setw(12)
      << "stderr" << std::setw(28) << "95% interval" << std::setw(14) << "bootstrap se" << "\n";
  for (std::size_t k = 0; k < names.size(); ++k) {
    const double v = r.values[k], s = r.standard_errors[k];
    std::ostringstream ci;
    ci << "[" << fmt(v - 1.959964 * s, 5) << ", " << fmt(v + 1.959964 * s, 5) << "]";
    rep << std::left << std::setw(12) << names[k] << std::right << std::setw(14) << fmt(v) << std::setw(12)
        << fmt(s, 3) << std::setw(28) << ci.str() << std::setw(14)
        << (r.bootstrap_standard_errors.empty() ? std::string("-") : fmt(r.bootstrap_standard_errors[k], 3))
        << (r.at_bound[k] ? "   AT BOUND: its stderr is not reliable" : "") << "\n";
    if (r.at_bound[k]) warnings.push_back("parameter " + names[k] + " ended on its bound");
    if (!r.bootstrap_standard_errors.empty() && s > 0) {
      const double ratio = r.bootstrap_standard_errors[k] / s;
      if (ratio > 2 || ratio < 0.5)
        warnings.push_back("bootstrap and covariance standard errors of " + names[k] + " differ by a factor " +
                           fmt(ratio, 3) + " (the law is far from linear in it, or the stderr are off)");
    }
  }
  rep << "\ncorrelation\n";
  for (std::size_t a = 0; a < names.size(); ++a) {
    rep << "  " << std::left << std::setw(10) << names[a] << std::right;
    for (std::size_t b = 0; b < names.size(); ++b) rep << std::setw(9) << std::fixed << std::setprecision(3) << r.correlation[a][b];
    rep << std::defaultfloat << "\n";
  }
  rep << "\nchi2 " << fmt(r.chi2) << " on " << r.dof << " degrees of freedom: chi2_reduced " << fmt(r.chi2_reduced, 4)
      << "\nAIC  " << fmt(r.aic) << "   BIC " << fmt(r.bic) << "   (" << (s.options.scale_covariance ? "n ln(chi2/n)" : "chi2") << " + 2k, + k ln n: compare laws on the same points)\n";
  if (selection.weighted && !s.options.scale_covariance && r.dof > 0)
    rep << "goodness     P(chi2 >= " << fmt(r.chi2, 4) << " | " << r.dof << " dof) = "
        << fmt(gsl_cdf_chisq_Q(r.chi2, r.dof), 3) << " (small: the law or the standard errors are off)\n";
  for (std::size_t a = 0; a < names.size(); ++a)
    for (std::size_t b = a + 1; b < names.size(); ++b)
      if (std::abs(r.correlation[a][b]) > 0.99)
        warnings.push_back("parameters " + names[a] + " and " + names[b] + " are correlated at " +
                           fmt(r.correlation[a][b], 4) + ": the data constrain mainly a combination of them");
  if (r.bootstrap_samples > 0)
    rep << "bootstrap    " << r.bootstrap_successes << " of " << r.bootstrap_samples << " resampled refits converged\n";
  rep << "solver       " << r.solver_report << "\n";
  if (r.dof > 0 && selection.weighted && (r.chi2_reduced > 1 + 3 * std::sqrt(2.0 / r.dof) || r.chi2_reduced > 3))
    warnings.push_back("chi2_reduced = " + fmt(r.chi2_reduced, 3) +
                       ": the law does not describe the data within their standard errors");
  if (s.spec.law == "aeff-dilute") {
    const std::size_t k = 1;  // n
    const double z = (r.values[k] - 2.0) / r.standard_errors[k];
    rep << "\ntest n = 2   n = " << fmt(r.values[k], 5) << " +- " << fmt(r.standard_errors[k], 3) << ": z = "
        << fmt(z, 3) << ", two-sided p = " << fmt(std::erfc(std::abs(z) / std::sqrt(2.0)), 3)
        << (std::abs(z) < 1.959964 ? "  (consistent with the A_eff^-2 scaling at 95%)"
                                   : "  (the A_eff^-2 scaling is rejected at 95%)")
        << "\n";
    if (c.validity.count("solid_fraction") && c.validity["solid_fraction"].max > 0.1)
      warnings.push_back("the fitted points reach solid fraction " + fmt(c.validity["solid_fraction"].max, 3) +
                         ", beyond the dilute range nu <= 0.1 of the A_eff scaling argument");
  }
  rep << "\nvalidity (range of the fitted points)\n";
  for (const auto& [name, v] : c.validity) rep << "  " << std::left << std::setw(22) << name << "[" << fmt(v.min) << ", " << fmt(v.max) << "]\n";
  for (const auto& [name, v] : c.constants) rep << "  constant " << std::left << std::setw(13) << name << fmt(v) << "\n";
  if (!warnings.empty()) {
    rep << "\nwarnings\n";
    for (const auto& w : warnings) rep << "  - " << w << "\n";
  }
  {
    std::ofstream out(dir / "fit-report.txt");
    out << rep.str();
    std::ofstream script(dir / "plot_fit.py");
    script << fit_plot_script;
    if (!out.flush() || !script.flush()) throw OutputError("cannot write the report into \"" + dir.string() + "\"");
  }
  std::cout << rep.str();
  for (const auto& w : warnings) std::cerr << "bagnold fit: warning: " << w << "\n";

  std::cout << "\nclosure      " << (dir / "closure.json").string() << "\nreport       "
            << (dir / "fit-report.txt").string() << "\n";
  if (s.prm.get_bool("Fit/Plot")) {
    if (const std::string python = python_with_matplotlib(); !python.empty()) {
      const std::string cmd = python + " \"" + (dir / "plot_fit.py").string() + "\" \"" + dir.string() + "\"";
      if (std::system(cmd.c_str()) == 0)
        std::cout << "plot         " << (dir / "fit-report.png").string() << ", .pdf\n";
      else
        std::cerr << "bagnold fit: the plot script failed; rerun: " << cmd << "\n";
    } else {
      std::cout << "plot         not drawn: python3 with matplotlib not found; run python3 "
                << (dir / "plot_fit.py").string() << " " << dir.string() << " where it is\n";
    }
  }
  return r;
}

// One fit per distinct combination of the group columns among the selected rows (per aspect ratio
// and friction, say), each into DIR/<column>=<value>[,...]/, plus DIR/groups.csv: one row per group
// in the sweep-table format (status, the group columns, every parameter with its _stderr,
// chi2_reduced, points), so that a second `bagnold fit` can fit a parameter as a function of the
// group columns, e.g. nu_c(aspect_ratio) with an expression law. A group whose fit fails is
// reported and recorded with status 1; the exit code is then that of the worst failure.
int fit_groups(const FitSetup& s, const bf::SelectionOptions& selection, const std::vector<std::string>& columns,
               const fs::path& dir) {
  std::vector<const std::vector<double>*> values;
  for (const auto& c : columns) values.push_back(&s.table.column(c));
  // Rows whose group columns are equal in the filter's sense (to 1e-9 relative: a measured mean
  // that is constant by construction still varies in its last digits) form one group.
  std::set<std::vector<double>> groups;
  for (std::size_t row : bf::select_points(s.table, s.law, selection).data.rows) {
    std::vector<double> key;
    for (const auto* v : values) key.push_back((*v)[row]);
    const bool known = std::any_of(groups.begin(), groups.end(), [&](const std::vector<double>& g) {
      for (std::size_t k = 0; k < key.size(); ++k)
        if (!bf::RowCondition{columns[k], "=", g[k]}.accepts(key[k])) return false;
      return true;
    });
    if (!known) groups.insert(key);
  }
  if (groups.empty()) throw bf::FitInputError("no rows to group: the filter and the skipped rows leave none");
  const std::string base_filter = s.prm.get("Fit/Filter");
  const auto names = s.law.parameter_names();
  bf::DataTable summary;
  std::map<std::string, std::vector<double>> out;
  int worst = ok;
  std::ostringstream table_text;
  table_text << std::left << std::setw(36) << "group" << std::right;
  for (const auto& n : names) table_text << std::setw(24) << n;
  table_text << std::setw(12) << "chi2_red" << std::setw(8) << "points" << "\n";
  for (const auto& key : groups) {
    bf::SelectionOptions group_selection = selection;
    std::string label, filter = base_filter;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      group_selection.filter.push_back({columns[k], "=", key[k]});
      label += (k ? "," : "") + columns[k] + "=" + fmt(key[k]);
      filter += (filter.empty() ? "" : "; ") + columns[k] + " = " + fmt(key[k], 15);
    }
    std::cout << "\n==== group " << label << " ====\n";
    out["status"].push_back(0);
    for (std::size_t k = 0; k < columns.size(); ++k) out[columns[k]].push_back(key[k]);
    table_text << std::left << std::setw(36) << label << std::right;
    try {
      const bf::FitResult r = fit_and_write(s, group_selection, filter, dir / label);
      for (std::size_t j = 0; j < names.size(); ++j) {
        out[names[j]].push_back(r.values[j]);
        out[names[j] + "_stderr"].push_back(r.standard_errors[j]);
        table_text << std::setw(24) << (fmt(r.values[j], 5) + " +- " + fmt(r.standard_errors[j], 2));
      }
      out["chi2_reduced"].push_back(r.chi2_reduced);
      out["points"].push_back(static_cast<double>(r.points));
      table_text << std::setw(12) << fmt(r.chi2_reduced, 4) << std::setw(8) << r.points << "\n";
    } catch (const std::exception& e) {
      const bool numerical = dynamic_cast<const bf::FitError*>(&e) != nullptr;
      if (!numerical && !dynamic_cast<const bf::FitInputError*>(&e)) throw;
      std::cerr << "bagnold fit: group " << label << ": " << (numerical ? "numerical failure: " : "") << e.what() << "\n";
      worst = std::max(worst, static_cast<int>(numerical ? numerical_failure : bad_input));
      out["status"].back() = 1;
      for (const auto& n : names) {
        out[n].push_back(std::numeric_limits<double>::quiet_NaN());
        out[n + "_stderr"].push_back(std::numeric_limits<double>::quiet_NaN());
      }
      out["chi2_reduced"].push_back(std::numeric_limits<double>::quiet_NaN());
      out["points"].push_back(0);
      table_text << "  failed: " << e.what() << "\n";
    }
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw OutputError("cannot create output folder \"" + dir.string() + "\"");
  summary.add("status", out["status"]);
  for (const auto& c : columns) summary.add(c, out[c]);
  for (const auto& n : names) {
    summary.add(n, out[n]);
    summary.add(n + "_stderr", out[n + "_stderr"]);
  }
  summary.add("chi2_reduced", out["chi2_reduced"]);
  summary.add("points", out["points"]);
  bf::write_csv_table(summary, dir / "groups.csv");
  std::ofstream(dir / "fit-groups.txt") << s.law.name() << " per group of " << s.prm.get("Fit/Group by") << "\n\n"
                                        << table_text.str();
  std::cout << "\n==== " << groups.size() << " groups ====\n" << table_text.str() << "\ngroups       "
            << (dir / "groups.csv").string() << " (a sweep table: fit a parameter against the group columns)\n";
  return worst;
}
}  // namespace

void declare_fit_parameters(cli::ParameterHandler& prm) {
  prm.enter_subsection("Fit");
  prm.declare_entry("Sweep file", "sweep/sweep.h5", Pattern::anything(),
                    "The sweep table to fit: DIR/sweep.h5 (HDF5, group /points) or DIR/sweep.csv, as written by "
                    "bagnold sweep, or the folder DIR (its sweep.h5, else sweep.csv). A relative path is taken "
                    "from the current folder, else from the parameter file's folder.");
  prm.declare_entry("Law", "mu-of-I",
                    Pattern::selection({"aeff-dilute", "stress-solid-fraction", "mu-of-I", "phi-of-I", "expression"}),
                    "Closure form. aeff-dilute: sigma* = sigma*_sphere(nu, e) c A_eff^(-n) (fits c, n); "
                    "stress-solid-fraction: see Form; mu-of-I: friction_coefficient = mu_s + (mu_2 - mu_s)/(1 + "
                    "I_0/I); phi-of-I: solid_fraction = phi_c - a I; expression: the Expression below.");
  prm.declare_entry("Form", "kinetic-theory", Pattern::selection({"kinetic-theory", "jamming", "chialvo-sun-sundaresan"}),
                    "For stress-solid-fraction: kinetic-theory: sigma*_KT(nu, e) c (1 + b nu) (fits c, b); "
                    "jamming: k (nu_c - nu)^(-alpha) (fits k, nu_c, alpha); chialvo-sun-sundaresan: pressure "
                    "1/((phi_c - nu)^2/b^2 + 1/a_int) (fits b, phi_c, a_int; a_int, the intermediate branch, is a "
                    "constant only at one shear rate and contact stiffness: filter on shear_rate).");
  prm.declare_entry("Kinetic theory", "lun", Pattern::selection({"lun", "garzo-dufty"}),
                    "Sphere baseline of aeff-dilute and of the kinetic-theory form: Lun et al. (1984) or Garzo & "
                    "Dufty (1999), Carnahan-Starling g0, at each point's restitution.");
  prm.declare_entry("Radial distribution", "carnahan-starling",
                    Pattern::selection({"carnahan-starling", "lun-savage", "chialvo-sundaresan"}),
                    "g0 of the kinetic-theory baseline: Carnahan-Starling (finite up to nu = 1), Lun-Savage "
                    "(diverges at the packing limit) or Chialvo-Sundaresan (diverges at phi_c, continued linearly "
                    "from phi_c - 0.01).");
  prm.declare_entry("Packing limit", "0.64", Pattern::real(0, 1, true, true),
                    "nu_max of Lun-Savage or phi_c of Chialvo-Sundaresan (about 0.64 frictionless, 0.59 for "
                    "particle friction 0.5); not used by Carnahan-Starling.");
  prm.declare_entry("Response", "", Pattern::anything(),
                    "Fitted column (its standard error is the column + _stderr). Empty: normalized_shear_stress "
                    "for aeff-dilute and stress-solid-fraction (normalized_pressure for chialvo-sun-sundaresan), "
                    "friction_coefficient for mu-of-I (friction_coefficient_yy fits tau/sigma_yy against inertial_number_yy, "
                    "the closure of an inclined layer), solid_fraction for phi-of-I. Required for expression.");
  prm.declare_entry("Expression", "", Pattern::anything(),
                    "For law expression: the right-hand side in the table's column names and the Parameters, in "
                    "muParser syntax (+ - * / ^, sqrt, exp, log, sin, ..., e.g. \"mu_s + (mu_2 - mu_s) / (1 + "
                    "I_0 / inertial_number)\"). Derivatives by central differences.");
  prm.declare_entry("Parameters", "", Pattern::anything(),
                    "Comma-separated parameter names: required for expression; for the built-in laws empty or "
                    "their names in order (mu-of-I: mu_s, mu_2, I_0).");
  prm.declare_entry("Initial values", "", Pattern::list_of_reals(-inf, inf),
                    "Starting values, one per parameter in order; empty: estimated from the data (1 for "
                    "expression parameters).");
  prm.declare_entry("Filter", "", Pattern::anything(),
                    "Rows to fit, e.g. \"friction = 0.5; aspect_ratio = 2\" (operators = != < <= > >=, conditions "
                    "separated by ';'); empty: every row. Failed rows (status 1) are always skipped.");
  prm.declare_entry("Group by", "", Pattern::anything(),
                    "Comma-separated columns (e.g. \"aspect_ratio, friction\"): one fit per distinct combination of "
                    "their values, into DIR/<column>=<value>,.../, and DIR/groups.csv with every group's parameters "
                    "and standard errors as a sweep table, to fit a parameter against the group columns in turn. "
                    "Empty: one fit of all selected rows.");
  prm.declare_entry("Weights", "stderr", Pattern::selection({"stderr", "none"}),
                    "stderr: weighted least squares with the DEM standard errors; none: unit weights, the "
                    "covariance is then scaled by the reduced chi-square.");
  prm.declare_entry("Abscissa errors", "false", Pattern::boolean(),
                    "Propagate the standard error of the law's first input too (inertial_number_stderr for "
                    "mu-of-I, solid_fraction_stderr for stress-solid-fraction), by the effective variance "
                    "s_eff^2 = s_y^2 + (df/dx)^2 s_x^2, iterated with the fit.");
  prm.declare_entry("Use unconverged points", "false", Pattern::boolean(),
                    "Fit rows with converged = 0 (the run stopped before its error target) too.");
  prm.declare_entry("Robust loss", "none", Pattern::selection({"none", "huber", "cauchy", "soft-l1"}),
                    "Robust loss on the normalized residuals (y - f)/stderr, to reduce the pull of outliers.");
  prm.declare_entry("Robust loss scale", "2", Pattern::real(0, inf, true),
                    "Residual (in standard errors; in units of the response with Weights = none) beyond which the "
                    "robust loss grows slower than quadratically.");
  prm.declare_entry("Scale covariance", "false", Pattern::boolean(),
                    "Multiply the covariance by the reduced chi-square (when the standard errors are only "
                    "relative weights).");
  prm.declare_entry("Bootstrap samples", "200", Pattern::integer(0, 100000),
                    "Refits on resampled points to check the covariance's standard errors; 0 switches it off.");
  prm.declare_entry("Seed", "1", Pattern::integer(0, std::numeric_limits<long long>::max()),
                    "Seed of the bootstrap resampling.");
  prm.declare_entry("Plot", "true", Pattern::boolean(),
                    "Run DIR/plot_fit.py with python3 (matplotlib) to draw DIR/fit-report.png and .pdf.");
  prm.leave_subsection();
}

FitRequest parse_fit_request(const cli::ParameterHandler& prm, const std::vector<std::string>& columns) {
  // The fitting library says what is wrong in its own terms; the user also needs the parameter.
  const auto naming = [&](const std::string& parameters, const auto& parse) {
    try {
      return parse();
    } catch (const bf::FitInputError& e) {
      throw bf::FitInputError(parameters + ": " + e.what());
    }
  };
  const auto has_column = [&](const std::string& name) {
    return std::find(columns.begin(), columns.end(), name) != columns.end();
  };
  FitRequest r;
  bf::LawSpec& spec = r.spec;
  spec.law = prm.get("Fit/Law");
  spec.form = prm.get("Fit/Form");
  spec.kinetic_theory = prm.get("Fit/Kinetic theory");
  spec.radial_distribution = prm.get("Fit/Radial distribution");
  spec.packing_limit = prm.get_double("Fit/Packing limit");
  spec.response = prm.get("Fit/Response");
  spec.expression = prm.get("Fit/Expression");
  spec.parameters = split_names(prm.get("Fit/Parameters"));
  spec.columns = columns;
  r.law = naming("Fit/Law = \"" + spec.law + "\" (with Fit/Response, Fit/Form, Fit/Expression, Fit/Parameters)",
                 [&] { return bf::make_law(spec); });
  const auto names = r.law->parameter_names();
  if (spec.law != "expression" && !spec.parameters.empty() && spec.parameters != names) {
    std::string expected;
    for (const auto& n : names) expected += (expected.empty() ? "" : ", ") + n;
    throw bf::FitInputError("Fit/Parameters \"" + prm.get("Fit/Parameters") + "\": law " + spec.law + " has " +
                            expected + " (leave Parameters empty or list exactly these)");
  }

  r.selection.filter = naming("Fit/Filter", [&] { return bf::parse_filter(prm.get("Fit/Filter")); });
  for (const bf::RowCondition& c : r.selection.filter)
    if (!has_column(c.column))
      throw bf::FitInputError("Fit/Filter \"" + prm.get("Fit/Filter") + "\": the sweep table has no column '" +
                              c.column + "'");
  r.selection.use_unconverged = prm.get_bool("Fit/Use unconverged points");
  r.selection.weighted = prm.get("Fit/Weights") == "stderr";
  r.selection.abscissa_errors = prm.get_bool("Fit/Abscissa errors");
  bf::FitOptions& options = r.options;
  options.initial_values = prm.get_list_of_doubles("Fit/Initial values");
  if (!options.initial_values.empty() && options.initial_values.size() != names.size())
    throw bf::FitInputError("Fit/Initial values has " + std::to_string(options.initial_values.size()) +
                            " value(s), law " + spec.law + " has " + std::to_string(names.size()) + " parameters");
  options.robust_loss = prm.get("Fit/Robust loss");
  options.robust_scale = prm.get_double("Fit/Robust loss scale");
  options.scale_covariance = prm.get_bool("Fit/Scale covariance") || !r.selection.weighted;
  options.bootstrap_samples = static_cast<int>(prm.get_integer("Fit/Bootstrap samples"));
  options.seed = static_cast<std::uint64_t>(prm.get_integer("Fit/Seed"));
  options.abscissa_errors = r.selection.abscissa_errors;

  r.group_columns = split_names(prm.get("Fit/Group by"));
  for (const std::string& c : r.group_columns)
    if (!has_column(c))
      throw bf::FitInputError("Fit/Group by \"" + prm.get("Fit/Group by") + "\": the sweep table has no column '" + c +
                              "'");
  return r;
}

int run_fit_command(const std::vector<std::string>& args, const std::string& command_line) {
  cli::CommandArguments a;
  try {
    a = cli::parse_command_arguments("fit", args);
  } catch (const cli::UsageError& e) {
    std::cerr << "bagnold fit: " << e.what() << "\n" << fit_usage;
    return bad_input;
  }
  if (a.help) {
    std::cout << fit_usage;
    return ok;
  }
  const std::string& prm_file = a.prm_file;
  const std::vector<std::string>& overrides = a.overrides;
  std::string output = a.output;

  const std::string start_time = cli::now_iso();
  cli::ParameterHandler prm;
  declare_fit_parameters(prm);
  prm.parse_file(prm_file);  // cli::ParameterError: exit 2 in main
  for (const std::string& o : overrides) prm.set_override(o);
  if (output.empty()) output = fs::path(prm_file).stem().string();

  try {
    check_output_folder(output);
    fs::path sweep = prm.get("Fit/Sweep file");
    if (sweep.is_relative() && !fs::exists(sweep) && fs::exists(fs::path(prm_file).parent_path() / sweep))
      sweep = fs::path(prm_file).parent_path() / sweep;
    // A sweep folder stands for its table: DIR/sweep.h5, else DIR/sweep.csv.
    if (fs::is_directory(sweep))
      sweep = fs::exists(sweep / "sweep.h5") ? sweep / "sweep.h5" : sweep / "sweep.csv";
    if (!fs::exists(sweep))
      throw bf::FitInputError("Fit/Sweep file \"" + sweep.string() + "\" does not exist");
    const bf::DataTable table = read_sweep_table(sweep);

    const FitRequest request = parse_fit_request(prm, table.names);

    FitSetup setup{prm, table, sweep, *request.law, request.spec, request.options, command_line, start_time};
    if (request.group_columns.empty()) {
      fit_and_write(setup, request.selection, prm.get("Fit/Filter"), fs::path(output));
      return ok;
    }
    return fit_groups(setup, request.selection, request.group_columns, fs::path(output));
  } catch (const bf::FitInputError& e) {
    std::cerr << "bagnold fit: " << e.what() << "\n";
    return bad_input;
  } catch (const bf::FitError& e) {
    std::cerr << "bagnold fit: numerical failure: " << e.what() << "\n";
    return numerical_failure;
  } catch (const bf::ClosureFileError& e) {
    std::cerr << "bagnold fit: " << e.what() << "\n";
    return io_failure;
  } catch (const OutputError& e) {
    std::cerr << "bagnold fit: " << e.what() << "\n";
    return io_failure;
  }
}

}  // namespace bagnold::app
