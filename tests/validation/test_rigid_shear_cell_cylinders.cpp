// True cylinder rods in the shear cell (support/rigid_shear_smoke.h). With the tracked narrow phase
// the run takes about 25 s of CPU (the spherocylinder one, an invariants test, 15 s), still too long
// for the default suite, hence the validation label.
#include "../support/rigid_shear_smoke.h"

namespace {

TEST(RigidShearCell, CylinderRodsShearWithPlausibleStress) {
  bagnold::test::expect_plausible_rod_shear(bagnold::app::ParticleShape::cylinder, "cylinder");
}

}  // namespace
