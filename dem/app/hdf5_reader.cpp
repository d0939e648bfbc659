#include "hdf5_reader.h"

#include <cstring>
#include <stdexcept>

namespace bagnold::app {

Hdf5Reader::Hdf5Reader(const std::string& path) : path_(path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  file_ = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot open " + path + " as an HDF5 file");
}

Hdf5Reader::~Hdf5Reader() {
  if (file_ >= 0) H5Fclose(file_);
}

bool Hdf5Reader::exists(const std::string& path) const {
  // Each link on the way must exist for H5Lexists to answer about the last one.
  for (std::size_t k = path.find('/', 1); ; k = path.find('/', k + 1)) {
    const std::string prefix = path.substr(0, k);
    if (H5Lexists(file_, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (k == std::string::npos) return true;
  }
}

void Hdf5Reader::read(const std::string& path, hid_t memory_type, std::size_t element_size,
                      std::vector<char>& out) const {
  const hid_t set = exists(path) ? H5Dopen2(file_, path.c_str(), H5P_DEFAULT) : -1;
  if (set < 0) throw std::runtime_error(path_ + ": no dataset " + path);
  const hid_t space = H5Dget_space(set);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  out.assign(std::size_t(n) * element_size, 0);
  const herr_t status = n > 0 ? H5Dread(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) : 0;
  H5Sclose(space);
  H5Dclose(set);
  if (status < 0) throw std::runtime_error(path_ + ": cannot read " + path + " (the file is damaged)");
}

template <class T>
std::vector<T> Hdf5Reader::read_as(const std::string& path, hid_t memory_type) const {
  std::vector<char> bytes;
  read(path, memory_type, sizeof(T), bytes);
  std::vector<T> values(bytes.size() / sizeof(T));
  if (!values.empty()) std::memcpy(values.data(), bytes.data(), bytes.size());
  return values;
}

std::vector<double> Hdf5Reader::doubles(const std::string& path) const { return read_as<double>(path, H5T_NATIVE_DOUBLE); }

std::vector<std::uint64_t> Hdf5Reader::uint64s(const std::string& path) const {
  return read_as<std::uint64_t>(path, H5T_NATIVE_UINT64);
}

std::vector<std::uint32_t> Hdf5Reader::uint32s(const std::string& path) const {
  return read_as<std::uint32_t>(path, H5T_NATIVE_UINT32);
}

double Hdf5Reader::scalar(const std::string& path) const {
  const std::vector<double> v = doubles(path);
  if (v.size() != 1) throw std::runtime_error(path_ + ": " + path + " is not a single number");
  return v[0];
}

std::string Hdf5Reader::string_attribute(const std::string& object_path, const std::string& name) const {
  const hid_t attr = H5Aexists_by_name(file_, object_path.c_str(), name.c_str(), H5P_DEFAULT) > 0
                         ? H5Aopen_by_name(file_, object_path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT)
                         : -1;
  if (attr < 0) throw std::runtime_error(path_ + ": no attribute " + name + " on " + object_path);
  const hid_t type = H5Aget_type(attr);
  const std::size_t size = H5Tget_class(type) == H5T_STRING && H5Tis_variable_str(type) <= 0 ? H5Tget_size(type) : 0;
  std::string value(size, '\0');
  const herr_t status = size > 0 ? H5Aread(attr, type, value.data()) : -1;
  H5Tclose(type);
  H5Aclose(attr);
  if (status < 0) throw std::runtime_error(path_ + ": attribute " + name + " on " + object_path + " is not a string");
  value.resize(std::strlen(value.c_str()));  // drop the null padding
  return value;
}

double Hdf5Reader::number_attribute(const std::string& object_path, const std::string& name) const {
  const hid_t attr = H5Aexists_by_name(file_, object_path.c_str(), name.c_str(), H5P_DEFAULT) > 0
                         ? H5Aopen_by_name(file_, object_path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT)
                         : -1;
  if (attr < 0) throw std::runtime_error(path_ + ": no attribute " + name + " on " + object_path);
  double value = 0.0;
  const hid_t space = H5Aget_space(attr);
  const bool scalar = H5Sget_simple_extent_npoints(space) == 1;
  H5Sclose(space);
  const herr_t status = scalar ? H5Aread(attr, H5T_NATIVE_DOUBLE, &value) : -1;
  H5Aclose(attr);
  if (status < 0) throw std::runtime_error(path_ + ": attribute " + name + " on " + object_path + " is not a number");
  return value;
}

}  // namespace bagnold::app
