#pragma once
// Velocity-Verlet for spheres (translation and rotation; a sphere's angular momentum needs no
// gyroscopic term):
//   v(t + dt/2) = v(t) + F(t) dt / (2m),   x(t + dt) = x(t) + v(t + dt/2) dt,   (first half)
//   v(t + dt)   = v(t + dt/2) + F(t + dt) dt / (2m)                          (second half)
// and the same for omega with T/I. Forces that depend on velocity are evaluated with v(t + dt/2),
// as in LAMMPS's nve/sphere.
#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/dem/neighbor_list.h"
#include "bagnold/dem/particles.h"
#include "bagnold/dem/thread_blocks.h"

namespace bagnold::dem {

// The drift of one particle by v dt, shared by every particle kind: adds its displacement relative
// to the mean shear flow to u (the rebuild criterion's non-affine displacement), wraps it into the
// box and returns |u|^2.
inline double drift_and_wrap(Vec3& x, Vec3& v, Vec3& u, const LeesEdwardsBox& box, double dt) {
  const Vec3 dx = dt * v;
  u += dx;
  u.x -= box.mean_velocity_x(x.y) * dt;
  x += dx;
  box.wrap(x, v);
  return norm2(u);
}

// The first half-kick and drift of particle i, with u the neighbour list's non-affine displacements;
// returns |u_i|^2.
inline double first_half_kick_and_drift(ParticleStore& p, Vec3* u, const LeesEdwardsBox& box, double dt,
                                        std::size_t i) {
  const double half = 0.5 * dt;
  const double inv_m = 1.0 / p.mass[i], inv_i = 1.0 / p.inertia[i];
  Vec3& v = p.velocity[i];
  v += (half * inv_m) * p.force[i];
  p.angular_velocity[i] += (half * inv_i) * p.torque[i];
  return drift_and_wrap(p.position[i], v, u[i], box, dt);
}

// The second half-kick of particle i with its new force and torque.
inline void second_half_kick(ParticleStore& p, double dt, std::size_t i) {
  const double half = 0.5 * dt;
  p.velocity[i] += (half / p.mass[i]) * p.force[i];
  p.angular_velocity[i] += (half / p.inertia[i]) * p.torque[i];
}

// First half-kick and drift of every particle; also accumulates each particle's displacement
// relative to the mean shear flow into the neighbour list's rebuild bookkeeping, and wraps particles
// into the box. Each block of `blocks` is a thread's share, evened out at run time (BlockChunks).
void velocity_verlet_first_half(ParticleStore& p, const LeesEdwardsBox& box, NeighborList& list, double dt,
                                const ThreadBlocks& blocks);

// Second half-kick with the new forces.
void velocity_verlet_second_half(ParticleStore& p, double dt, const ThreadBlocks& blocks);

// The second half-kick of particles [first, last) alone: a pair loop runs it on chunks of particles
// as soon as all forces are complete (SphereSimulation, when no external force follows).
inline void second_half_kick(ParticleStore& p, double dt, std::size_t first, std::size_t last) {
  for (std::size_t i = first; i < last; ++i) second_half_kick(p, dt, i);
}

}  // namespace bagnold::dem
