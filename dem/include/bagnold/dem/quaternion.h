#pragma once
// Unit quaternion q = (w, x, y, z) for the orientation of a rigid body. Convention: q maps body-frame
// vectors to the world frame, v_world = q v_body q*, and composing a rotation by angle theta about
// the body axis e_k is q <- q (cos theta/2, sin theta/2 e_k).
#include <cmath>

#include "bagnold/dem/vec3.h"

namespace bagnold::dem {

struct Quaternion {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;

  constexpr Vec3 vector_part() const { return {x, y, z}; }
};

constexpr Quaternion operator*(const Quaternion& a, const Quaternion& b) {
  // Hamilton product: (a_w b_w - a.b, a_w b + b_w a + a x b).
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}
constexpr Quaternion operator*(double s, const Quaternion& q) { return {s * q.w, s * q.x, s * q.y, s * q.z}; }
constexpr Quaternion operator+(const Quaternion& a, const Quaternion& b) {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
constexpr double dot(const Quaternion& a, const Quaternion& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr Quaternion conjugate(const Quaternion& q) { return {q.w, -q.x, -q.y, -q.z}; }

inline Quaternion normalized(const Quaternion& q) { return (1.0 / std::sqrt(dot(q, q))) * q; }

// Rotation by `angle` (rad) about the unit vector `axis`.
inline Quaternion quaternion_from_axis_angle(const Vec3& axis, double angle) {
  const double s = std::sin(0.5 * angle);
  return {std::cos(0.5 * angle), s * axis.x, s * axis.y, s * axis.z};
}

// q v q* for a unit q, written as v + 2 w (u x v) + 2 u x (u x v) with u the vector part (two cross
// products instead of two quaternion products).
constexpr Vec3 rotate(const Quaternion& q, const Vec3& v) {
  const Vec3 u = q.vector_part();
  const Vec3 t = 2.0 * cross(u, v);
  return v + q.w * t + cross(u, t);
}

// q* v q: world frame to body frame.
constexpr Vec3 rotate_inverse(const Quaternion& q, const Vec3& v) { return rotate(conjugate(q), v); }

}  // namespace bagnold::dem
