#pragma once
// Particle storage as a structure of arrays: each attribute is one contiguous array, so that a
// loop touching only positions and velocities streams only those.
#include <cstdint>
#include <vector>

#include "bagnold/dem/vec3.h"

namespace bagnold::dem {

struct ParticleStore {
  std::vector<Vec3> position;          // m, inside the primary box
  std::vector<Vec3> velocity;          // m/s, laboratory frame
  std::vector<Vec3> angular_velocity;  // rad/s
  std::vector<Vec3> force;             // N
  std::vector<Vec3> torque;            // N m
  std::vector<double> radius;          // m
  std::vector<double> mass;            // kg
  std::vector<double> inertia;         // kg m^2, moment of inertia of a sphere (2/5 m r^2)
  std::vector<std::uint32_t> type;     // material / shape type
  std::vector<std::uint64_t> tag;      // identity that survives reordering

  std::size_t size() const { return position.size(); }

  // Appends a solid sphere of the given radius and density at rest. Its tag is its index, which is
  // unique only while nothing was removed: Inserter gives the spheres it adds fresh tags.
  void add_sphere(const Vec3& x, double r, double density, std::uint32_t type_id = 0);

  // Puts particle order[k] at position k in every array. `order` is a permutation of 0..size()-1,
  // or a subset of it, which keeps just those particles. Every attribute above must be listed in
  // the implementation.
  void reorder(const std::vector<std::uint32_t>& order);
};

// The spheres' volume, sum 4/3 pi r^3 (m^3), summed in the order of their tags (tag[k] of the sphere
// of radius[k]): the same bits whatever the particles' order, a run's at any step, a resumed run's,
// or a snapshot's of it.
double sphere_volume_in_tag_order(const std::vector<double>& radius, const std::vector<std::uint64_t>& tag);

}  // namespace bagnold::dem
