#pragma once
// Prescribed rigid motion of a wall: translation at constant velocity v and rotation at constant
// angular velocity w about an axis through a pivot that moves with the wall. At time t a point of
// the wall that was at x0 at t = 0 is at
//   x(t) = p0 + v t + R(t) (x0 - p0),    R(t) the rotation by |w| t about w / |w| (Rodrigues),
// and the wall's material moves there with v + w x (x - p(t)), p(t) = p0 + v t. A wall that slides
// in its own plane (a conveyor belt) keeps its geometry and only drags particles by that velocity.
#include <cmath>

#include "bagnold/dem/quaternion.h"

namespace bagnold::dem {

struct WallMotion {
  Vec3 velocity;          // v, m/s
  Vec3 angular_velocity;  // w, rad/s
  Vec3 pivot;             // p0, a point of the rotation axis at t = 0, m

  Vec3 pivot_at(double t) const { return pivot + t * velocity; }

  // R(t) d for a direction d.
  Vec3 rotate(const Vec3& d, double t) const {
    const double rate = norm(angular_velocity);
    if (rate == 0.0) return d;
    const Vec3 k = (1.0 / rate) * angular_velocity;
    const double c = std::cos(rate * t), s = std::sin(rate * t);
    return c * d + s * cross(k, d) + ((1.0 - c) * dot(k, d)) * k;
  }

  // R(t) as a unit quaternion, to turn an orientation.
  Quaternion rotation(double t) const {
    const double rate = norm(angular_velocity);
    if (rate == 0.0) return {};
    return quaternion_from_axis_angle((1.0 / rate) * angular_velocity, rate * t);
  }

  Vec3 place(const Vec3& x0, double t) const { return pivot_at(t) + rotate(x0 - pivot, t); }

  Vec3 surface_velocity(const Vec3& x, double t) const { return velocity + cross(angular_velocity, x - pivot_at(t)); }
};

}  // namespace bagnold::dem
