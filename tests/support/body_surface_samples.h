#pragma once
// Dense samples of rigid bodies' surfaces in their own frames, the brute-force references of the
// wall and fixed-sphere geometry tests: a sphere on a latitude-longitude grid, and a superquadric
// by its star parametrization x(d) = d / g(d), g(d) = (sum_i |d_i / a_i|^n)^(1/n), over the same
// grid of directions d.
#include <cmath>
#include <numbers>
#include <vector>

#include "bagnold/dem/rigid/body_shape.h"

namespace bagnold::test {

// The unit direction (i, j) of a latitude-longitude grid of m latitudes and 2m longitudes.
inline dem::Vec3 grid_direction(int i, int j, int m) {
  const double theta = std::numbers::pi * i / m, phi = std::numbers::pi * j / m;
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

// Points of the sphere of radius r at `centre`, (m + 1) x 2m of them.
inline void add_sphere_samples(std::vector<dem::Vec3>& x, const dem::Vec3& centre, double r, int m) {
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j < 2 * m; ++j) x.push_back(centre + r * grid_direction(i, j, m));
}

inline std::vector<dem::Vec3> superquadric_samples(const dem::SuperquadricBody& s, int m) {
  std::vector<dem::Vec3> x;
  const dem::Vec3 a = s.half_axes();
  const double n = s.blockiness;
  for (int i = 0; i <= m; ++i)
    for (int j = 0; j < 2 * m; ++j) {
      const dem::Vec3 d = grid_direction(i, j, m);
      const double g = std::pow(std::pow(std::abs(d.x / a.x), n) + std::pow(std::abs(d.y / a.y), n) +
                                    std::pow(std::abs(d.z / a.z), n),
                                1.0 / n);
      x.push_back((1.0 / g) * d);
    }
  return x;
}

}  // namespace bagnold::test
