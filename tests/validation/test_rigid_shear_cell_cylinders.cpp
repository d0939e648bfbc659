// True cylinder rods in the shear cell (support/rigid_shear_smoke.h). They cost some 6 times more per
// body-step than spherocylinders (minutes on 2 cores), hence the validation label.
#include "../support/rigid_shear_smoke.h"

namespace {

TEST(RigidShearCell, CylinderRodsShearWithPlausibleStress) {
  bagnold::test::expect_plausible_rod_shear(bagnold::app::ParticleShape::cylinder, "cylinder");
}

}  // namespace
