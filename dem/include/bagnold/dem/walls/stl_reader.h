#pragma once
// Reader of STL triangle files, ASCII or binary, into a welded TriangleMesh.
//
// Binary STL: an 80-byte header, a little-endian uint32 triangle count, then per triangle 12
// float32 (the normal, ignored: it is recomputed from the corners, which is what the contact uses)
// and a 2-byte attribute, 50 bytes. A file whose size is exactly 84 + 50 count is binary, even if
// its header starts with "solid" (some exporters write that); any other file must be ASCII:
//   solid NAME / facet normal nx ny nz / outer loop / vertex x y z (3 times) / endloop / endfacet
//   ... / endsolid NAME
// Malformed input (bad syntax, wrong counts, non-finite, degenerate, repeated or overflowing triangles) throws
// StlError naming the file and the line (ASCII) or the triangle (binary).
#include <stdexcept>
#include <string>

#include "bagnold/dem/walls/triangle_mesh.h"

namespace bagnold::dem {

struct StlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Coordinates are multiplied by `scale` (e.g. 1e-3 for a file in millimetres; positive and finite).
TriangleMesh read_stl(const std::string& path, double scale = 1.0);

}  // namespace bagnold::dem
