#include "bagnold/dem/rough_base.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "bagnold/dem/fixed_particles.h"
#include "bagnold/dem/random.h"

namespace bagnold::dem {

std::size_t add_rough_base(ParticleStore& p, const RoughBaseRequest& q) {
  const double d = q.diameter;
  if (!(q.length_x >= 2.0 * d && q.length_z >= 2.0 * d))
    throw std::invalid_argument("rough base: the periods must be at least two diameters");
  // Cells of at least one diameter in x and z: overlapping spheres lie in neighbouring cells.
  const int nx = int(q.length_x / d), nz = int(q.length_z / d);
  const double cx = q.length_x / nx, cz = q.length_z / nz;
  std::vector<std::vector<Vec3>> cells(std::size_t(nx) * nz);
  const auto cell_of = [&](double v, double c, int n) { return std::min(n - 1, int(v / c)); };
  // A hair of clearance keeps rounding from creating an overlap of fixed spheres.
  const double min_distance2 = d * d * (1.0 + 1e-6);
  const auto free = [&](const Vec3& x) {
    const int ix = cell_of(x.x, cx, nx), iz = cell_of(x.z, cz, nz);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dz = -1; dz <= 1; ++dz)
        for (const Vec3& y : cells[std::size_t((ix + dx + nx) % nx) + std::size_t(nx) * ((iz + dz + nz) % nz)]) {
          Vec3 s = x - y;
          s.x -= q.length_x * std::nearbyint(s.x / q.length_x);
          s.z -= q.length_z * std::nearbyint(s.z / q.length_z);
          if (norm2(s) < min_distance2) return false;
        }
    return true;
  };

  Random rng(q.seed);
  // Saturated when this many attempts in a row fail: about a hundred per sphere the layer can hold.
  const std::size_t patience = std::size_t(100.0 * q.length_x * q.length_z / (d * d)) + 1000;
  std::size_t added = 0;
  for (std::size_t failures = 0; failures < patience;) {
    const Vec3 x{rng.uniform(0, q.length_x), q.height + rng.uniform(0, q.thickness), rng.uniform(0, q.length_z)};
    if (!free(x)) {
      ++failures;
      continue;
    }
    failures = 0;
    cells[std::size_t(cell_of(x.x, cx, nx)) + std::size_t(nx) * cell_of(x.z, cz, nz)].push_back(x);
    p.add_sphere(x, 0.5 * d, q.density, q.type);
    fix_particle(p, p.size() - 1);
    ++added;
  }
  return added;
}

}  // namespace bagnold::dem
