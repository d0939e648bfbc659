#include "checkpoint.h"

#include <algorithm>
#include <complex>
#include <map>
#include <span>
#include <sstream>
#include <stdexcept>

#include "bagnold/cli/command_line.h"
#include "bagnold/cli/parameter_handler.h"
#include "durable_file.h"
#include "hdf5_file.h"
#include "hdf5_reader.h"
#include "narrow_phase_failure_output.h"

namespace bagnold::app {

namespace {

namespace hom = homogenization;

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
    {"rotational_temperature", &ShearCellTimeSeries::rotational_temperature},
    {"coordination_number", &ShearCellTimeSeries::coordination_number},
    {"rattler_fraction", &ShearCellTimeSeries::rattler_fraction},
    {"solid_fraction", &ShearCellTimeSeries::solid_fraction},
    {"box_height", &ShearCellTimeSeries::box_height},
    {"max_overlap", &ShearCellTimeSeries::max_overlap},
    {"order_parameter", &ShearCellTimeSeries::order_parameter},
    {"director_angle", &ShearCellTimeSeries::director_angle},
    {"a_eff", &ShearCellTimeSeries::a_eff}};

using PolarColumn = std::vector<double> hom::PolarSums::*;
const std::pair<const char*, PolarColumn> polar_columns[] = {
    {"contacts", &hom::PolarSums::contacts}, {"normal_force", &hom::PolarSums::normal_force},
    {"tangential_force", &hom::PolarSums::tangential_force}, {"normal_branch", &hom::PolarSums::normal_branch},
    {"tangential_branch", &hom::PolarSums::tangential_branch}};
using ProfileColumn = std::vector<double> hom::VelocityProfile::*;
const std::pair<const char*, ProfileColumn> profile_columns[] = {
    {"y", &hom::VelocityProfile::y},
    {"mean_velocity_x", &hom::VelocityProfile::mean_velocity_x},
    {"particle_count", &hom::VelocityProfile::particle_count}};
using ProfileScalar = double hom::VelocityProfile::*;
const std::pair<const char*, ProfileScalar> profile_scalars[] = {
    {"fitted_shear_rate", &hom::VelocityProfile::fitted_shear_rate},
    {"fitted_velocity_at_centre", &hom::VelocityProfile::fitted_velocity_at_centre},
    {"relative_deviation", &hom::VelocityProfile::relative_deviation}};
using DensityList = std::vector<hom::AngleDensity> MicrostructureRecords::*;
const std::pair<const char*, DensityList> angle_densities[] = {
    {"flow_plane_angle", &MicrostructureRecords::flow_plane_angle},
    {"flow_polar_angle", &MicrostructureRecords::flow_polar_angle}};

// The doubles of a microstructure snapshot by name, each field as consecutive doubles (an Eigen
// matrix column-major, a complex number real part first), so that writing and reading walk the same
// list; oriented_particles, a count, is stored on its own.
std::vector<std::pair<std::string, std::span<double>>> snapshot_fields(hom::MicrostructureSnapshot& m) {
  const auto one = [](double& x) { return std::span<double>(&x, 1); };
  const auto complex = [](std::complex<double>& z) { return std::span<double>(reinterpret_cast<double*>(&z), 2); };
  hom::ContactHarmonics& h = m.harmonics;
  std::vector<std::pair<std::string, std::span<double>>> fields = {
      {"order_tensor", {m.order.order_tensor.data(), 9}},
      {"order_parameter", one(m.order.order_parameter)},
      {"director", {m.order.director.data(), 3}},
      {"director_angle", one(m.order.director_angle)},
      {"effective_projected_area", one(m.effective_projected_area)},
      {"mean_contacts", one(m.coordination.mean_contacts)},
      {"rattler_fraction", one(m.coordination.rattler_fraction)},
      {"network_mean_contacts", one(m.coordination.network_mean_contacts)},
      {"contacts", one(m.contacts)},
      {"contact_fabric", {m.contact_fabric.data(), 9}},
      {"branch_fabric", {m.branch_fabric.data(), 9}},
      {"harmonics/count", one(h.count)},
      {"harmonics/normal_force", one(h.normal_force)},
      {"harmonics/normal_branch", one(h.normal_branch)},
      {"harmonics/contact_moment", complex(h.contact_moment)},
      {"harmonics/normal_force_moment", complex(h.normal_force_moment)},
      {"harmonics/tangential_force_moment", complex(h.tangential_force_moment)},
      {"harmonics/normal_branch_moment", complex(h.normal_branch_moment)},
      {"harmonics/tangential_branch_moment", complex(h.tangential_branch_moment)}};
  const char* const names[] = {"a_c", "a_n", "a_t", "a_ln", "a_lt"};  // the order of anisotropy_kinds
  for (std::size_t k = 0; k < hom::anisotropy_kinds.size(); ++k) {
    hom::PlaneAnisotropy& a = m.anisotropies.*hom::anisotropy_kinds[k];
    fields.push_back({std::string("anisotropies/") + names[k], one(a.magnitude)});
    fields.push_back({std::string("anisotropy_directions/") + names[k], one(a.direction)});
  }
  return fields;
}

// A record's member, from a const record or not.
template <class Member>
auto member(Member m) {
  return [m](auto& record) -> auto& { return record.*m; };
}

// One record per row: the `width` doubles that row(record) holds.
template <class Record, class Row>
void write_rows(Hdf5File& f, const std::string& path, const std::vector<Record>& records, Row row, std::size_t width) {
  std::vector<double> flat;
  for (const Record& r : records) {
    const std::vector<double>& x = row(r);
    if (x.size() != width)
      throw std::logic_error("checkpoint: " + path + " has a row not " + std::to_string(width) + " long");
    flat.insert(flat.end(), x.begin(), x.end());
  }
  f.write_matrix(path, flat.data(), records.size(), width);
}

template <class Record, class Row>
void read_rows(const Hdf5Reader& f, const std::string& path, std::vector<Record>& records, Row row, std::size_t width) {
  const std::vector<double> flat = f.doubles(path);
  if (flat.size() != records.size() * width)
    throw std::runtime_error("checkpoint: " + path + " does not hold " + std::to_string(records.size()) + " rows of " +
                             std::to_string(width));
  for (std::size_t k = 0; k < records.size(); ++k)
    row(records[k]).assign(flat.begin() + k * width, flat.begin() + (k + 1) * width);
}

// One number per record (a flag as 0 or 1).
template <class Record, class T>
void write_column(Hdf5File& f, const std::string& path, const std::vector<Record>& records, T Record::*field) {
  std::vector<double> column;
  for (const Record& r : records) column.push_back(double(r.*field));
  f.write(path, column);
}

template <class Record, class T>
void read_column(const Hdf5Reader& f, const std::string& path, std::vector<Record>& records, T Record::*field) {
  const std::vector<double> column = f.doubles(path);
  if (column.size() != records.size()) throw std::runtime_error("checkpoint: " + path + " does not fit the samples");
  for (std::size_t k = 0; k < records.size(); ++k) records[k].*field = T(column[k]);
}

// The coarse-grained samples (sample_chunks.h): one row per complete chunk's mean, then, if a chunk
// is open, a row of its sum, each row the field's node values (vectors and tensors as consecutive
// components); with the chunk size, the open chunk's sample count, the grid's node counts and the box
// the nodes were laid out on.
std::size_t field_nodes(const MicrostructureRecords& r) {
  std::size_t n = 1;
  for (std::size_t p : r.field_points) n *= p;
  return n;
}

void write_fields(Hdf5File& f, const std::string& g, const MicrostructureRecords& r) {
  f.write(g + "points", std::vector<std::uint64_t>(r.field_points.begin(), r.field_points.end()));
  f.write(g + "box", std::vector<double>{r.field_box.x, r.field_box.y, r.field_box.z}, "m");
  f.write(g + "chunk_size", std::vector<std::uint64_t>{r.fields.chunk_size()});
  f.write(g + "open_samples", std::vector<std::uint64_t>{r.fields.open_samples()});
  const std::size_t nodes = r.field_points.empty() ? 0 : field_nodes(r);
  std::vector<const hom::CoarseGrainedSample*> rows;
  for (const hom::CoarseGrainedSample& s : r.fields.chunks()) rows.push_back(&s);
  if (r.fields.open_samples() > 0) rows.push_back(&r.fields.open_sum());
  std::vector<double> density, momentum, flux, contact;
  for (const hom::CoarseGrainedSample* s : rows)
    for (std::size_t k = 0; k < nodes; ++k) {
      density.push_back(s->density[k]);
      momentum.insert(momentum.end(), s->momentum_density[k].data(), s->momentum_density[k].data() + 3);
      flux.insert(flux.end(), s->momentum_flux[k].data(), s->momentum_flux[k].data() + 9);
      contact.insert(contact.end(), s->contact_stress[k].data(), s->contact_stress[k].data() + 9);
    }
  f.write_matrix(g + "density", density.data(), rows.size(), nodes);
  f.write_matrix(g + "momentum_density", momentum.data(), rows.size(), 3 * nodes);
  f.write_matrix(g + "momentum_flux", flux.data(), rows.size(), 9 * nodes);
  f.write_matrix(g + "contact_stress", contact.data(), rows.size(), 9 * nodes);
}

void read_fields(const Hdf5Reader& f, const std::string& g, std::size_t samples, const std::string& where,
                 MicrostructureRecords& r) {
  const std::vector<std::uint64_t> points = f.uint64s(g + "points");
  r.field_points.assign(points.begin(), points.end());
  const std::vector<double> box = f.doubles(g + "box");
  if (box.size() != 3) throw std::runtime_error(where + g + "box is not three lengths");
  r.field_box = {box[0], box[1], box[2]};
  if (r.field_points.empty()) return;
  const std::size_t nodes = field_nodes(r);
  const std::uint64_t chunk_size = f.uint64s(g + "chunk_size").at(0), open = f.uint64s(g + "open_samples").at(0);
  if (chunk_size == 0 || open >= chunk_size || samples % chunk_size != open % chunk_size)
    throw std::runtime_error(where + g + " chunks of " + std::to_string(chunk_size) + " samples with " +
                             std::to_string(open) + " open do not make up " + std::to_string(samples) + " samples");
  const std::size_t rows = samples / chunk_size + (open > 0 ? 1 : 0);
  const std::vector<double> density = f.doubles(g + "density"), momentum = f.doubles(g + "momentum_density"),
                            flux = f.doubles(g + "momentum_flux"), contact = f.doubles(g + "contact_stress");
  if (density.size() != rows * nodes || momentum.size() != 3 * density.size() || flux.size() != 9 * density.size() ||
      contact.size() != 9 * density.size())
    throw std::runtime_error(where + g + " does not hold " + std::to_string(rows) + " chunks of " +
                             std::to_string(nodes) + " nodes");
  std::vector<hom::CoarseGrainedSample> chunks(rows);
  for (std::size_t t = 0; t < rows; ++t) {
    hom::CoarseGrainedSample& s = chunks[t];
    s.about_mean_flow = true;  // the shear cell's fluctuations are about the imposed shear
    for (std::size_t k = 0; k < nodes; ++k) {
      const std::size_t at = t * nodes + k;
      s.density.push_back(density[at]);
      s.momentum_density.push_back(Eigen::Map<const Eigen::Vector3d>(momentum.data() + 3 * at));
      s.momentum_flux.push_back(Eigen::Map<const Eigen::Matrix3d>(flux.data() + 9 * at));
      s.contact_stress.push_back(Eigen::Map<const Eigen::Matrix3d>(contact.data() + 9 * at));
    }
  }
  hom::CoarseGrainedSample open_sum;
  if (open > 0) {
    open_sum = std::move(chunks.back());
    chunks.pop_back();
  }
  r.fields.restore(std::move(chunks), std::move(open_sum), open, chunk_size);
}

void write_microstructure(Hdf5File& f, const MicrostructureRecords& r) {
  const std::string g = "/run/microstructure/";
  f.write(g + "radial_bins", std::vector<std::uint64_t>{r.radial_bins});
  std::vector<std::uint64_t> oriented;
  for (const hom::MicrostructureSnapshot& m : r.snapshots) oriented.push_back(m.oriented_particles);
  f.write(g + "snapshots/oriented_particles", oriented);
  hom::MicrostructureSnapshot layout;
  const auto fields = snapshot_fields(layout);
  std::vector<std::vector<double>> columns(fields.size());
  for (hom::MicrostructureSnapshot m : r.snapshots) {  // a copy: snapshot_fields hands out writable views
    const auto values = snapshot_fields(m);
    for (std::size_t i = 0; i < values.size(); ++i)
      columns[i].insert(columns[i].end(), values[i].second.begin(), values[i].second.end());
  }
  for (std::size_t i = 0; i < fields.size(); ++i)
    f.write_matrix(g + "snapshots/" + fields[i].first, columns[i].data(), r.snapshots.size(), fields[i].second.size());
  f.write(g + "translational_temperature", r.translational_temperature, "m^2/s^2");
  f.write(g + "rotational_temperature", r.rotational_temperature, "m^2/s^2");
  f.write(g + "box_height", r.box_height, "m");
  f.write(g + "radial_sample", std::vector<std::uint64_t>(r.radial_sample.begin(), r.radial_sample.end()));
  f.write(g + "contact_g", r.contact_g, "1");
  write_rows(f, g + "radial_g", r.radial_g, [](auto& row) -> auto& { return row; }, r.radial_bins);
  for (const auto& [name, column] : polar_columns)
    write_rows(f, g + "polar/" + name, r.polar, member(column), polar_bins);
  for (const auto& [name, column] : profile_columns)
    write_rows(f, g + "profiles/" + name, r.profiles, member(column), velocity_profile_bins);
  for (const auto& [name, scalar] : profile_scalars) write_column(f, g + "profiles/" + name, r.profiles, scalar);
  write_column(f, g + "profiles/shear_banded", r.profiles, &hom::VelocityProfile::shear_banded);
  for (const auto& [name, list] : angle_densities) {
    write_column(f, g + name + "/lower", r.*list, &hom::AngleDensity::lower);
    write_column(f, g + name + "/upper", r.*list, &hom::AngleDensity::upper);
    write_rows(f, g + name + "/density", r.*list, member(&hom::AngleDensity::density), orientation_bins);
  }
  write_fields(f, g + "fields/", r);
}

// `samples`: the length of the time series, which every per-sample record must have.
MicrostructureRecords read_microstructure(const Hdf5Reader& f, std::size_t samples, const std::string& where) {
  const std::string g = "/run/microstructure/";
  MicrostructureRecords r;
  const std::vector<std::uint64_t> bins = f.uint64s(g + "radial_bins");
  if (bins.size() != 1) throw std::runtime_error(where + g + "radial_bins is not one number");
  r.radial_bins = bins[0];
  const std::vector<std::uint64_t> oriented = f.uint64s(g + "snapshots/oriented_particles");
  r.snapshots.resize(oriented.size());
  for (std::size_t k = 0; k < oriented.size(); ++k) r.snapshots[k].oriented_particles = oriented[k];
  hom::MicrostructureSnapshot layout;
  const auto fields = snapshot_fields(layout);
  std::vector<std::vector<double>> columns;
  for (const auto& [name, values] : fields) {
    columns.push_back(f.doubles(g + "snapshots/" + name));
    if (columns.back().size() != r.snapshots.size() * values.size())
      throw std::runtime_error(where + g + "snapshots/" + name + " does not fit the snapshots");
  }
  for (std::size_t k = 0; k < r.snapshots.size(); ++k) {
    const auto values = snapshot_fields(r.snapshots[k]);
    for (std::size_t i = 0; i < values.size(); ++i)
      std::copy_n(columns[i].begin() + k * values[i].second.size(), values[i].second.size(), values[i].second.begin());
  }
  r.translational_temperature = f.doubles(g + "translational_temperature");
  r.rotational_temperature = f.doubles(g + "rotational_temperature");
  r.box_height = f.doubles(g + "box_height");
  for (std::size_t size : {r.snapshots.size(), r.translational_temperature.size(), r.rotational_temperature.size(),
                           r.box_height.size()})
    if (size != samples) throw std::runtime_error(where + "the microstructure records do not fit the time series");
  const std::vector<std::uint64_t> radial_sample = f.uint64s(g + "radial_sample");
  r.radial_sample.assign(radial_sample.begin(), radial_sample.end());
  r.contact_g = f.doubles(g + "contact_g");
  if (r.contact_g.size() != r.radial_sample.size())
    throw std::runtime_error(where + "the radial distribution records differ in length");
  r.radial_g.resize(r.radial_sample.size());
  read_rows(f, g + "radial_g", r.radial_g, [](auto& row) -> auto& { return row; }, r.radial_bins);
  r.polar.resize(samples);
  for (const auto& [name, column] : polar_columns)
    read_rows(f, g + "polar/" + name, r.polar, member(column), polar_bins);
  r.profiles.resize(samples);
  for (const auto& [name, column] : profile_columns)
    read_rows(f, g + "profiles/" + name, r.profiles, member(column), velocity_profile_bins);
  for (const auto& [name, scalar] : profile_scalars) read_column(f, g + "profiles/" + name, r.profiles, scalar);
  read_column(f, g + "profiles/shear_banded", r.profiles, &hom::VelocityProfile::shear_banded);
  // Orientation densities come with the samples of non-spherical bodies only.
  const std::size_t oriented_samples = std::count_if(oriented.begin(), oriented.end(), [](auto n) { return n > 0; });
  for (const auto& [name, list] : angle_densities) {
    (r.*list).resize(oriented_samples);
    read_column(f, g + name + "/lower", r.*list, &hom::AngleDensity::lower);
    read_column(f, g + name + "/upper", r.*list, &hom::AngleDensity::upper);
    read_rows(f, g + name + "/density", r.*list, member(&hom::AngleDensity::density), orientation_bins);
  }
  read_fields(f, g + "fields/", samples, where, r);
  return r;
}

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
      if (!st.scale.empty()) f.write("/rigid/scale", st.scale, "1");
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
    if (st.candidates) {
      const dem::CapsuleCandidates::State& c = *st.candidates;
      f.write("/candidates/row_begin", c.row_begin);
      f.write("/candidates/pair", c.pair);
      write_vectors(f, "/candidates/axis_at_build", c.axis_at_build);
      write_vectors(f, "/candidates/displacement_at_build", c.displacement_at_build);
      f.write("/candidates/strain_at_build", c.strain_at_build, "1");
      f.write("/candidates/height_at_build", c.height_at_build, "m");
      f.write("/candidates/builds", std::vector<std::uint64_t>{c.list_builds, c.builds, c.stale ? 1u : 0u});
    }
    if (st.margins) {
      write_vectors(f, "/margins/offset", st.margins->offset);
      f.write("/margins/limit", st.margins->limit, "m");
      f.write("/margins/turn", st.margins->turn, "m");
    }

