// Coordination number and rattler removal on small networks counted by hand.
#include "bagnold/homogenization/coordination.h"

#include <gtest/gtest.h>

#include <vector>

#include "../support/cubic_lattice.h"

namespace bagnold::homogenization {
namespace {

std::vector<ContactSample> pairs(const std::vector<std::pair<std::size_t, std::size_t>>& links) {
  std::vector<ContactSample> contacts;
  for (auto [i, j] : links) {
    ContactSample c;
    c.i = i;
    c.j = j;
    contacts.push_back(c);
  }
  return contacts;
}

TEST(Coordination, CubicLatticeHasSixContactsAndNoRattlers) {
  const test::CubicLattice lattice = test::cubic_lattice(4, 1.0, 1.0, 1.0);
  for (std::size_t threshold : {frictional_rattler_threshold, frictionless_rattler_threshold}) {
    const Coordination z = coordination(lattice.particles.size(), lattice.contacts, threshold);
    EXPECT_EQ(z.mean_contacts, 6.0);
    EXPECT_EQ(z.rattler_fraction, 0.0);
    EXPECT_EQ(z.network_mean_contacts, 6.0);
  }
}

TEST(Coordination, DanglingParticleIsARattler) {
  // Triangle 0-1-2 with particle 3 hanging on 0, and particle 4 touching nothing: Z = 2*4/5;
  // frictional rattlers 3 and 4 leave the triangle with Z = 2.
  const Coordination z = coordination(5, pairs({{0, 1}, {1, 2}, {2, 0}, {3, 0}}), frictional_rattler_threshold);
  EXPECT_DOUBLE_EQ(z.mean_contacts, 1.6);
  EXPECT_DOUBLE_EQ(z.rattler_fraction, 0.4);
  EXPECT_DOUBLE_EQ(z.network_mean_contacts, 2.0);
}

TEST(Coordination, RattlersAreRemovedUntilNoneIsLeft) {
  // A chain 0-1-2: the ends are rattlers, and without them the middle one is too.
  const Coordination z = coordination(3, pairs({{0, 1}, {1, 2}}), frictional_rattler_threshold);
  EXPECT_DOUBLE_EQ(z.mean_contacts, 4.0 / 3.0);
  EXPECT_EQ(z.rattler_fraction, 1.0);
  EXPECT_EQ(z.network_mean_contacts, 0.0);
}

TEST(Coordination, FrictionlessThresholdIsFourAndBondsDoNotCount) {
  // A tetrahedron 0-1-2-3 (3 contacts each) is stable with friction but not without; the bond
  // to particle 4 is not a contact.
  std::vector<ContactSample> contacts = pairs({{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}, {4, 0}});
  contacts.back().kind = InteractionKind::bond;
  const Coordination frictional = coordination(5, contacts, frictional_rattler_threshold);
  EXPECT_DOUBLE_EQ(frictional.mean_contacts, 12.0 / 5.0);
  EXPECT_DOUBLE_EQ(frictional.rattler_fraction, 0.2);
  EXPECT_DOUBLE_EQ(frictional.network_mean_contacts, 3.0);
  EXPECT_EQ(coordination(5, contacts, frictionless_rattler_threshold).rattler_fraction, 1.0);
}

}  // namespace
}  // namespace bagnold::homogenization
