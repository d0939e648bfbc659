#pragma once
// Two rigid bodies of one shape in a large periodic box (no shear), for impact tests: the run ends
// when the bodies have touched and separated again.
#include <variant>

#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/rigid/rigid_body_simulation.h"

namespace bagnold::test {

using namespace bagnold::dem;

struct RigidPose {
  Vec3 centre;
  Quaternion orientation;
  Vec3 velocity;
  Vec3 angular_velocity;
};

struct RigidImpact {
  RigidBodyStore before, after;
  double contact_time = 0.0;  // s, steps with at least one contact times dt
};

template <class Shape, class Law>
RigidImpact rigid_impact(const Shape& shape, const Law& law, double density, const RigidPose& a, const RigidPose& b,
                         double box_length, double dt) {
  RigidBodyStore s;
  s.inertia = shape.principal_inertia(density);
  for (const RigidPose* pose : {&a, &b}) {
    s.add_body(pose->centre, pose->orientation, density * shape.volume(), shape.bounding_radius());
    s.bodies.velocity.back() = pose->velocity;
    s.set_angular_velocity(s.size() - 1, pose->angular_velocity);
  }
  RigidImpact impact{s, {}, 0.0};
  RigidBodySimulation<Shape, Law> sim(std::move(s), shape, LeesEdwardsBox({box_length, box_length, box_length}, 0.0),
                                      law, dt, 0.1 * shape.smallest_dimension(), 1,
                                      RigidBodySimulation<Shape, Law>::Order::keep);  // after[k] is before[k]
  bool touched = false;
  for (long step = 0; step < 10'000'000; ++step) {
    sim.step(true);
    if (sim.contact_sums().contacts > 0) {
      touched = true;
      impact.contact_time += dt;
    } else if (touched) {
      break;
    }
  }
  impact.after = sim.state();
  return impact;
}

// The same with a contact law from the presets (one std::visit per impact).
template <class Shape>
RigidImpact rigid_impact(const Shape& shape, const contact::Material& material, const RigidPose& a,
                         const RigidPose& b, double box_length, double dt) {
  const contact::PresetLaw law = contact::make_contact_law(contact::NormalModel::hertz, material, 0.0);
  return std::visit([&](const auto& l) { return rigid_impact(shape, l, material.density, a, b, box_length, dt); }, law);
}

}  // namespace bagnold::test
