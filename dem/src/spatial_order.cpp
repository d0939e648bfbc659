#include "bagnold/dem/spatial_order.h"

#include <algorithm>

namespace bagnold::dem {

std::vector<std::uint32_t> cell_order(const ParticleStore& particles, const Vec3& L, double cell_width) {
  const std::size_t n = particles.size();
  const int nx = std::max(1, int(L.x / cell_width)), ny = std::max(1, int(L.y / cell_width)),
            nz = std::max(1, int(L.z / cell_width));
  // Clamped before the conversion to int: a position thrown out of the box (or not finite) by an
  // unstable step must reach the list build, which names it, without undefined behaviour here.
  const auto bin = [](double x, double length, int cells) {
    const double c = x / length * cells;
    return c >= 0.0 ? (c < cells ? int(c) : cells - 1) : 0;
  };
  // Counting sort by cell, stable.
  std::vector<std::uint32_t> cell(n), start(std::size_t(nx) * ny * nz + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = particles.position[i];
    cell[i] = std::uint32_t((std::size_t(bin(x.y, L.y, ny)) * nz + bin(x.z, L.z, nz)) * nx + bin(x.x, L.x, nx));
    ++start[cell[i] + 1];
  }
  for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[start[cell[i]]++] = std::uint32_t(i);
  return order;
}

std::vector<std::uint32_t> inverse_permutation(const std::vector<std::uint32_t>& order) {
  std::vector<std::uint32_t> inverse(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) inverse[order[k]] = std::uint32_t(k);
  return inverse;
}

}  // namespace bagnold::dem
