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

namespace bagnold::dem {

// First half-kick and drift; also accumulates each particle's displacement relative to the mean
// shear flow into the neighbour list's rebuild bookkeeping, and wraps particles into the box.
void velocity_verlet_first_half(ParticleStore& p, const LeesEdwardsBox& box, NeighborList& list, double dt,
                                int threads);

// Second half-kick with the new forces.
void velocity_verlet_second_half(ParticleStore& p, double dt, int threads);

}  // namespace bagnold::dem
