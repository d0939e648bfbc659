// The rigid packing's progress reports (rigid_packing.h), which the shear cell shows while long rods
// pack for minutes: the solid fraction climbs in the compression's steps to the target, the spin
// rounds of the nematic start count up to their total, and the last report is the packing returned
// (its overlap, below the request's tolerance).
#include <gtest/gtest.h>

#include <vector>

#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/rigid/rigid_packing.h"

namespace bagnold::dem {
namespace {

TEST(RigidPackingProgress, ClimbsToTheTargetAndEndsWithThePackingReturned) {
  RigidPackingRequest q;
  q.number = 60;
  q.solid_fraction = 0.33;  // above the random sequential addition's 0.25: four compression steps
  q.start = RigidPackingStart::nematic;
  std::vector<RigidPackingProgress> reports;
  q.progress = [&](const RigidPackingProgress& p) { reports.push_back(p); };
  const RigidPacking packing = generate_rigid_packing(SpherocylinderBody::from_equivalent_diameter(1e-3, 2.0), q);

  ASSERT_FALSE(reports.empty());
  std::vector<double> fractions;
  std::vector<int> spin_rounds;
  for (const RigidPackingProgress& p : reports) {
    EXPECT_EQ(p.target, q.solid_fraction);
    EXPECT_GT(p.solid_fraction, 0.25);
    EXPECT_LE(p.solid_fraction, q.solid_fraction);
    if (fractions.empty() || p.solid_fraction != fractions.back()) fractions.push_back(p.solid_fraction);
    if (spin_rounds.empty() || p.spin_round != spin_rounds.back()) spin_rounds.push_back(p.spin_round);
    EXPECT_TRUE(p.spin_rounds == 0 || p.spin_rounds == 200);
  }
  // 0.27, 0.29, 0.31, 0.33: steps of 0.02, each reported, in order.
  ASSERT_EQ(fractions.size(), 4u);
  for (std::size_t k = 0; k < fractions.size(); ++k) EXPECT_NEAR(fractions[k], 0.27 + 0.02 * double(k), 1e-12);
  // None during the compression, then 20, 40, ..., 200: one report per relaxation between spins, in order.
  ASSERT_EQ(spin_rounds.size(), 11u);
  for (std::size_t k = 0; k < spin_rounds.size(); ++k) EXPECT_EQ(spin_rounds[k], 20 * int(k));
  const RigidPackingProgress& last = reports.back();
  EXPECT_EQ(last.spin_round, 200);
  EXPECT_EQ(last.tolerance, q.overlap_tolerance);
  EXPECT_EQ(last.overlap, packing.max_overlap_ratio);
  EXPECT_LE(last.overlap, q.overlap_tolerance);
}

}  // namespace
}  // namespace bagnold::dem
