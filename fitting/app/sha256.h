#pragma once
// SHA-256 (FIPS 180-4) of a file, as lowercase hex: the sweep file's fingerprint in closure.json.
// A small implementation of our own rather than a new library dependency for one checksum.
#include <filesystem>
#include <string>

namespace bagnold::app {

std::string sha256_hex(const std::string& bytes);
/// Throws std::runtime_error if the file cannot be read.
std::string sha256_file(const std::filesystem::path& path);

}  // namespace bagnold::app
