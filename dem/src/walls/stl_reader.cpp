#include "bagnold/dem/walls/stl_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

#include "bagnold/dem/walls/degenerate_triangle.h"

namespace bagnold::dem {

namespace {

using Soup = std::vector<std::array<Vec3, 3>>;

[[noreturn]] void fail(const std::string& path, const std::string& where, const std::string& what) {
  throw StlError("STL file " + path + " " + where + ": " + what);
}

// A corner times the file's scale, in metres. Beyond 1e50 m (a wrong scale; finite coordinates of a
// double-precision ASCII file can even overflow) the contact's closest-point products, of the fourth
// power of the edge lengths, would overflow to inf and NaN.
Vec3 scaled(const std::string& path, const std::string& where, const Vec3& x, double scale) {
  const Vec3 y = scale * x;
  constexpr double largest = 1e50;
  if (!(std::abs(y.x) <= largest && std::abs(y.y) <= largest && std::abs(y.z) <= largest))
    fail(path, where, "a corner lies beyond 1e50 m after scaling by " + std::to_string(scale) + " (a wrong scale?)");
  return y;
}

float little_endian_float(const unsigned char* b) {
  const std::uint32_t u = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
                          std::uint32_t(b[3]) << 24;
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// The triangle count of a binary file (bytes 80-83, little-endian).
std::size_t binary_count(const std::vector<unsigned char>& b) {
  return std::uint32_t(b[80]) | std::uint32_t(b[81]) << 8 | std::uint32_t(b[82]) << 16 | std::uint32_t(b[83]) << 24;
}

Soup read_binary(const std::string& path, const std::vector<unsigned char>& bytes, double scale) {
  const std::size_t count = binary_count(bytes);
  Soup soup(count);
  for (std::size_t t = 0; t < count; ++t) {
    const unsigned char* rec = bytes.data() + 84 + 50 * std::size_t(t);
    for (int k = 0; k < 3; ++k) {
      const unsigned char* v = rec + 12 + 12 * k;
      const Vec3 x{little_endian_float(v), little_endian_float(v + 4), little_endian_float(v + 8)};
      if (!std::isfinite(x.x + x.y + x.z)) fail(path, "triangle " + std::to_string(t + 1), "a corner is not finite");
      soup[t][k] = scaled(path, "triangle " + std::to_string(t + 1), x, scale);
    }
  }
  return soup;
}

Soup read_ascii(const std::string& path, const std::string& text, double scale) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  Soup soup;
  std::array<Vec3, 3> tri{};
  int corners = 0;
  // The grammar as a small state machine over lines: what keyword each state expects.
  enum class Want { solid, facet, outer, vertex, endloop, endfacet, done } want = Want::solid;
  const auto where = [&] { return "line " + std::to_string(number); };
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string word;
    if (!(words >> word)) continue;  // blank line
    switch (want) {
      case Want::solid:
        if (word != "solid") fail(path, where(), "expected 'solid', found '" + word + "'");
        want = Want::facet;
        break;
      case Want::facet:
        if (word == "endsolid") {
          want = Want::done;
          break;
        }
        if (word != "facet") fail(path, where(), "expected 'facet' or 'endsolid', found '" + word + "'");
        want = Want::outer;
        break;
      case Want::outer: {
        std::string loop;
        if (word != "outer" || !(words >> loop) || loop != "loop") fail(path, where(), "expected 'outer loop'");
        want = Want::vertex;
        corners = 0;
        break;
      }
      case Want::vertex: {
        if (word != "vertex") fail(path, where(), "expected 'vertex', found '" + word + "'");
        Vec3 x;
        std::string extra;
        if (!(words >> x.x >> x.y >> x.z) || !std::isfinite(x.x + x.y + x.z))
          fail(path, where(), "a vertex needs three finite coordinates");
        if (words >> extra) fail(path, where(), "unexpected '" + extra + "' after the vertex coordinates");
        tri[corners++] = scaled(path, where(), x, scale);
        if (corners == 3) want = Want::endloop;
        break;
      }
      case Want::endloop:
        if (word != "endloop") fail(path, where(), "expected 'endloop' after three vertices, found '" + word + "'");
        want = Want::endfacet;
        break;
      case Want::endfacet:
        if (word != "endfacet") fail(path, where(), "expected 'endfacet', found '" + word + "'");
        soup.push_back(tri);
        want = Want::facet;
        break;
      case Want::done:
        fail(path, where(), "text after 'endsolid'");
    }
  }
  if (want != Want::done) fail(path, "line " + std::to_string(number), "the file ends before 'endsolid'");
  if (soup.empty()) fail(path, "line " + std::to_string(number), "holds no triangles");
  return soup;
}

}  // namespace

TriangleMesh read_stl(const std::string& path, double scale) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw StlError("STL file " + path + " cannot be opened");
  const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  Soup soup;
  const bool sized_as_binary = bytes.size() >= 84 && bytes.size() == 84 + 50 * binary_count(bytes);
  const std::string text(bytes.begin(), bytes.end());
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (sized_as_binary) {
    soup = read_binary(path, bytes, scale);
  } else if (first != std::string::npos && text.compare(first, 5, "solid") == 0) {
    soup = read_ascii(path, text, scale);
  } else if (bytes.size() >= 84) {
    const std::size_t count = binary_count(bytes);
    const std::size_t whole = (bytes.size() - 84) / 50;
    fail(path, "triangle " + std::to_string(std::min(whole, count) + 1),
         "binary STL declares " + std::to_string(count) + " triangles but holds " + std::to_string(bytes.size() - 84) +
             " bytes for them (" + std::to_string(whole) + " whole records of 50 bytes)");
  } else {
    fail(path, "line 1", "neither ASCII ('solid ...') nor binary (shorter than the 84-byte header)");
  }
  if (soup.empty()) fail(path, "triangle 1", "binary STL declares 0 triangles");
  TriangleMesh mesh = weld(soup);
  // A triangle given twice (an exporter's copy, a file concatenated with itself) would push every
  // sphere on it twice as hard.
  std::map<std::array<std::uint32_t, 3>, std::size_t> seen;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    std::array<std::uint32_t, 3> corners = mesh.triangles[t];
    std::sort(corners.begin(), corners.end());
    if (const auto [it, added] = seen.emplace(corners, t); !added)
      fail(path, "triangle " + std::to_string(t + 1), "repeats triangle " + std::to_string(it->second + 1));
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const Vec3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    if (is_degenerate(a, b, c)) fail(path, "triangle " + std::to_string(t + 1), "is degenerate (its corners are collinear)");
  }
  return mesh;
}

}  // namespace bagnold::dem
