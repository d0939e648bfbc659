#pragma once
// Where a sphere touches a wall: what each wall shape's narrow phase reports to the wall-contact
// loop (walls/wall_contacts.h).
#include "bagnold/dem/vec3.h"

namespace bagnold::dem {

struct WallTouch {
  bool touching = false;
  Vec3 normal;          // unit, from the wall towards the sphere centre
  double overlap = 0.0; // r - (distance from the centre to the wall), m
};

}  // namespace bagnold::dem
