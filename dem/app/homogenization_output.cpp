#include "homogenization_output.h"

#include <array>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace bagnold::app {

namespace hom = homogenization;

namespace {

void describe(Hdf5File& f, const std::string& path, const std::string& definition) {
  f.attribute(path, "definition", definition);
}

void write_tensor(Hdf5File& f, const std::string& name, const hom::SteadyTensor& t, const std::string& definition) {
  const std::string path = "/summary/" + name;
  // Eigen stores column-major; the file holds rows i, columns j.
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> mean = t.mean, error = t.standard_error;
  f.write_matrix(path, mean.data(), 3, 3, "1");
  describe(f, path, definition);
  f.write_matrix(path + "_stderr", error.data(), 3, 3, "1");
  describe(f, path + "_stderr", "standard error of each component of " + name + " by blocking");
}

void write_anisotropies(Hdf5File& f, const std::array<hom::SteadyAnisotropy, 5>& a) {
  const std::string components = "a_c a_n a_t a_ln a_lt";
  const auto write_part = [&](const std::string& name, hom::SteadyMean hom::SteadyAnisotropy::*part,
                              const std::string& unit, const std::string& definition) {
    std::vector<double> mean, error;
    for (const hom::SteadyAnisotropy& x : a) {
      mean.push_back((x.*part).mean);
      error.push_back((x.*part).standard_error);
    }
    f.write("/summary/" + name, mean, unit);
    describe(f, "/summary/" + name, definition);
    f.attribute("/summary/" + name, "components", components);
    f.write("/summary/" + name + "_stderr", error, unit);
    f.attribute("/summary/" + name + "_stderr", "components", components);
  };
  write_part("anisotropies", &hom::SteadyAnisotropy::magnitude, "1",
             "second-order Fourier anisotropies in the flow-gradient plane (Azema & Radjai 2010): contacts "
             "P = [1 + a_c cos 2(t - t_c)]/pi, <f_n> ~ 1 + a_n cos 2(t - t_n), <f_t> ~ -a_t sin 2(t - t_t), "
             "<l_n> ~ 1 + a_ln cos 2(t - t_ln), <l_t> ~ -a_lt sin 2(t - t_lt)");
  write_part("anisotropy_directions", &hom::SteadyAnisotropy::direction, "rad",
             "principal directions t_c, t_n, t_t, t_ln, t_lt of the anisotropies, angle to the flow direction x");
}

}  // namespace

void write_steady_mean(Hdf5File& f, const std::string& name, const hom::SteadyMean& m, const std::string& unit,
                       const std::string& definition) {
  const std::string path = "/summary/" + name;
  f.write(path, m.mean, unit);
  describe(f, path, definition);
  f.attribute(path, "effective_samples", m.effective_samples);
  f.write(path + "_stderr", m.standard_error, unit);
  describe(f, path + "_stderr", "standard error of " + name + " by blocking");
}

void write_microstructure_summary(Hdf5File& f, const hom::MicrostructureSummary& m) {
  write_steady_mean(f, "order_parameter", m.order_parameter, "1",
             "S, largest eigenvalue of Q = <3/2 u u - 1/2 I> over the particles' symmetry axes u (NaN for spheres)");
  write_steady_mean(f, "director_angle", m.director_angle, "rad",
             "angle of the director's projection on the flow-gradient plane to the flow direction x");
  f.write("/summary/director", std::vector<double>{m.director.x(), m.director.y(), m.director.z()}, "1");
  describe(f, "/summary/director",
           "unit principal axis of the time-averaged order tensor Q (sign arbitrary; NaN for spheres)");
  write_steady_mean(f, "A_eff", m.effective_projected_area, "1",
             "mean projected area on the plane normal to the flow, over that of the equal-volume sphere (1 for spheres)");
  write_steady_mean(f, "coordination_number", m.coordination_number, "1", "Z = 2 N_contacts / N_particles");
  write_steady_mean(f, "rattler_fraction", m.rattler_fraction, "1",
             "fraction of rattlers: fewer than 2 contacts (frictional) or 4 (frictionless), removed until none is left");
  write_steady_mean(f, "network_coordination_number", m.network_coordination_number, "1",
             "Z of the load-bearing network, rattlers removed");
  write_tensor(f, "fabric", m.contact_fabric, "contact-normal fabric <n n>, trace 1");
  write_tensor(f, "branch_fabric", m.branch_fabric, "fabric <l l / |l|^2> of the centre-to-centre branch directions, trace 1");
  write_anisotropies(f, m.anisotropies);
  f.write("/summary/averaging_window",
          std::vector<double>{double(m.first_steady_snapshot), double(m.snapshots), m.steady ? 1.0 : 0.0}, "1");
  describe(f, "/summary/averaging_window",
           "first averaged snapshot (after the transients found by MSER-5), number of snapshots, steady state "
           "reached (1) or not (0); each mean's effective_samples attribute: the independent snapshots it is worth");
}

