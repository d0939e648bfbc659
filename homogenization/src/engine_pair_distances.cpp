#include "bagnold/homogenization/engine_pair_distances.h"

#include "bagnold/homogenization/collect_in_index_order.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bagnold::homogenization {

std::vector<double> near_pair_distances(std::span<const ParticleSample> particles, const dem::LeesEdwardsBox& box,
                                        double r_max, int threads) {
  const Vec3 L = box.lengths();
  if (2.0 * r_max > std::min({L.x, L.y, L.z}))
    throw std::invalid_argument("near_pair_distances: r_max exceeds half the box");
  // Cells at least r_max wide, so that a pair closer than r_max lies in neighbouring cells.
  const int ny = std::max(1, int(L.y / r_max)), nz = std::max(1, int(L.z / r_max));
  const auto cell_of = [&](const Vec3& x) {
    const int cy = std::clamp(int(x.y / L.y * ny), 0, ny - 1), cz = std::clamp(int(x.z / L.z * nz), 0, nz - 1);
    return cy + ny * cz;
  };
  std::vector<std::vector<std::uint32_t>> cells(std::size_t(ny) * nz);
  for (std::uint32_t k = 0; k < particles.size(); ++k) cells[cell_of(particles[k].position)].push_back(k);

  // Cell c = cy + ny cz against its neighbours, the cells in index order (collect_in_index_order.h).
  const auto cells_in = [&](std::size_t first, std::size_t last, std::vector<double>& distances) {
    std::vector<int> neighbours;
    for (std::size_t c = first; c < last; ++c) {
      const int cy = int(c) % ny, cz = int(c) / ny;
      // The distinct cells around (cy, cz), periodic in y and z (fewer than 9 in a thin box).
      neighbours.clear();
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          neighbours.push_back((cy + dy + ny) % ny + ny * ((cz + dz + nz) % nz));
      std::sort(neighbours.begin(), neighbours.end());
      neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
      for (const std::uint32_t i : cells[c])
        for (const int n : neighbours)
          for (const std::uint32_t j : cells[std::size_t(n)]) {
            if (j <= i) continue;
            const double r2 = dem::norm2(box.minimum_image(particles[i].position, particles[j].position).dx);
            if (r2 < r_max * r_max) distances.push_back(std::sqrt(r2));
          }
    }
  };
  return collect_in_index_order<double>(cells.size(), threads, cells_in);
}

}  // namespace bagnold::homogenization
