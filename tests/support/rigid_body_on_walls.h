#pragma once
// One rigid body among walls, under gravity, in a periodic box large enough that it never meets its
// image: the rig of the rigid-wall invariants (test_rigid_walls.cpp).
#include <functional>
#include <memory>
#include <vector>

#include "bagnold/dem/contact/presets.h"
#include "bagnold/dem/gravity.h"
#include "bagnold/dem/rigid/rigid_body_simulation.h"
#include "bagnold/dem/walls/rigid_wall_contacts.h"

namespace bagnold::test {

using namespace bagnold::dem;

struct RigidStart {
  Vec3 centre;
  Quaternion orientation;
  Vec3 velocity;
};

template <class Shape, class Law>
struct RigidBodyOnWalls {
  std::unique_ptr<RigidBodySimulation<Shape, Law>> sim;
  std::shared_ptr<RigidWallContacts<Shape, Law>> walls;

  // `gravity(t)` is the acceleration at time t.
  RigidBodyOnWalls(const Shape& shape, const Law& law, double density, const RigidStart& start,
                   std::vector<Wall> wall_list, std::function<Vec3(double)> gravity, double box_length, double dt) {
    RigidBodyStore s;
    s.inertia = shape.principal_inertia(density);
    s.add_body(start.centre, start.orientation, density * shape.volume(), shape.bounding_radius());
    s.bodies.velocity.back() = start.velocity;
    sim = std::make_unique<RigidBodySimulation<Shape, Law>>(
        std::move(s), shape, LeesEdwardsBox({box_length, box_length, box_length}, 0.0), law, dt,
        0.1 * shape.smallest_dimension(), 1);
    walls = std::make_shared<RigidWallContacts<Shape, Law>>(std::move(wall_list), shape, law);
    sim->add_external_force([w = walls, gravity, dt](RigidBodyStore& b, double t) {
      w->apply(b, dt, t);
      Gravity{gravity(t)}.apply(b.bodies);
    });
  }

  const RigidBodyStore& state() const { return sim->state(); }
};

}  // namespace bagnold::test
