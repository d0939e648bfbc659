#pragma once
// One time step of a sphere system in a Lees-Edwards box, in the fixed order
//   box offset advance -> first half-kick + drift + wrap -> neighbour rebuild if needed
//   -> contact forces (+ external forces: walls, gravity) -> second half-kick.
// Templated on the contact law so that the pair loop is compiled for exactly the physics in use.
//
// At every neighbour-list rebuild the particles are put in spatial order (spatial_order.h), so
// particle indices change then; ParticleStore::tag is the identity that survives it. Order::keep
// keeps the caller's order instead (for tests that follow particle 0 and particle 1).
#include <algorithm>
#include <functional>
#include <vector>

#include "bagnold/dem/contact_force_loop.h"
#include "bagnold/dem/spatial_order.h"
#include "bagnold/dem/velocity_verlet.h"

namespace bagnold::dem {

template <class Law>
class SphereSimulation {
 public:
  enum class Order { spatial, keep };

  SphereSimulation(ParticleStore particles, LeesEdwardsBox box, Law law, double dt, double skin, int threads,
                   Order order = Order::spatial)
      : particles_(std::move(particles)), box_(box), law_(law),
        list_(Law::history_size, skin, threads, &Law::reverse_pair), dt_(dt), threads_(threads), order_(order) {
    rebuild();
    compute_forces(false, 0.0);
  }

  // Advances by one step; with gather = true the contact sums of the new configuration are
  // collected (virial, contact count, largest overlap). `before_forces`, when set, sees the state
  // the forces are computed from (half-step velocities, the history before the update).
  void step(bool gather = false, const std::function<void(const SphereSimulation&)>& before_forces = {}) {
    box_.advance(dt_);
    scratch_.prepare(threads_, particles_.size(), list_);  // no-op unless the list or particles changed
    velocity_verlet_first_half(particles_, box_, list_, dt_, scratch_.particle_blocks());
    if (list_.needs_rebuild(box_)) rebuild();
    if (before_forces) before_forces(*this);
    compute_forces_and_kick(gather, double(steps_ + 1) * dt_);
    ++steps_;
  }

  // Rescales the box height and, affinely, the particles' heights (pressure servo).
  void scale_height(double scale) {
    for (Vec3& x : particles_.position) x.y *= scale;
    box_.scale_height(scale);
  }

  // Resumes from a checkpoint (the particles, forces included, are restored through particles()).
  void restore(const LeesEdwardsBox& box, NeighborList::State list, std::uint64_t steps) {
    box_ = box;
    list_.restore(std::move(list));
    scratch_ = ForceScratch{};  // its row blocks belong to the list it saw last
    steps_ = steps;
  }

  // External forces (walls, gravity, drag), added after the contact forces in the order added; each gets
  // the particles and the time t = steps * dt its forces belong to. Applied at once to the current
  // forces, so that the first half-kick already feels them.
  void add_external_force(std::function<void(ParticleStore&, double)> f) {
    f(particles_, double(steps_) * dt_);
    external_forces_.push_back(std::move(f));
  }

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
  // Spatial re-sort (the list and its history follow the particles), then a fresh list.
  void rebuild() {
    rebuild_in_spatial_order(list_, particles_, box_, order_ == Order::spatial,
                             [this](const std::vector<std::uint32_t>& order) { particles_.reorder(order); });
  }

  void compute_forces(bool gather, double time) {
    if (gather)
      compute_contact_forces<Law, true>(particles_, box_, list_, law_, dt_, threads_, scratch_, &sums_);
    else
      compute_contact_forces<Law, false>(particles_, box_, list_, law_, dt_, threads_, scratch_, nullptr);
    for (auto& f : external_forces_) f(particles_, time);
  }

  // The forces at the end of a step and the second half-kick. Without external forces each block's
  // kick runs inside the pair loop as soon as the block's forces are complete: one pass over the
  // particles and one parallel region fewer per step, with the same arithmetic (bitwise equal).
  void compute_forces_and_kick(bool gather, double time) {
    if (!external_forces_.empty()) {
      compute_forces(gather, time);
      velocity_verlet_second_half(particles_, dt_, scratch_.particle_blocks());
      return;
    }
    const auto kick = [this](std::size_t first, std::size_t last) { second_half_kick(particles_, dt_, first, last); };
    if (gather)
      compute_contact_forces<Law, true>(particles_, box_, list_, law_, dt_, threads_, scratch_, &sums_, kick);
    else
      compute_contact_forces<Law, false>(particles_, box_, list_, law_, dt_, threads_, scratch_, nullptr, kick);
  }

  ParticleStore particles_;
  LeesEdwardsBox box_;
  Law law_;
  NeighborList list_;
  ForceScratch scratch_;
  ContactSums sums_;
  std::vector<std::function<void(ParticleStore&, double)>> external_forces_;
  double dt_;
  int threads_;
  Order order_;
  std::uint64_t steps_ = 0;
};

}  // namespace bagnold::dem
