#pragma once
// Reading back what a test wrote to an HDF5 file: datasets of doubles and text attributes by path,
// in a temporary file that is removed at the end.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

namespace bagnold::test {

// A file name of this test process in the temporary directory, removed at the end.
struct TemporaryFile {
  std::filesystem::path path;
  explicit TemporaryFile(const std::string& suffix)
      : path(std::filesystem::temp_directory_path() / ("bagnold_test_" + std::to_string(getpid()) + suffix)) {}
  ~TemporaryFile() { std::filesystem::remove(path); }
};

inline std::vector<double> read_doubles(hid_t file, const std::string& path) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(set, 0) << path;
  const hid_t space = H5Dget_space(set);
  std::vector<double> values(std::size_t(H5Sget_simple_extent_npoints(space)));
  H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Sclose(space);
  H5Dclose(set);
  return values;
}

inline std::string read_text_attribute(hid_t file, const std::string& path, const std::string& name) {
  const hid_t attr = H5Aopen_by_name(file, path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  EXPECT_GE(attr, 0) << path << " @" << name;
  const hid_t type = H5Aget_type(attr);
  std::string text(H5Tget_size(type), '\0');
  H5Aread(attr, type, text.data());
  H5Tclose(type);
  H5Aclose(attr);
  return text.substr(0, text.find('\0'));
}

}  // namespace bagnold::test
