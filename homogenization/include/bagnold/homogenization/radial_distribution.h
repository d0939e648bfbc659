#pragma once
// Radial distribution function of the particle centres,
//   g(r) = (number of pairs at distance in [r, r + dr)) / ((N (N - 1) / 2) (4 pi r^2 dr / V)),
// the pair count over that of an ideal gas at the same density, so g = 1 without correlations.
// Distances come from a caller's separation function, so that a periodic or Lees-Edwards box can
// supply its nearest (sheared) image. Every pair is visited: O(N^2), meant for snapshots; a run
// that samples often passes the near pairs' distances instead.
// The value at contact g_0, the collision-frequency factor of kinetic theory, is g on one shell
// [d, d + w) just outside the contact distance d (a shell reaching inside d collects the overlaps
// of soft particles); w trades its statistical error against the decay of g beyond d. For
// non-spherical particles the contact distance of centres depends on the orientations, so g_0 in
// this sense belongs to spheres; g(r) of the centres is still the orientation-averaged structure.
#include <cstddef>
#include <functional>
#include <span>
#include <vector>

#include "bagnold/homogenization/snapshot.h"

namespace bagnold::homogenization {

struct RadialDistribution {
  std::vector<double> r;  // shell centres, m
  std::vector<double> g;
};

// x_i - x_j between the nearest images of particles i and j.
using SeparationFunction = std::function<Vec3(std::size_t i, std::size_t j)>;

// `bins` equal shells of [r_min, r_max) for `particle_count` particles in a box of volume `volume`.
RadialDistribution radial_distribution(std::size_t particle_count, double volume, const SeparationFunction& separation,
                                       double r_min, double r_max, std::size_t bins);

// The same from the distances of the pairs closer than r_max, each pair once (a cell search's
// output, engine_pair_distances.h).
RadialDistribution radial_distribution_of_distances(std::size_t particle_count, double volume,
                                                    std::span<const double> pair_distances, double r_min, double r_max,
                                                    std::size_t bins);

// g on the single shell [contact_distance, contact_distance + shell_width).
double contact_radial_distribution(std::size_t particle_count, double volume, const SeparationFunction& separation,
                                   double contact_distance, double shell_width);

}  // namespace bagnold::homogenization
