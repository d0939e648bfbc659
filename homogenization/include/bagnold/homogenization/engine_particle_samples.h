#pragma once
// ParticleSamples filled from the DEM engine's state: spheres, and rigid bodies of one shape, on
// `threads` threads (the same samples for any thread count).
#include <vector>

#include "bagnold/dem/particles.h"
#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/rigid/rigid_bodies.h"
#include "bagnold/homogenization/snapshot.h"

namespace bagnold::homogenization {

std::vector<ParticleSample> particle_samples(const dem::ParticleStore& spheres, int threads = 1);

// The bodies' centres of mass, world-frame spins and symmetry axes (body frame e_z).
std::vector<ParticleSample> particle_samples(const dem::RigidBodyStore& bodies, const dem::SpherocylinderBody& shape,
                                             int threads = 1);
std::vector<ParticleSample> particle_samples(const dem::RigidBodyStore& bodies, const dem::CylinderBody& shape,
                                             int threads = 1);
// A glued-sphere rod is described by its convex hull, the spherocylinder of the same length and
// diameter (the union lies inside it and touches it at the end caps and along the sphere equators).
std::vector<ParticleSample> particle_samples(const dem::RigidBodyStore& bodies, const dem::GluedSphereRodBody& shape,
                                             int threads = 1);
// A superquadric by the cylinder of its diameter 2r and length 2h (exact as n grows only for the
// extent; the cross-section tends to a square), for the orientation and extent statistics.
std::vector<ParticleSample> particle_samples(const dem::RigidBodyStore& bodies, const dem::SuperquadricBody& shape,
                                             int threads = 1);

}  // namespace bagnold::homogenization