    f.write("/run/steps", std::vector<std::uint64_t>{st.steps});
    f.write("/run/initial_box_height", st.initial_box_height, "m");
    f.write("/run/max_overlap", st.max_overlap, "diameters");
    f.write("/run/max_approach_speed", st.max_approach_speed, "m/s");
    f.write("/run/unresolved_contacts", std::vector<std::uint64_t>{st.unresolved_contacts});
    if (st.first_unresolved) write_narrow_phase_failure(f, "/run/first_unresolved", *st.first_unresolved);
    f.write("/run/wall_time", st.wall_time, "s");
    write_tensors(f, "/run/stress_kinetic", st.stress_kinetic);
    write_tensors(f, "/run/stress_collisional", st.stress_collisional);
    for (const auto& [name, column] : series_columns) f.write(std::string("/run/series/") + name, st.series.*column);
    write_microstructure(f, st.microstructure);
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
  }, /*checksummed=*/true);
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
    if (f.exists("/rigid/scale")) {  // bodies of several sizes; older checkpoints hold one size
      st.scale = f.doubles("/rigid/scale");
      if (st.scale.size() != n) throw std::runtime_error(where + "/rigid/scale does not hold one scale per body");
    }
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
  // Indices are used without bounds checks in the pair loop: a damaged list must stop here.
  if (nl.row_begin.front() != 0 || !std::is_sorted(nl.row_begin.begin(), nl.row_begin.end()) ||
      nl.row_begin.back() != nl.neighbor.size() ||
      std::any_of(nl.neighbor.begin(), nl.neighbor.end(), [&](std::uint32_t j) { return j >= n; }))
    throw std::runtime_error(where + "the neighbour list holds indices outside the particles");

  // The rigid pair loop's candidates (capsule_candidates.h); a checkpoint without them (spheres, or
  // written before they existed) resumes with candidates rebuilt at once.
  if (f.exists("/candidates/pair")) {
    dem::CapsuleCandidates::State c;
    c.row_begin = f.uint32s("/candidates/row_begin");
    c.pair = f.uint32s("/candidates/pair");
    c.axis_at_build = vectors_of(f.doubles("/candidates/axis_at_build"), "candidate axes");
    c.displacement_at_build = vectors_of(f.doubles("/candidates/displacement_at_build"), "candidate displacements");
    c.strain_at_build = f.scalar("/candidates/strain_at_build");
    c.height_at_build = f.scalar("/candidates/height_at_build");
    const std::vector<std::uint64_t> counts = f.uint64s("/candidates/builds");
    if (counts.size() != 3) throw std::runtime_error(where + "bad candidate counters");
    c.list_builds = counts[0], c.builds = counts[1], c.stale = counts[2] != 0;
    st.candidates = std::move(c);
  }
  // The pairs the loop passes over (separation_margins.h); without them (older checkpoints) every
  // candidate is visited at the next step.
  if (f.exists("/margins/limit")) {
    dem::SeparationMargins::State m;
    m.offset = vectors_of(f.doubles("/margins/offset"), "margin offsets");
    m.limit = f.doubles("/margins/limit");
    m.turn = f.doubles("/margins/turn");
    if (m.offset.size() != m.limit.size() || !st.candidates || m.limit.size() != st.candidates->pair.size() ||
        m.turn.size() != n)
      throw std::runtime_error(where + "the separation margins do not fit the candidates");
    st.margins = std::move(m);
  }

  st.steps = steps[0];
  st.initial_box_height = f.scalar("/run/initial_box_height");
  st.max_overlap = f.scalar("/run/max_overlap");
  st.max_approach_speed = f.scalar("/run/max_approach_speed");
  st.unresolved_contacts = f.uint64s("/run/unresolved_contacts").at(0);
  st.first_unresolved = read_narrow_phase_failure(f, "/run/first_unresolved");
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
  st.microstructure = read_microstructure(f, samples, where);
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
