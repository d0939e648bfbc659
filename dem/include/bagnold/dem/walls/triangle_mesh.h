#pragma once
// A triangle mesh with shared vertices, and the point of a triangle nearest to a point together
// with the feature (face, edge or vertex) it lies on: what mesh walls need to count a contact once
// where triangles meet (walls/mesh_wall.h).
#include <array>
#include <cstdint>
#include <vector>

#include "bagnold/dem/vec3.h"

namespace bagnold::dem {

struct TriangleMesh {
  std::vector<Vec3> vertices;                           // m
  std::vector<std::array<std::uint32_t, 3>> triangles;  // corner indices into vertices
};

// A mesh from separate triangles (an STL file's "soup"), merging corners with bitwise-equal
// coordinates: CAD exporters write a shared corner with the same digits in every triangle.
TriangleMesh weld(const std::vector<std::array<Vec3, 3>>& soup);

struct TriangleFeature {
  enum class Kind { face, edge, vertex };
  Kind kind = Kind::face;
  int index = 0;  // vertex k, or edge k from corner k to corner (k + 1) % 3
};

struct TrianglePoint {
  Vec3 point;
  TriangleFeature feature;
};

// The point of triangle (a, b, c) nearest to x, found by the Voronoi region of x: the barycentric
// tests below decide whether x projects inside the face, onto an edge's outer slab or into a
// corner's region (the classical derivation in Ericson, Real-Time Collision Detection, 2005, 5.1.5).
TrianglePoint closest_point_on_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace bagnold::dem
