#pragma once
// One time step of a sphere system in a Lees-Edwards box, in the fixed order
//   box offset advance -> first half-kick + drift + wrap -> neighbour rebuild if needed
//   -> contact forces (+ body forces) -> second half-kick.
// Templated on the contact law so that the pair loop is compiled for exactly the physics in use.
#include <functional>

#include "bagnold/dem/contact_force_loop.h"
#include "bagnold/dem/velocity_verlet.h"

namespace bagnold::dem {

template <class Law>
class SphereSimulation {
 public:
  SphereSimulation(ParticleStore particles, LeesEdwardsBox box, Law law, double dt, double skin, int threads)
      : particles_(std::move(particles)), box_(box), law_(law), list_(Law::history_size, skin, threads), dt_(dt),
        threads_(threads) {
    list_.build(particles_, box_);
    compute_forces(false);
  }

  // Advances by one step; with gather = true the contact sums of the new configuration are
  // collected (virial, contact count, largest overlap). `before_forces`, when set, sees the state
  // the forces are computed from (half-step velocities, the history before the update).
  void step(bool gather = false, const std::function<void(const SphereSimulation&)>& before_forces = {}) {
    box_.advance(dt_);
    velocity_verlet_first_half(particles_, box_, list_, dt_, threads_);
    if (list_.needs_rebuild(box_)) list_.build(particles_, box_);
    if (before_forces) before_forces(*this);
    compute_forces(gather);
    velocity_verlet_second_half(particles_, dt_, threads_);
    ++steps_;
  }

  // Rescales the box height and, affinely, the particles' heights (pressure servo).
  void scale_height(double scale) {
    for (Vec3& x : particles_.position) x.y *= scale;
    box_.scale_height(scale);
  }

  // Optional external force per particle, added after the contact forces (gravity, fields).
  void set_body_force(std::function<void(ParticleStore&)> f) { body_force_ = std::move(f); }

  const ParticleStore& particles() const { return particles_; }
  ParticleStore& particles() { return particles_; }
  const LeesEdwardsBox& box() const { return box_; }
  const NeighborList& neighbors() const { return list_; }
  NeighborList& neighbors() { return list_; }
  const ContactSums& contact_sums() const { return sums_; }
  const Law& law() const { return law_; }
  double time_step() const { return dt_; }
  std::uint64_t steps() const { return steps_; }
  void set_steps(std::uint64_t s) { steps_ = s; }
  int threads() const { return threads_; }

 private:
  void compute_forces(bool gather) {
    if (gather)
      compute_contact_forces<Law, true>(particles_, box_, list_, law_, dt_, threads_, scratch_, &sums_);
    else
      compute_contact_forces<Law, false>(particles_, box_, list_, law_, dt_, threads_, scratch_, nullptr);
    if (body_force_) body_force_(particles_);
  }

  ParticleStore particles_;
  LeesEdwardsBox box_;
  Law law_;
  NeighborList list_;
  ForceScratch scratch_;
  ContactSums sums_;
  std::function<void(ParticleStore&)> body_force_;
  double dt_;
  int threads_;
  std::uint64_t steps_ = 0;
};

}  // namespace bagnold::dem
