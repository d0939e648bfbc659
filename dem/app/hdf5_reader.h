#pragma once
// Reading back what Hdf5File writes (checkpoints): datasets of doubles and of integers by path, and
// string attributes. Every failure throws std::runtime_error naming the file and the object.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace bagnold::app {

class Hdf5Reader {
 public:
  explicit Hdf5Reader(const std::string& path);  // opens read-only
  ~Hdf5Reader();
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;

  bool exists(const std::string& path) const;
  // The values of a dataset in storage order (row-major), converted to the requested type.
  std::vector<double> doubles(const std::string& path) const;
  std::vector<std::uint64_t> uint64s(const std::string& path) const;
  std::vector<std::uint32_t> uint32s(const std::string& path) const;
  double scalar(const std::string& path) const;
  std::string string_attribute(const std::string& object_path, const std::string& name) const;
  double number_attribute(const std::string& object_path, const std::string& name) const;

 private:
  void read(const std::string& path, hid_t memory_type, std::size_t element_size, std::vector<char>& out) const;
  template <class T>
  std::vector<T> read_as(const std::string& path, hid_t memory_type) const;
  hid_t file_ = -1;
  std::string path_;
};

}  // namespace bagnold::app