void write_contact_distributions(Hdf5File& f, const hom::PolarDistributions& d) {
  struct Column {
    const char* name;
    std::vector<double> hom::PolarDistributions::*values;
    const char* unit;
    const char* definition;
  };
  const Column columns[] = {
      {"angle", &hom::PolarDistributions::angle, "rad",
       "bin centres of the contact normal's angle to x in the flow-gradient plane, [0, pi)"},
      {"contact_density", &hom::PolarDistributions::contact_density, "1/rad",
       "P(theta), probability density of contact normal angles"},
      {"mean_normal_force", &hom::PolarDistributions::mean_normal_force, "N",
       "<f_n>(theta), in-plane normal force averaged over the bin's contacts"},
      {"mean_tangential_force", &hom::PolarDistributions::mean_tangential_force, "N",
       "<f_t>(theta), in-plane tangential force, t = n turned by +pi/2"},
      {"mean_normal_branch", &hom::PolarDistributions::mean_normal_branch, "m",
       "<l_n>(theta), normal component of the centre-to-centre branch"},
      {"mean_tangential_branch", &hom::PolarDistributions::mean_tangential_branch, "m",
       "<l_t>(theta), tangential component of the branch"}};
  for (const Column& c : columns) {
    const std::string path = std::string("/distributions/contacts/") + c.name;
    f.write(path, d.*c.values, c.unit);
    describe(f, path, c.definition);
  }
}

void write_orientation_distributions(Hdf5File& f, const hom::AngleDensity& flow_plane_angle,
                                     const hom::AngleDensity& flow_polar_angle) {
  const auto write_density = [&f](const std::string& name, const hom::AngleDensity& d, const std::string& definition) {
    const std::string g = "/distributions/orientation/" + name + "/";
    std::vector<double> centres;
    for (std::size_t k = 0; k < d.density.size(); ++k) centres.push_back(d.lower + (double(k) + 0.5) * d.bin_width());
    f.write(g + "angle", centres, "rad");
    f.write(g + "density", d.density, "1/rad");
    describe(f, g + "density", definition);
  };
  write_density("flow_plane_angle", flow_plane_angle,
                "density of the angle of the axes' projection on the flow-gradient plane to x, [-pi/2, pi/2)");
  write_density("flow_polar_angle", flow_polar_angle, "density of the angle between the axes and x, [0, pi/2]");
}

void write_radial_distribution(Hdf5File& f, const hom::RadialDistribution& d) {
  f.write("/distributions/radial/r", d.r, "m");
  f.write("/distributions/radial/g", d.g, "1");
  describe(f, "/distributions/radial/g", "pairs per shell over those of an ideal gas at the same density");
}

void write_velocity_profile(Hdf5File& f, const hom::VelocityProfile& p) {
  const std::string g = "/distributions/velocity_profile/";
  f.write(g + "y", p.y, "m");
  describe(f, g + "y", "mass-weighted mean height of each bin's particles");
  f.write(g + "mean_velocity_x", p.mean_velocity_x, "m/s");
  f.write(g + "particle_count", p.particle_count, "1");
  f.attribute(g + "mean_velocity_x", "fitted_shear_rate", p.fitted_shear_rate);
  f.attribute(g + "mean_velocity_x", "relative_deviation", p.relative_deviation);
  f.attribute(g + "mean_velocity_x", "shear_banded", p.shear_banded ? 1.0 : 0.0);
  describe(f, g + "mean_velocity_x",
           "mean v_x per bin; relative_deviation = max |v - line| / |fitted shear rate * height|");
}

