#pragma once
// How far a turn moves the points of a body: the largest displacement, per unit distance from the
// centre, of a point of the body from orientation q0 to a point of the same body at q1. A pair
// proven apart stays apart while its bodies have not moved by more than their gap
// (separation_margins.h), and this is the turning part of that motion.
//
// A rotation S of angle theta moves a vector v by |S v - v| = 2 sin(theta/2) |v_perp| <= 2 sin(theta/2)
// |v| (v_perp: the part of v across the rotation axis), for every v and however large theta is.
// The turn from q0 to q1 is S = R(q1) R(q0)^T, whose quaternion q1 q0* has the vector part
// sin(theta/2) e (up to the sign of q, which it shares), so the chord per unit distance is
// 2 |vec(q1 q0*)|.
//
// A body symmetric about its axis (cylinder, spherocylinder, glued rod) is the same set of points
// for every spin about the axis: its pose is its axis a alone, and the turn that matters is the
// least one taking a0 to a1, of angle phi with 2 sin(phi/2) = |a1 - a0|. Spin about the axis, which
// the chord of q would count, moves none of its points.
#include <cmath>

#include "bagnold/dem/quaternion.h"
#include "bagnold/dem/rigid/body_shape.h"

namespace bagnold::dem {

inline double turn_chord_about_axis(const Quaternion& q0, const Quaternion& q1) {
  return norm(body_axis(q1) - body_axis(q0));
}

inline double turn_chord(const SpherocylinderBody&, const Quaternion& q0, const Quaternion& q1) {
  return turn_chord_about_axis(q0, q1);
}
inline double turn_chord(const CylinderBody&, const Quaternion& q0, const Quaternion& q1) {
  return turn_chord_about_axis(q0, q1);
}
inline double turn_chord(const GluedSphereRodBody&, const Quaternion& q0, const Quaternion& q1) {
  return turn_chord_about_axis(q0, q1);
}
// A superquadric of blockiness n > 2 is not a body of revolution (its cross-section is a rounded
// square): the whole turn counts.
inline double turn_chord(const SuperquadricBody&, const Quaternion& q0, const Quaternion& q1) {
  return 2.0 * norm((q1 * conjugate(q0)).vector_part());
}

}  // namespace bagnold::dem
