#pragma once
// What a wall-contact evaluation measures on its walls (walls/wall_contacts.h for spheres,
// walls/rigid_wall_contacts.h and rigid_fixed_sphere_contacts.h for rigid bodies).
#include <vector>

#include "bagnold/dem/vec3.h"

namespace bagnold::dem {

// What the last force evaluation measured on the walls. The torque on a wall is taken about its
// reference point, the pivot of its motion where it is at that time, p(t) = p0 + v t
// (WallMotion; the origin for a wall given no motion): each contact at point c with force F on
// the particle and rolling torque T_r on it loads the wall with -F and (c - p) x (-F) - T_r, so
// that wall and particles together keep their angular momentum.
struct WallLoads {
  std::vector<Vec3> force;       // total force the particles exert on each wall, N
  std::vector<Vec3> torque;      // total torque they exert on it about its reference point, N m
  std::size_t contacts = 0;      // particle-wall contacts
  double max_overlap_ratio = 0;  // largest delta / diameter (rigid bodies: / smallest dimension)

  void clear(std::size_t walls) {
    force.assign(walls, Vec3{});
    torque.assign(walls, Vec3{});
    contacts = 0;
    max_overlap_ratio = 0.0;
  }
};

// The load of one contact on its wall (WallLoads): force F and rolling torque T_r on the particle
// at contact point c, the wall's reference point p.
struct WallContactLoad {
  Vec3 force, torque;
};
inline WallContactLoad wall_contact_load(const Vec3& force, const Vec3& rolling_torque, const Vec3& c, const Vec3& p) {
  return {-1.0 * force, cross(c - p, -1.0 * force) - rolling_torque};
}

}  // namespace bagnold::dem
