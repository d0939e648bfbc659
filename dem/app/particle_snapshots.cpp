#include "particle_snapshots.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "bagnold/dem/rigid/body_shape.h"
#include "durable_file.h"
#include "hdf5_file.h"

namespace bagnold::app {

namespace fs = std::filesystem;

namespace {

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x, x.y, x.z});
  return out;
}

// The per-particle datasets of a snapshot file, in the order the XDMF lists them.
struct Column {
  const char* name;
  int components;            // 1 scalar, 3 vector, 4 quaternion
  const char* number_type;   // XDMF NumberType
  int precision;             // bytes
  bool rigid_only;
};
const Column columns[] = {
    {"velocity", 3, "Float", 8, false},        {"angular_velocity", 3, "Float", 8, false},
    {"force", 3, "Float", 8, false},           {"torque", 3, "Float", 8, false},
    {"radius", 1, "Float", 8, false},          {"diameter", 1, "Float", 8, false},
    {"tag", 1, "Int", 8, false},               {"type", 1, "UInt", 4, false},
    {"orientation", 4, "Float", 8, true},      {"axis", 3, "Float", 8, true},
    {"length", 1, "Float", 8, true}};

}  // namespace

std::string snapshot_file_name(std::size_t index) {
  char name[48];
  std::snprintf(name, sizeof name, "particles/%06zu.h5", index);
  return name;
}

ParticleSnapshotWriter::ParticleSnapshotWriter(fs::path folder, SnapshotShape shape, Provenance provenance,
                                               bool with_contacts)
    : folder_(std::move(folder)), shape_(std::move(shape)), provenance_(std::move(provenance)),
      with_contacts_(with_contacts) {
  fs::create_directories(folder_ / "particles");
}

void ParticleSnapshotWriter::write(const ShearCellState& state) {
  write_snapshot_file(state, state.snapshots.size() - 1);
  write_index(state);
  write_xdmf(state);
}

void ParticleSnapshotWriter::write_snapshot_file(const ShearCellState& st, std::size_t index) const {
  const fs::path path = folder_ / snapshot_file_name(index);
  const dem::ParticleStore& p = st.particles;
  const std::size_t n = p.size();
  write_hdf5_durably(path, [&](Hdf5File& f) {
    f.write_matrix("/position", flatten(p.position).data(), n, 3, "m");
    f.write_matrix("/velocity", flatten(p.velocity).data(), n, 3, "m/s");
    f.write_matrix("/angular_velocity", flatten(p.angular_velocity).data(), n, 3, "rad/s");
    f.write_matrix("/force", flatten(p.force).data(), n, 3, "N");
    f.write_matrix("/torque", flatten(p.torque).data(), n, 3, "N m");
    f.write("/radius", p.radius, "m");
    f.attribute("/radius", "definition", st.rigid() ? "bounding-sphere radius" : "sphere radius");
    // Rigid bodies of several sizes: each the shape scaled by its factor (RigidBodyStore::scale).
    std::vector<double> diameter(n, shape_.diameter), length(n, shape_.length);
    if (!st.rigid())
      for (std::size_t i = 0; i < n; ++i) diameter[i] = 2.0 * p.radius[i];
    for (std::size_t i = 0; i < st.scale.size(); ++i) diameter[i] *= st.scale[i], length[i] *= st.scale[i];
    f.write("/diameter", diameter, "m");
    f.write("/tag", p.tag);
    f.write("/type", p.type);
    f.write("/mass", p.mass, "kg");
    if (st.rigid()) {
      std::vector<double> q;
      std::vector<Vec3> axis;
      for (const dem::Quaternion& o : st.orientation) {
        q.insert(q.end(), {o.w, o.x, o.y, o.z});
        axis.push_back(dem::body_axis(o));
      }
      f.write_matrix("/orientation", q.data(), n, 4, "1");
      f.attribute("/orientation", "definition", "unit quaternion w, x, y, z rotating the body frame to the world");
      f.write_matrix("/axis", flatten(axis).data(), n, 3, "1");
      f.attribute("/axis", "definition", "symmetry axis (body e_z) in the world frame: rod axis or disk normal");
      f.write("/length", length, "m");
      if (!st.scale.empty()) f.write("/scale", st.scale, "1");
      f.write_matrix("/principal_moments", &st.principal_moments.x, 3, 1, "kg m^2");
      f.attribute("/principal_moments", "definition", "moments of inertia about the body axes x, y, z (z the symmetry axis)");
    } else {
      f.write("/moment_of_inertia", p.inertia, "kg m^2");
    }
    if (with_contacts_) write_contacts(f, st);
    const SnapshotRecord& r = st.snapshots[index];
    f.attribute("/", "step", double(r.step));
    f.attribute("/", "strain", r.strain);
    f.attribute("/", "time", r.time);
    f.write_matrix("/box_lengths", &st.box_lengths.x, 3, 1, "m");
    f.write("/box_offset", st.box_offset, "m");
    f.attribute("/", "shape", shape_.name);
    write_provenance(f, "bagnold shear-cell (particle snapshot)", provenance_);
  });
}

