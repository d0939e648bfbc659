#pragma once
// What a contact law needs to know about one contact, whatever the shapes that produced it.
#include "bagnold/dem/vec3.h"

namespace bagnold::dem::contact {

struct ContactGeometry {
  Vec3 normal;          // unit normal, pointing from body j to body i
  double overlap;       // delta > 0, m
  double r_eff;         // effective radius R* = R_i R_j / (R_i + R_j), m
  double m_eff;         // effective mass m* = m_i m_j / (m_i + m_j), kg
  double normal_velocity;  // (v_i - v_j) . n at the contact point; negative while approaching, m/s
  Vec3 tangential_velocity;  // tangential part of the relative contact-point velocity, m/s
  Vec3 relative_angular_velocity;  // omega_i - omega_j, rad/s
  double dt;            // time step, s (for incremental springs)
};

// Elastic part of the normal force: magnitude, and the contact stiffness S_n = dF/d(delta) that
// the damping and the tangential spring are scaled by.
struct NormalResponse {
  double elastic_force;  // N, repulsive positive
  double stiffness;      // S_n, N/m
};

// Result of a contact law for body i (body j receives the opposite force).
struct ContactForce {
  Vec3 force;             // total force on i, N
  Vec3 tangential_lever;  // F_t x n, N: torque on i is a_i * this, on j a_j * this (a = lever arm)
  Vec3 rolling_torque;    // extra torque on i from rolling resistance; -this on j, N m
  double normal_force;    // |F_n| >= 0, N
};

}  // namespace bagnold::dem::contact
