// Spherocylinder rods in the shear cell (support/rigid_shear_smoke.h).
#include "../support/rigid_shear_smoke.h"

namespace {

TEST(RigidShearCell, SpherocylinderRodsShearWithPlausibleStress) {
  bagnold::test::expect_plausible_rod_shear(bagnold::app::ParticleShape::spherocylinder, "spherocylinder");
}

}  // namespace
