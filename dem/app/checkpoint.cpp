#include "checkpoint.h"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

#include "bagnold/cli/command_line.h"
#include "bagnold/cli/parameter_handler.h"
#include "durable_file.h"
#include "hdf5_file.h"
#include "hdf5_reader.h"

namespace bagnold::app {

namespace {

constexpr double format_version = 1;

// The columns that are written and read the same way, by name.
using Vec3Column = std::vector<Vec3> dem::ParticleStore::*;
const std::pair<const char*, Vec3Column> particle_vectors[] = {
    {"position", &dem::ParticleStore::position}, {"velocity", &dem::ParticleStore::velocity},
    {"angular_velocity", &dem::ParticleStore::angular_velocity}, {"force", &dem::ParticleStore::force},
    {"torque", &dem::ParticleStore::torque}};
using ScalarColumn = std::vector<double> dem::ParticleStore::*;
const std::pair<const char*, ScalarColumn> particle_scalars[] = {
    {"radius", &dem::ParticleStore::radius}, {"mass", &dem::ParticleStore::mass}, {"inertia", &dem::ParticleStore::inertia}};
using SeriesColumn = std::vector<double> ShearCellTimeSeries::*;
const std::pair<const char*, SeriesColumn> series_columns[] = {
    {"strain", &ShearCellTimeSeries::strain},
    {"pressure", &ShearCellTimeSeries::pressure},
    {"shear_stress", &ShearCellTimeSeries::shear_stress},
    {"pressure_kinetic", &ShearCellTimeSeries::pressure_kinetic},
    {"shear_stress_kinetic", &ShearCellTimeSeries::shear_stress_kinetic},
    {"granular_temperature", &ShearCellTimeSeries::granular_temperature},
    {"coordination_number", &ShearCellTimeSeries::coordination_number},
    {"solid_fraction", &ShearCellTimeSeries::solid_fraction},
    {"box_height", &ShearCellTimeSeries::box_height},
    {"max_overlap", &ShearCellTimeSeries::max_overlap},
    {"order_parameter", &ShearCellTimeSeries::order_parameter},
    {"director_angle", &ShearCellTimeSeries::director_angle},
    {"a_eff", &ShearCellTimeSeries::a_eff}};

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x, x.y, x.z});
  return out;
}

std::vector<Vec3> vectors_of(const std::vector<double>& flat, const std::string& what) {
  if (flat.size() % 3 != 0) throw std::runtime_error("checkpoint: " + what + " is not a list of 3-vectors");
  std::vector<Vec3> out(flat.size() / 3);
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = {flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]};
  return out;
}

void write_vectors(Hdf5File& f, const std::string& path, const std::vector<Vec3>& v) {
  f.write_matrix(path, flatten(v).data(), v.size(), 3);
}

void write_tensors(Hdf5File& f, const std::string& path, const std::vector<Tensor3>& t) {
  std::vector<double> flat;
  flat.reserve(9 * t.size());
  for (const Tensor3& x : t) flat.insert(flat.end(), &x.a[0][0], &x.a[0][0] + 9);
  f.write_matrix(path, flat.data(), t.size(), 9);
}

std::vector<Tensor3> tensors_of(const std::vector<double>& flat) {
  std::vector<Tensor3> out(flat.size() / 9);
  for (std::size_t k = 0; k < out.size(); ++k) std::copy_n(&flat[9 * k], 9, &out[k].a[0][0]);
  return out;
}

// "Section/Key" -> value of a parameter text as ParameterHandler::print_parameters writes it.
std::map<std::string, std::string> parameter_values(const std::string& text) {
  const auto trim = [](std::string s) {
    const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
  };
  std::map<std::string, std::string> values;
  std::vector<std::string> sections;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    line = trim(line.substr(0, line.find('#')));
    if (line.rfind("subsection ", 0) == 0) {
      sections.push_back(trim(line.substr(11)));
    } else if (line == "end") {
      if (!sections.empty()) sections.pop_back();
    } else if (line.rfind("set ", 0) == 0 && line.find('=') != std::string::npos) {
      std::string path;
      for (const std::string& s : sections) path += s + "/";
      const std::size_t eq = line.find('=');
      values[path + trim(line.substr(4, eq - 4))] = trim(line.substr(eq + 1));
    }
  }
  return values;
}

}  // namespace

