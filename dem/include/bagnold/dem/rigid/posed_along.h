#pragma once
// The posed shape of a body (Shape::posed) from its world-frame axis, computed once per step by the
// caller (axis = body_axis(q)): the same pose, bit for bit, without the quaternion's arithmetic,
// which the pair loop would otherwise repeat for every pair a body takes part in.
#include "bagnold/dem/rigid/body_shape.h"

namespace bagnold::dem {

inline shapes::Spherocylinder posed_along(const SpherocylinderBody& b, const Vec3& centre, const Vec3& axis,
                                          const Quaternion&) {
  return {centre, axis, b.half_length, b.radius};
}
inline shapes::Cylinder posed_along(const CylinderBody& b, const Vec3& centre, const Vec3& axis, const Quaternion&) {
  return {centre, axis, b.half_length, b.radius};
}
inline shapes::SphereChain posed_along(const GluedSphereRodBody& b, const Vec3& centre, const Vec3& axis,
                                       const Quaternion&) {
  return {centre, axis, b.half_length, b.radius, b.count};
}
inline shapes::Superquadric posed_along(const SuperquadricBody& b, const Vec3& centre, const Vec3&,
                                        const Quaternion& q) {
  return b.posed(centre, q);
}

}  // namespace bagnold::dem
