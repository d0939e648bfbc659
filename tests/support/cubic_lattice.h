#pragma once
// A periodic simple cubic lattice of equal spheres in contact with their six neighbours, each
// contact pressed by the same normal force: the simplest isotropic contact network.
#include <vector>

#include "bagnold/homogenization/snapshot.h"

namespace bagnold::test {

struct CubicLattice {
  std::vector<homogenization::ParticleSample> particles;
  std::vector<homogenization::ContactSample> contacts;  // each pair once
  double volume = 0.0;
};

// cells^3 spheres of diameter `spacing` and mass `mass`; contact force `normal_force` (N, > 0 pushes
// the spheres apart), so the contact stress is normal_force / spacing^2 in each direction.
inline CubicLattice cubic_lattice(int cells, double spacing, double mass, double normal_force) {
  using homogenization::Vec3;
  CubicLattice lattice;
  const auto index = [cells](int a, int b, int c) {
    return std::size_t(((a + cells) % cells * cells + (b + cells) % cells) * cells + (c + cells) % cells);
  };
  for (int a = 0; a < cells; ++a)
    for (int b = 0; b < cells; ++b)
      for (int c = 0; c < cells; ++c) {
        homogenization::ParticleSample p;
        p.position = {(a + 0.5) * spacing, (b + 0.5) * spacing, (c + 0.5) * spacing};
        p.mass = mass;
        p.diameter = p.length = spacing;
        lattice.particles.push_back(p);
      }
  const Vec3 steps[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < cells; ++a)
    for (int b = 0; b < cells; ++b)
      for (int c = 0; c < cells; ++c)
        for (const Vec3& e : steps) {
          // i is the neighbour at +e, j this site: the normal points from j to i.
          homogenization::ContactSample contact;
          contact.i = index(a + int(e.x), b + int(e.y), c + int(e.z));
          contact.j = index(a, b, c);
          contact.normal = e;
          contact.branch = spacing * e;
          contact.branch_i = -0.5 * spacing * e;
          contact.branch_j = 0.5 * spacing * e;
          contact.point = lattice.particles[contact.j].position + contact.branch_j;
          contact.force = normal_force * e;
          lattice.contacts.push_back(contact);
        }
  lattice.volume = double(cells * cells * cells) * spacing * spacing * spacing;
  return lattice;
}

}  // namespace bagnold::test