void write_checkpoint(const std::filesystem::path& path, const ShearCellState& st, const Provenance& prov) {
  write_hdf5_durably(path, [&](Hdf5File& f) {
    const dem::ParticleStore& p = st.particles;
    for (const auto& [name, column] : particle_vectors) write_vectors(f, std::string("/particles/") + name, p.*column);
    for (const auto& [name, column] : particle_scalars) f.write(std::string("/particles/") + name, p.*column);
    f.write("/particles/type", p.type);
    f.write("/particles/tag", p.tag);
    if (st.rigid()) {
      std::vector<double> q;
      for (const dem::Quaternion& o : st.orientation) q.insert(q.end(), {o.w, o.x, o.y, o.z});
      f.write_matrix("/rigid/orientation", q.data(), st.orientation.size(), 4);
      write_vectors(f, "/rigid/angular_momentum", st.angular_momentum);
      write_vectors(f, "/rigid/principal_moments", {st.principal_moments});
    }
    write_vectors(f, "/box/lengths", {st.box_lengths});
    f.write("/box/offset", st.box_offset, "m");
    f.write("/box/strain", st.box_strain, "1");

    const dem::NeighborList::State& n = st.neighbors;
    f.write("/neighbors/row_begin", n.row_begin);
    f.write("/neighbors/neighbor", n.neighbor);
    f.write("/neighbors/history", n.history);
    write_vectors(f, "/neighbors/displacement", n.displacement);
    f.write("/neighbors/max_displacement2", n.max_displacement2, "m^2");
    f.write("/neighbors/strain_at_build", n.strain_at_build, "1");
    f.write("/neighbors/height_at_build", n.height_at_build, "m");
    f.write("/neighbors/pair_range", n.pair_range, "m");
    f.write("/neighbors/builds", std::vector<std::uint64_t>{n.builds});

    f.write("/run/steps", std::vector<std::uint64_t>{st.steps});
    f.write("/run/initial_box_height", st.initial_box_height, "m");
    f.write("/run/max_overlap", st.max_overlap, "diameters");
    f.write("/run/max_approach_speed", st.max_approach_speed, "m/s");
    f.write("/run/wall_time", st.wall_time, "s");
    write_tensors(f, "/run/stress_kinetic", st.stress_kinetic);
    write_tensors(f, "/run/stress_collisional", st.stress_collisional);
    for (const auto& [name, column] : series_columns) f.write(std::string("/run/series/") + name, st.series.*column);
    std::vector<std::uint64_t> snapshot_steps;
    std::vector<double> snapshot_strains, snapshot_times;
    for (const SnapshotRecord& r : st.snapshots) {
      snapshot_steps.push_back(r.step);
      snapshot_strains.push_back(r.strain);
      snapshot_times.push_back(r.time);
    }
    f.write("/run/snapshots/step", snapshot_steps);
    f.write("/run/snapshots/strain", snapshot_strains, "1");
    f.write("/run/snapshots/time", snapshot_times, "s");

    f.attribute("/", "format_version", format_version);
    f.attribute("/", "written_at", cli::now_iso());
    write_provenance(f, "bagnold shear-cell (checkpoint)", prov);
  });
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  const Hdf5Reader f(path.string());
  Checkpoint c;
  c.parameters = f.string_attribute("/", "parameters");
  c.start_time = f.string_attribute("/", "start_time");
  const std::string where = path.string() + ": ";
  ShearCellState& st = c.state;
  dem::ParticleStore& p = st.particles;
  for (const auto& [name, column] : particle_vectors)
    p.*column = vectors_of(f.doubles(std::string("/particles/") + name), name);
  for (const auto& [name, column] : particle_scalars) p.*column = f.doubles(std::string("/particles/") + name);
  p.type = f.uint32s("/particles/type");
  p.tag = f.uint64s("/particles/tag");
  const std::size_t n = p.position.size();
  const bool rigid = f.exists("/rigid/orientation");
  for (std::size_t size : {p.velocity.size(), p.angular_velocity.size(), p.force.size(), p.torque.size(),
                           p.radius.size(), p.mass.size(), p.type.size(), p.tag.size()})
    if (size != n) throw std::runtime_error(where + "the particle columns differ in length");
  if (p.inertia.size() != (rigid ? 0 : n)) throw std::runtime_error(where + "the particle columns differ in length");
  if (rigid) {
    const std::vector<double> q = f.doubles("/rigid/orientation");
    if (q.size() != 4 * n) throw std::runtime_error(where + "/rigid/orientation does not hold one quaternion per body");
    for (std::size_t k = 0; k < n; ++k) st.orientation.push_back({q[4 * k], q[4 * k + 1], q[4 * k + 2], q[4 * k + 3]});
    st.angular_momentum = vectors_of(f.doubles("/rigid/angular_momentum"), "angular_momentum");
    const std::vector<Vec3> moments = vectors_of(f.doubles("/rigid/principal_moments"), "principal_moments");
    if (st.angular_momentum.size() != n || moments.size() != 1)
      throw std::runtime_error(where + "the rigid-body columns do not fit the particles");
    st.principal_moments = moments[0];
  }
  const std::vector<Vec3> lengths = vectors_of(f.doubles("/box/lengths"), "box lengths");
  if (lengths.size() != 1) throw std::runtime_error(where + "/box/lengths is not one 3-vector");
  st.box_lengths = lengths[0];
  st.box_offset = f.scalar("/box/offset");
  st.box_strain = f.scalar("/box/strain");

  dem::NeighborList::State& nl = st.neighbors;
  nl.row_begin = f.uint32s("/neighbors/row_begin");
  nl.neighbor = f.uint32s("/neighbors/neighbor");
  nl.history = f.doubles("/neighbors/history");
  nl.displacement = vectors_of(f.doubles("/neighbors/displacement"), "displacement");
  nl.max_displacement2 = f.scalar("/neighbors/max_displacement2");
  nl.strain_at_build = f.scalar("/neighbors/strain_at_build");
  nl.height_at_build = f.scalar("/neighbors/height_at_build");
  nl.pair_range = f.scalar("/neighbors/pair_range");
  const std::vector<std::uint64_t> builds = f.uint64s("/neighbors/builds"), steps = f.uint64s("/run/steps");
  if (builds.size() != 1 || steps.size() != 1) throw std::runtime_error(where + "bad counters");
  nl.builds = builds[0];
  if (nl.row_begin.size() != n + 1 || nl.displacement.size() != n)
    throw std::runtime_error(where + "the neighbour list does not fit the particles");

  st.steps = steps[0];
  st.initial_box_height = f.scalar("/run/initial_box_height");
  st.max_overlap = f.scalar("/run/max_overlap");
  st.max_approach_speed = f.scalar("/run/max_approach_speed");
  st.wall_time = f.scalar("/run/wall_time");
  st.stress_kinetic = tensors_of(f.doubles("/run/stress_kinetic"));
  st.stress_collisional = tensors_of(f.doubles("/run/stress_collisional"));
  for (const auto& [name, column] : series_columns) st.series.*column = f.doubles(std::string("/run/series/") + name);
  const std::size_t samples = st.series.strain.size();
  for (const auto& [name, column] : series_columns)  // the orientation series are empty for spheres
    if ((st.series.*column).size() != samples && !(st.series.*column).empty())
      throw std::runtime_error(where + "the time series differ in length");
  if (st.stress_kinetic.size() != samples || st.stress_collisional.size() != samples)
    throw std::runtime_error(where + "the stress samples do not fit the time series");
  const std::vector<std::uint64_t> snapshot_steps = f.uint64s("/run/snapshots/step");
  const std::vector<double> strains = f.doubles("/run/snapshots/strain"), times = f.doubles("/run/snapshots/time");
  if (strains.size() != snapshot_steps.size() || times.size() != snapshot_steps.size())
    throw std::runtime_error(where + "the snapshot list is inconsistent");
  for (std::size_t k = 0; k < snapshot_steps.size(); ++k) st.snapshots.push_back({snapshot_steps[k], strains[k], times[k]});
  return c;
}

void check_resume_parameters(const std::string& checkpoint_parameters, const std::string& parameters) {
  // These say only when to write files; the run is the same whatever they are.
  const std::vector<std::string> free = {"Run/Checkpoint interval steps", "Run/Checkpoint interval minutes",
                                         "Output/Snapshot interval", "Output/Snapshot interval steps"};
  const auto before = parameter_values(checkpoint_parameters), now = parameter_values(parameters);
  for (const auto& [path, value] : now) {
    if (std::find(free.begin(), free.end(), path) != free.end()) continue;
    const auto old = before.find(path);
    const std::string old_value = old == before.end() ? "(not set: an older version)" : old->second;
    if (old_value != value)
      throw cli::ParameterError("Parameter \"" + path + "\" = \"" + value + "\" differs from the checkpoint's \"" +
                                old_value + "\": a run can only be resumed with the parameters it was started with "
                                "(remove the checkpoint to start afresh)");
  }
}

}  // namespace bagnold::app