// /contacts/{tags, point, normal, force, branch_i, branch_j, branch}: one row per contact as the
// sampler takes it (homogenization/snapshot.h), the pair by its particles' tags; /contacts/count.
void ParticleSnapshotWriter::write_contacts(Hdf5File& f, const ShearCellState& st) const {
  const std::vector<homogenization::ContactSample>& contacts = st.snapshot_contacts;
  const std::size_t n = contacts.size();
  f.write("/contacts/count", double(n), "1");
  f.attribute("/contacts", "definition",
              "the contacts of the step the snapshot follows, with the forces that step applies (normal + "
              "tangential, on the particle of tags[:, 0] from that of tags[:, 1])");
  if (n == 0) return;
  std::vector<std::uint64_t> tags;
  std::vector<Vec3> point, normal, force, branch_i, branch_j, branch;
  for (const homogenization::ContactSample& c : contacts) {
    tags.insert(tags.end(), {st.particles.tag[c.i], st.particles.tag[c.j]});
    point.push_back(c.point);
    normal.push_back(c.normal);
    force.push_back(c.force);
    branch_i.push_back(c.branch_i);
    branch_j.push_back(c.branch_j);
    branch.push_back(c.branch);
  }
  f.write("/contacts/tags", tags);
  f.attribute("/contacts/tags", "shape", std::to_string(n) + " x 2: tags of i and j");
  f.write_matrix("/contacts/point", flatten(point).data(), n, 3, "m");
  f.write_matrix("/contacts/normal", flatten(normal).data(), n, 3, "1");
  f.attribute("/contacts/normal", "definition", "unit, from j to i");
  f.write_matrix("/contacts/force", flatten(force).data(), n, 3, "N");
  f.write_matrix("/contacts/branch_i", flatten(branch_i).data(), n, 3, "m");
  f.attribute("/contacts/branch_i", "definition", "contact point minus the centre of mass of i");
  f.write_matrix("/contacts/branch_j", flatten(branch_j).data(), n, 3, "m");
  f.attribute("/contacts/branch_j", "definition", "contact point minus the centre of mass of j (its nearest image)");
  f.write_matrix("/contacts/branch", flatten(branch).data(), n, 3, "m");
  f.attribute("/contacts/branch", "definition", "x_i - x_j through the nearest (Lees-Edwards) image");
}

void ParticleSnapshotWriter::write_index(const ShearCellState& st) const {
  const fs::path path = folder_ / "particles.h5";
  write_hdf5_durably(path, [&](Hdf5File& f) {
    std::vector<std::uint64_t> steps;
    std::vector<double> strains, times;
    for (std::size_t k = 0; k < st.snapshots.size(); ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "/snapshot_%06zu", k);
      f.external_link(name, snapshot_file_name(k), "/");
      steps.push_back(st.snapshots[k].step);
      strains.push_back(st.snapshots[k].strain);
      times.push_back(st.snapshots[k].time);
    }
    f.write("/step", steps);
    f.write("/strain", strains, "1");
    f.write("/time", times, "s");
    f.attribute("/", "shape", shape_.name);
    write_provenance(f, "bagnold shear-cell (particle snapshots)", provenance_);
  });
}

void ParticleSnapshotWriter::write_xdmf(const ShearCellState& st) const {
  const std::size_t n = st.particles.size();
  {
    std::ostringstream x;
    x.precision(17);
    x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n <Domain>\n"
      << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (std::size_t k = 0; k < st.snapshots.size(); ++k) {
      const std::string file = snapshot_file_name(k);
      const auto item = [&](int components, const char* type, int precision, const char* dataset) {
        std::ostringstream s;
        s << "<DataItem Dimensions=\"" << n;
        if (components > 1) s << " " << components;
        s << "\" NumberType=\"" << type << "\" Precision=\"" << precision << "\" Format=\"HDF\">" << file << ":/"
          << dataset << "</DataItem>";
        return s.str();
      };
      x << "   <Grid Name=\"step " << st.snapshots[k].step << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << st.snapshots[k].time << "\"/>\n"
        << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
        << "    <Geometry GeometryType=\"XYZ\">" << item(3, "Float", 8, "position") << "</Geometry>\n";
      for (const Column& c : columns) {
        if (c.rigid_only && !st.rigid()) continue;
        const char* kind = c.components == 1 ? "Scalar" : (c.components == 3 ? "Vector" : "Matrix");
        x << "    <Attribute Name=\"" << c.name << "\" AttributeType=\"" << kind << "\" Center=\"Node\">"
          << item(c.components, c.number_type, c.precision, c.name) << "</Attribute>\n";
      }
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
    write_text_durably(folder_ / "particles.xmf", x.str());  // a full disk leaves no .tmp behind
  }
}

}  // namespace bagnold::app
