#include "saved_snapshot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "hdf5_reader.h"

namespace bagnold::app {

namespace fs = std::filesystem;
namespace hom = homogenization;

namespace {

std::vector<dem::Vec3> vectors(const Hdf5Reader& r, const std::string& path, std::size_t n, const fs::path& file) {
  const std::vector<double> v = r.doubles(path);
  if (v.size() != 3 * n) throw std::runtime_error(file.string() + ": " + path + " does not hold " + std::to_string(n) + " x 3 values");
  std::vector<dem::Vec3> out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = {v[3 * k], v[3 * k + 1], v[3 * k + 2]};
  return out;
}

// A step or a count stored as a double (an attribute, a scalar dataset), checked before it is
// converted: a NaN, negative, fractional or huge value in the file would be an undefined conversion,
// or would size the arrays read after it. Below 2^53, where a double holds every whole number.
std::uint64_t whole_number(double value, const std::string& what, const fs::path& file) {
  if (!(value >= 0.0 && value < 0x1p53 && value == std::floor(value)))
    throw std::runtime_error(file.string() + ": " + what + " = " + std::to_string(value) +
                             " is not a whole number in [0, 2^53)");
  return std::uint64_t(value);
}

// The shape kind the homogenization describes each snapshot shape by (engine_particle_samples.h):
// glued-sphere rods by their hull, a spherocylinder; superquadrics by a cylinder.
hom::ShapeKind shape_kind(const std::string& shape, const fs::path& file) {
  if (shape == "sphere") return hom::ShapeKind::sphere;
  if (shape == "spherocylinder" || shape == "glued spheres") return hom::ShapeKind::spherocylinder;
  if (shape == "cylinder" || shape == "superquadric") return hom::ShapeKind::cylinder;
  throw std::runtime_error(file.string() + ": unknown particle shape \"" + shape + "\"");
}

}  // namespace

dem::LeesEdwardsBox SavedSnapshot::box(double shear_rate) const {
  dem::LeesEdwardsBox b(box_lengths, shear_rate);
  b.set_offset_and_strain(box_offset, strain);
  return b;
}

SavedSnapshot read_saved_snapshot(const fs::path& file) {
  const Hdf5Reader r(file.string());
  SavedSnapshot s;
  s.file = file;
  s.shape = r.string_attribute("/", "shape");
  s.parameters = r.string_attribute("/", "parameters");
  s.step = whole_number(r.number_attribute("/", "step"), "the step attribute", file);
  s.strain = r.number_attribute("/", "strain");
  s.time = r.number_attribute("/", "time");
  const std::vector<double> box = r.doubles("/box_lengths");
  if (box.size() != 3) throw std::runtime_error(file.string() + ": /box_lengths does not hold 3 values");
  s.box_lengths = {box[0], box[1], box[2]};
  s.box_offset = r.scalar("/box_offset");

  const hom::ShapeKind kind = shape_kind(s.shape, file);
  s.radius = r.doubles("/radius");
  const std::size_t n = s.radius.size();
  const std::vector<dem::Vec3> position = vectors(r, "/position", n, file), velocity = vectors(r, "/velocity", n, file),
                               spin = vectors(r, "/angular_velocity", n, file);
  const std::vector<double> mass = r.doubles("/mass");
  const bool sphere = kind == hom::ShapeKind::sphere;
  const std::vector<double> inertia = sphere ? r.doubles("/moment_of_inertia") : r.doubles("/principal_moments");
  std::vector<dem::Vec3> axis;
  std::vector<double> diameter, length;
  if (!sphere) {
    axis = vectors(r, "/axis", n, file);
    diameter = r.doubles("/diameter");
    length = r.doubles("/length");
    if (r.exists("/scale")) s.scale = r.doubles("/scale");
  }
  if (mass.size() != n || inertia.size() != (sphere ? n : 3) || (!sphere && (diameter.size() != n || length.size() != n)) ||
      !(s.scale.empty() || s.scale.size() == n))
    throw std::runtime_error(file.string() + ": particle columns of different lengths");
  s.particles.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    hom::ParticleSample& p = s.particles[k];
    p.position = position[k];
    p.velocity = velocity[k];
    p.angular_velocity = spin[k];
    p.mass = mass[k];
    p.shape = kind;
    if (sphere) {
      p.axial_inertia = p.transverse_inertia = inertia[k];
      p.length = p.diameter = 2.0 * s.radius[k];
    } else {
      p.axis = axis[k];
      const double s5 = s.scale.empty() ? 1.0 : std::pow(s.scale[k], 5);  // the moments are of scale 1
      p.axial_inertia = s5 * inertia[2];
      p.transverse_inertia = s5 * inertia[0];
      p.diameter = diameter[k];
      p.length = length[k];
    }
  }

  s.has_contacts = r.exists("/contacts/count");
  const std::size_t contacts = s.has_contacts ? whole_number(r.scalar("/contacts/count"), "/contacts/count", file) : 0;
  if (contacts == 0) return s;
  const std::vector<std::uint64_t> tag = r.uint64s("/tag"), pair = r.uint64s("/contacts/tags");
  if (tag.size() != n || pair.size() != 2 * contacts)
    throw std::runtime_error(file.string() + ": /tag or /contacts/tags of the wrong length");
  std::unordered_map<std::uint64_t, std::size_t> index;
  for (std::size_t k = 0; k < n; ++k) index[tag[k]] = k;
  const auto particle = [&](std::uint64_t t) {
    const auto it = index.find(t);
    if (it == index.end()) throw std::runtime_error(file.string() + ": a contact names tag " + std::to_string(t) + ", which no particle has");
    return it->second;
  };
  const auto column = [&](const char* name) { return vectors(r, std::string("/contacts/") + name, contacts, file); };
  const std::vector<dem::Vec3> point = column("point"), normal = column("normal"), force = column("force"),
                               branch_i = column("branch_i"), branch_j = column("branch_j"), branch = column("branch");
  s.contacts.resize(contacts);
  for (std::size_t c = 0; c < contacts; ++c) {
    hom::ContactSample& x = s.contacts[c];
    x.i = particle(pair[2 * c]);
    x.j = particle(pair[2 * c + 1]);
    x.point = point[c];
    x.normal = normal[c];
    x.force = force[c];
    x.branch_i = branch_i[c];
    x.branch_j = branch_j[c];
    x.branch = branch[c];
  }
  return s;
}

std::vector<fs::path> saved_snapshot_files(const fs::path& source) {
  if (!fs::exists(source)) throw std::runtime_error(source.string() + ": no such file or folder");
  fs::path folder;
  if (fs::is_directory(source))
    folder = source / "particles";
  else if (source.filename() == "particles.h5")
    folder = source.parent_path() / "particles";
  else
    return {source};
  std::vector<fs::path> files;
  if (fs::is_directory(folder))
    for (const fs::directory_entry& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".h5") files.push_back(e.path());
  if (files.empty()) throw std::runtime_error(source.string() + ": no particle snapshots (" + folder.string() + "/*.h5)");
  std::sort(files.begin(), files.end());  // NNNNNN.h5: the order they were written in
  return files;
}

}  // namespace bagnold::app
