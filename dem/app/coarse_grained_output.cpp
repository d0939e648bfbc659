#include "coarse_grained_output.h"

#include "durable_file.h"

#include <sstream>
#include <stdexcept>
#include <vector>

namespace bagnold::app {

namespace hom = homogenization;

std::array<std::size_t, 3> mesh_shape(const hom::CoarseGrainingGrid& grid) {
  std::array<std::size_t, 3> shape{1, 1, 1};
  for (const hom::GridAxis& a : grid.axes) shape[std::size_t(2 - a.axis)] = a.points;
  return shape;
}

namespace {

// What is written: name, components, unit, definition.
struct FieldKind {
  const char* name;
  int components;
  const char* unit;
  const char* definition;
};

constexpr FieldKind field_kinds[] = {
    {"density", 1, "kg/m^3", "sum m phi: mass density"},
    {"momentum_density", 3, "kg/(m^2 s)", "sum m v phi (Lees-Edwards images with their velocity jump)"},
    {"velocity", 3, "m/s", "time-averaged momentum density / time-averaged density (mass-weighted)"},
    {"kinetic_stress", 9, "Pa",
     "sum m v' v' phi, compressive positive, row-major sigma_ij; v' about the mean flow (attribute mean_flow) or "
     "about the window's local velocity"},
    {"contact_stress", 9, "Pa",
     "sum f (x) l times phi integrated along j's centre -> contact point -> i's centre, compressive positive, "
     "row-major sigma_ij"},
    {"stress", 9, "Pa", "kinetic_stress + contact_stress"},
};

void put_tensor(const Eigen::Matrix3d& t, std::vector<double>& v) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) v.push_back(t(i, j));
}

std::vector<double> flatten_tensors(const std::vector<Eigen::Matrix3d>& tensors) {
  std::vector<double> v;
  for (const Eigen::Matrix3d& t : tensors) put_tensor(t, v);
  return v;
}

// The values of one field at every node, flattened (node fastest over components).
std::vector<double> flatten(const hom::CoarseGrainedFields& f, const std::string& name) {
  std::vector<double> v;
  const std::size_t nodes = f.density.size();
  for (std::size_t k = 0; k < nodes; ++k) {
    if (name == "density") v.push_back(f.density[k]);
    const auto put_vector = [&](const Eigen::Vector3d& x) { v.insert(v.end(), {x(0), x(1), x(2)}); };
    if (name == "position") put_vector(f.position[k]);
    if (name == "momentum_density") put_vector(f.momentum_density[k]);
    if (name == "velocity") put_vector(f.velocity[k]);
    if (name == "kinetic_stress") put_tensor(f.kinetic_stress[k], v);
    if (name == "contact_stress") put_tensor(f.contact_stress[k], v);
    if (name == "stress") put_tensor(f.kinetic_stress[k] + f.contact_stress[k], v);
  }
  return v;
}

std::vector<std::size_t> shape_of(const hom::CoarseGrainingGrid& grid, int components) {
  const std::array<std::size_t, 3> mesh = mesh_shape(grid);
  std::vector<std::size_t> shape(mesh.begin(), mesh.end());
  if (components > 1) shape.push_back(std::size_t(components));
  return shape;
}

const char* axis_name(int axis) { return axis == 0 ? "x" : (axis == 1 ? "y" : "z"); }

}  // namespace

void write_coarse_grained_fields(Hdf5File& f, const hom::CoarseGrainedAverage& a, const hom::CoarseGraining& cg,
                                 const std::string& group) {
  const hom::CoarseGrainingGrid& grid = cg.grid;
  const std::string g = group + "/";
  f.write_array(g + "position", flatten(a.mean, "position").data(), shape_of(grid, 3), "m");
  f.attribute(g + "position", "definition", "node (cell centre); 0 along the directions averaged over");
  for (const FieldKind& kind : field_kinds) {
    const std::string path = g + kind.name;
    f.write_array(path, flatten(a.mean, kind.name).data(), shape_of(grid, kind.components), kind.unit);
    f.attribute(path, "definition", std::string(kind.definition) + "; each node the average over its cell");
    const bool total = std::string(kind.name) == "stress";
    f.write_array(path + "_stderr", total ? flatten_tensors(a.stress_standard_error).data() : flatten(a.standard_error, kind.name).data(),
                  shape_of(grid, kind.components), kind.unit);
    f.attribute(path + "_stderr", "definition",
                std::string("standard error of ") + kind.name + " by blocking of each node's series" +
                    (total ? " of kinetic + contact stress (so it carries their covariance)" : ""));
  }
  std::string axes;
  for (const hom::GridAxis& axis : grid.axes) axes += std::string(axes.empty() ? "" : " ") + axis_name(axis.axis);
  f.attribute(group, "definition",
              "coarse-grained fields (Goldhirsch 2010, Weinhart et al. 2012): kernel phi, the product over the grid "
              "axes of a 1D kernel of width kernel_width, spread over the directions averaged out; time-averaged "
              "over the averaging window");
  f.attribute(group, "grid_axes", axes);
  f.attribute(group, "kernel", std::string(cg.kernel.name()));
  f.attribute(group, "kernel_width", cg.kernel.width());
  f.attribute(group, "kernel_cutoff", cg.kernel.cutoff());
  f.attribute(group, "averaged_extent", grid.extent);
  f.attribute(group, "mean_flow", cg.mean_flow ? "simple shear u = shear_rate (y - y_at_rest) e_x" : "none");
  f.attribute(group, "samples", double(a.samples));
  f.attribute(group, "effective_samples", a.effective_samples);
}

void write_coarse_grained_xdmf(const std::string& xdmf_path, const std::string& h5, const hom::CoarseGrainingGrid& grid,
                               const std::string& group) {
  // A CoRectMesh lists its sizes, origin and spacing in z, y, x order.
  const std::array<std::size_t, 3> size = mesh_shape(grid);
  std::array<double, 3> origin{0, 0, 0}, spacing{1, 1, 1};
  for (const hom::GridAxis& a : grid.axes) {
    const std::size_t slot = std::size_t(2 - a.axis);
    origin[slot] = a.lower + 0.5 * a.spacing();
    spacing[slot] = a.spacing();
  }
  const std::string dims = std::to_string(size[0]) + " " + std::to_string(size[1]) + " " + std::to_string(size[2]);
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n<Grid Name=\"coarse_grained\" GridType=\"Uniform\">\n"
    << "<Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << dims << "\"/>\n"
    << "<Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
    << "<DataItem Format=\"XML\" Dimensions=\"3\">" << origin[0] << " " << origin[1] << " " << origin[2] << "</DataItem>\n"
    << "<DataItem Format=\"XML\" Dimensions=\"3\">" << spacing[0] << " " << spacing[1] << " " << spacing[2]
    << "</DataItem>\n</Geometry>\n";
  const auto attribute = [&](const std::string& name, int components) {
    const char* type = components == 1 ? "Scalar" : (components == 3 ? "Vector" : "Tensor");
    x << "<Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\"Node\">\n"
      << "<DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"" << dims;
    if (components > 1) x << ' ' << components;
    x << "\">" << h5 << ":" << group << "/" << name << "</DataItem>\n</Attribute>\n";
  };
  for (const FieldKind& kind : field_kinds) {
    attribute(kind.name, kind.components);
    attribute(std::string(kind.name) + "_stderr", kind.components);
  }
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
  write_text_durably(xdmf_path, x.str());  // atomic; a full disk leaves no half-written sidecar
}

}  // namespace bagnold::app
