#include "sweep_table_reader.h"

#include <hdf5.h>

#include <algorithm>
#include <cctype>
#include <vector>

namespace bagnold::app {

using fitting::DataTable;
using fitting::FitInputError;

namespace {

// Closes an HDF5 handle on scope exit.
struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Handle() {
    if (id >= 0) close(id);
  }
};

// A string attribute (fixed or variable length); empty when absent or not a string.
std::string string_attribute(hid_t object, const char* name) {
  if (H5Aexists(object, name) <= 0) return "";
  Handle attr{H5Aopen(object, name, H5P_DEFAULT), H5Aclose};
  if (attr.id < 0) return "";
  Handle type{H5Aget_type(attr.id), H5Tclose};
  if (H5Tget_class(type.id) != H5T_STRING) return "";
  if (H5Tis_variable_str(type.id) > 0) {
    Handle mem{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(mem.id, H5T_VARIABLE);
    char* value = nullptr;
    if (H5Aread(attr.id, mem.id, &value) < 0 || !value) return "";
    std::string out(value);
    H5free_memory(value);
    return out;
  }
  const std::size_t size = H5Tget_size(type.id);
  std::vector<char> buffer(size + 1, '\0');
  Handle mem{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(mem.id, size + 1);
  H5Tset_strpad(mem.id, H5T_STR_NULLTERM);
  if (H5Aread(attr.id, mem.id, buffer.data()) < 0) return "";
  return std::string(buffer.data());
}

struct Collector {
  std::vector<std::string> names;
};

herr_t collect(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<Collector*>(data)->names.emplace_back(name);
  return 0;
}

}  // namespace

DataTable read_sweep_hdf5(const std::filesystem::path& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string file_name = path.string();
  if (!std::filesystem::exists(path)) throw FitInputError(file_name + ": the sweep file does not exist");
  Handle file{H5Fopen(file_name.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) throw FitInputError(file_name + ": cannot open as an HDF5 file");
  if (H5Lexists(file.id, "/points", H5P_DEFAULT) <= 0)
    throw FitInputError(file_name + ": no group /points (is this a sweep table written by bagnold sweep?)");
  Handle group{H5Gopen2(file.id, "/points", H5P_DEFAULT), H5Gclose};
  if (group.id < 0) throw FitInputError(file_name + ": /points is not a group");

  Collector c;
  H5Literate(group.id, H5_INDEX_NAME, H5_ITER_NATIVE, nullptr, collect, &c);
  DataTable table;
  for (const std::string& name : c.names) {
    const std::string where = file_name + ": /points/" + name;
    Handle set{H5Dopen2(group.id, name.c_str(), H5P_DEFAULT), H5Dclose};
    if (set.id < 0) throw FitInputError(where + " is not a dataset");
    Handle type{H5Dget_type(set.id), H5Tclose};
    const H5T_class_t type_class = H5Tget_class(type.id);
    Handle space{H5Dget_space(set.id), H5Sclose};
    // A text column (the error message of a failed point) or a non-vector is kept out of the
    // numeric table; asking for it names the reason.
    if (type_class != H5T_FLOAT && type_class != H5T_INTEGER) {
      table.non_numeric[name] = where + " is not numeric";
      continue;
    }
    if (H5Sget_simple_extent_ndims(space.id) != 1) {
      table.non_numeric[name] = where + " is not one-dimensional";
      continue;
    }
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space.id, &n, nullptr);
    if (!table.columns.empty() && n != table.rows())
      throw FitInputError(where + " has " + std::to_string(n) + " rows, other columns " + std::to_string(table.rows()));
    std::vector<double> values(n);
    if (n > 0 && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
      throw FitInputError(where + ": read failed");
    table.add(name, std::move(values), string_attribute(set.id, "unit"));
  }
  for (const char* key : {"code_version", "git_hash", "sweep_parameters"}) {
    const std::string v = string_attribute(file.id, key);
    if (!v.empty()) table.attributes[key] = v;
  }
  return table;
}

DataTable read_sweep_table(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  if (ext == ".h5" || ext == ".hdf5") return read_sweep_hdf5(path);
  return fitting::read_csv_table(path);
}

}  // namespace bagnold::app