namespace {
// Rows of fixed-size Eigen objects as a row-major table.
template <class Fixed>
std::vector<double> table(const std::vector<Fixed>& rows) {
  std::vector<double> t;
  for (const Fixed& x : rows)
    for (int i = 0; i < x.rows(); ++i)
      for (int j = 0; j < x.cols(); ++j) t.push_back(x(i, j));
  return t;
}

}  // namespace

void write_coarse_grained_fields(Hdf5File& f, const hom::CoarseGrainedFields& c, const hom::CoarseGrainingGrid& grid) {
  const std::size_t n = c.position.size();
  f.write_matrix("/fields/position", table(c.position).data(), n, 3, "m");
  describe(f, "/fields/position", "grid nodes, first grid axis fastest (0 along the directions averaged over)");
  f.attribute("/fields/position", "kernel_width", grid.kernel_width);
  f.write("/fields/density", c.density, "kg/m^3");
  f.write_matrix("/fields/momentum_density", table(c.momentum_density).data(), n, 3, "kg/(m^2 s)");
  f.write_matrix("/fields/velocity", table(c.velocity).data(), n, 3, "m/s");
  f.write_matrix("/fields/kinetic_stress", table(c.kinetic_stress).data(), n, 9, "Pa");
  f.write_matrix("/fields/contact_stress", table(c.contact_stress).data(), n, 9, "Pa");
  describe(f, "/fields/density", "Gaussian coarse graining (Weinhart et al. 2012), standard deviation kernel_width");
  describe(f, "/fields/kinetic_stress", "sum m v' v' phi about the local velocity, rows sigma_i0..i2, compressive positive");
  describe(f, "/fields/contact_stress", "sum f (x) l times phi integrated along the branch, compressive positive");
}

void write_coarse_grained_xdmf(const std::string& xdmf_path, const std::string& h5, const hom::CoarseGrainingGrid& grid) {
  // A CoRectMesh lists its sizes, origin and spacing in z, y, x order; the fields vary along one.
  std::array<std::size_t, 3> size{1, 1, 1};
  std::array<double, 3> origin{0, 0, 0}, spacing{1, 1, 1};
  for (const hom::GridAxis& a : grid.axes) {
    const int slot = 2 - a.axis;
    size[slot] = a.points;
    origin[slot] = a.lower + 0.5 * a.spacing();
    spacing[slot] = a.spacing();
  }
  const std::string dims =
      std::to_string(size[0]) + " " + std::to_string(size[1]) + " " + std::to_string(size[2]);
  std::ofstream x(xdmf_path);
  if (!x) throw std::runtime_error("cannot write " + xdmf_path);
  x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n<Grid Name=\"coarse_grained\" GridType=\"Uniform\">\n"
    << "<Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << dims << "\"/>\n"
    << "<Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
    << "<DataItem Format=\"XML\" Dimensions=\"3\">" << origin[0] << " " << origin[1] << " " << origin[2] << "</DataItem>\n"
    << "<DataItem Format=\"XML\" Dimensions=\"3\">" << spacing[0] << " " << spacing[1] << " " << spacing[2]
    << "</DataItem>\n</Geometry>\n";
  const auto attribute = [&](const std::string& name, const std::string& type, int components) {
    x << "<Attribute Name=\"" << name << "\" AttributeType=\"" << type << "\" Center=\"Node\">\n"
      << "<DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"" << dims;
    if (components > 1) x << ' ' << components;
    x << "\">" << h5 << ":/fields/" << name << "</DataItem>\n</Attribute>\n";
  };
  attribute("density", "Scalar", 1);
  attribute("momentum_density", "Vector", 3);
  attribute("velocity", "Vector", 3);
  attribute("kinetic_stress", "Tensor", 9);
  attribute("contact_stress", "Tensor", 9);
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
}

}  // namespace bagnold::app
