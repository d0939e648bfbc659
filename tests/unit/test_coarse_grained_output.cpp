// Coarse-grained fields written to HDF5 and described by XDMF: every DataItem of the XDMF file
// names a dataset of the HDF5 file with the declared shape, the mesh's sizes, origin and spacing
// are the grid's (z, y, x order), and the values land on the right nodes and components.
#include "coarse_grained_output.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "../support/hdf5_reading.h"

namespace bagnold::app {
namespace {

namespace hom = homogenization;
using test::read_doubles;
using test::read_text_attribute;
using test::TemporaryFile;

// Fields of a known average on `cg`'s grid: density k at node k, sigma_xy = k, sigma_yx = 0.
hom::CoarseGrainedAverage known_fields(const hom::CoarseGraining& cg) {
  hom::CoarseGrainedSample s;
  for (std::size_t k = 0; k < cg.grid.nodes(); ++k) {
    s.density.push_back(double(k));
    s.momentum_density.push_back({double(k), 0, 0});
    s.momentum_flux.push_back(Eigen::Matrix3d::Zero());
    Eigen::Matrix3d contact = Eigen::Matrix3d::Zero();
    contact(0, 1) = double(k);
    s.contact_stress.push_back(contact);
  }
  s.about_mean_flow = true;
  const std::vector<hom::CoarseGrainedSample> window{s, s};
  return hom::average_coarse_grained(window, cg.grid);
}

std::vector<hsize_t> dataset_shape(hid_t file, const std::string& path) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  if (set < 0) return {};
  const hid_t space = H5Dget_space(set);
  std::vector<hsize_t> dims(std::size_t(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return dims;
}

std::vector<hsize_t> numbers(const std::string& text) {
  std::vector<hsize_t> n;
  std::istringstream in(text);
  for (hsize_t x; in >> x;) n.push_back(x);
  return n;
}

// Writes the fields and their XDMF file and checks each DataItem against the HDF5 file; returns
// the XDMF text.
std::string check_xdmf(const hom::CoarseGraining& cg, const std::string& mesh_dimensions) {
  const TemporaryFile h5(".h5"), xdmf(".xmf");
  {
    Hdf5File file(h5.path.string());
    write_coarse_grained_fields(file, known_fields(cg), cg);
    file.close();
  }
  write_coarse_grained_xdmf(xdmf.path.string(), h5.path.filename().string(), cg.grid);
  std::stringstream text;
  text << std::ifstream(xdmf.path).rdbuf();
  const std::string xml = text.str();
  EXPECT_NE(xml.find("<Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" + mesh_dimensions + "\"/>"),
            std::string::npos);
  const hid_t file = H5Fopen(h5.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(file, 0);
  const std::regex item("<DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"8\" Dimensions=\"([0-9 ]+)\">([^:<]+):([^<]+)</DataItem>");
  int items = 0;
  for (auto m = std::sregex_iterator(xml.begin(), xml.end(), item); m != std::sregex_iterator(); ++m, ++items) {
    SCOPED_TRACE((*m)[3].str());
    EXPECT_EQ((*m)[2].str(), h5.path.filename().string());
    const std::vector<hsize_t> declared = numbers((*m)[1].str());
    EXPECT_EQ(dataset_shape(file, (*m)[3].str()), declared);
    EXPECT_EQ(std::vector<hsize_t>(declared.begin(), declared.begin() + 3), numbers(mesh_dimensions));
  }
  EXPECT_EQ(items, 12);  // density, momentum density, velocity, the three stresses, each with its error
  H5Fclose(file);
  return xml;
}

TEST(CoarseGrainedOutput, XdmfOfALineNamesEveryDatasetWithItsShape) {
  const hom::CoarseGraining cg{.grid = {.axes = {{.axis = 1, .lower = 0, .upper = 4, .points = 8}}, .extent = 2.0},
                               .kernel = hom::CoarseGrainingKernel(hom::KernelShape::lucy, 0.5)};
  const std::string xml = check_xdmf(cg, "1 8 1");
  EXPECT_NE(xml.find("<DataItem Format=\"XML\" Dimensions=\"3\">0 0.25 0</DataItem>"), std::string::npos);
  EXPECT_NE(xml.find("<DataItem Format=\"XML\" Dimensions=\"3\">1 0.5 1</DataItem>"), std::string::npos);
}

TEST(CoarseGrainedOutput, XdmfOfAPlaneAndASpaceListSizesZFirst) {
  hom::CoarseGraining plane{.grid = {.axes = {{.axis = 0, .lower = 0, .upper = 4, .points = 4},
                                              {.axis = 1, .lower = -1, .upper = 2, .points = 3}}}};
  EXPECT_NE(check_xdmf(plane, "1 3 4").find("<DataItem Format=\"XML\" Dimensions=\"3\">0 -0.5 0.5</DataItem>"),
            std::string::npos);
  hom::CoarseGraining space{.grid = {.axes = {{.axis = 0, .points = 2}, {.axis = 1, .points = 3}, {.axis = 2, .points = 5}}}};
  check_xdmf(space, "5 3 2");
}

TEST(CoarseGrainedOutput, ValuesSitOnTheirNodesAndComponents) {
  const TemporaryFile h5(".h5");
  const hom::CoarseGraining cg{.grid = {.axes = {{.axis = 1, .lower = 0, .upper = 4, .points = 8}}},
                               .kernel = hom::CoarseGrainingKernel(hom::KernelShape::gaussian, 0.5),
                               .mean_flow = hom::SimpleShearFlow{}};
  {
    Hdf5File file(h5.path.string());
    write_coarse_grained_fields(file, known_fields(cg), cg);
    file.close();
  }
  const hid_t file = H5Fopen(h5.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const std::vector<double> contact = read_doubles(file, "/fields/contact_stress");
  ASSERT_EQ(contact.size(), 72u);
  EXPECT_EQ(contact[9 * 5 + 1], 5.0);  // node 5, sigma_xy
  EXPECT_EQ(contact[9 * 5 + 3], 0.0);  // node 5, sigma_yx
  EXPECT_EQ(read_doubles(file, "/fields/density")[7], 7.0);
  EXPECT_EQ(read_doubles(file, "/fields/density_stderr")[7], 0.0);  // two equal samples
  EXPECT_EQ(read_doubles(file, "/fields/stress_stderr")[7], 0.0);
  EXPECT_EQ(read_doubles(file, "/fields/position")[3 * 7 + 1], 3.75);  // node 7, y
  EXPECT_EQ(read_doubles(file, "/fields/velocity")[3 * 7], 1.0);
  EXPECT_EQ(read_text_attribute(file, "/fields/density", "unit"), "kg/m^3");
  EXPECT_EQ(read_text_attribute(file, "/fields", "kernel"), "gaussian");
  EXPECT_EQ(read_doubles(file, "/fields/stress")[9 * 5 + 1], 5.0);
  H5Fclose(file);
}

}  // namespace
}  // namespace bagnold::app
