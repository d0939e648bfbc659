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
    begin_step();
    if (list_.needs_rebuild(box_)) rebuild();
    if (before_forces) before_forces(*this);
    compute_forces_and_kick(gather, double(steps_ + 1) * dt_);
    ++steps_;
  }

  // Advances by n steps that nothing observes in between (no contact sums, no hook). Between two
  // such steps the second half-kick of the first and the box advance, first half-kick and drift of
  // the second run in one pass over the particles, in the pair loop's region right after the forces
  // are complete: the particle arrays are streamed once per step instead of twice. The operations and
  // their order are those of n calls of step(), so the result is bitwise the same. External forces
  // act between the two kicks, so with any of them this is n calls of step().
  void advance(std::uint64_t n) {
    if (n == 0) return;
    if (!external_forces_.empty()) {
      for (std::uint64_t k = 0; k < n; ++k) step();
      return;
    }
    begin_step();
    for (std::uint64_t k = 1;; ++k) {
      if (list_.needs_rebuild(box_)) rebuild();
      if (k == n) break;
      compute_forces_kick_and_begin_next_step();
      ++steps_;
    }
    compute_forces_and_kick(false, double(steps_ + 1) * dt_);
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

  // The box advance, first half-kick and drift that open a step.
  void begin_step() {
    box_.advance(dt_);
    scratch_.prepare(threads_, particles_.size(), list_);  // no-op unless the list or particles changed
    velocity_verlet_first_half(particles_, box_, list_, dt_, scratch_.particle_blocks());
  }

  // This step's forces and second half-kick, then the next step's begin_step(), on each chunk of
  // particles in the pair loop's region as soon as all forces are complete (advance()). The drift
  // wraps positions with the next step's box, a copy that becomes box_ once the region is done.
  void compute_forces_kick_and_begin_next_step() {
    LeesEdwardsBox next = box_;
    next.advance(dt_);
    Vec3* u = list_.nonaffine_displacement().data();
    std::vector<double> thread_max_u2(std::size_t(threads_), 0.0);  // a max: exact in any order
    const auto kick_and_drift = [&](std::size_t first, std::size_t last) {
      double max_u2 = 0.0;
      for (std::size_t i = first; i < last; ++i) {
        second_half_kick(particles_, dt_, i);
        max_u2 = std::max(max_u2, first_half_kick_and_drift(particles_, u, next, dt_, i));
      }
      double& m = thread_max_u2[std::size_t(omp_get_thread_num())];
      m = std::max(m, max_u2);
    };
    compute_contact_forces<Law, false>(particles_, box_, list_, law_, dt_, threads_, scratch_, nullptr, kick_and_drift);
    box_ = next;
    list_.set_max_displacement_squared(*std::max_element(thread_max_u2.begin(), thread_max_u2.end()));
  }

  void compute_forces(bool gather, double time) {
    if (gather)
      compute_contact_forces<Law, true>(particles_, box_, list_, law_, dt_, threads_, scratch_, &sums_);
    else
      compute_contact_forces<Law, false>(particles_, box_, list_, law_, dt_, threads_, scratch_, nullptr);
    for (auto& f : external_forces_) f(particles_, time);
  }

  // The forces at the end of a step and the second half-kick. Without external forces the kick runs
  // in the pair loop's region as soon as the forces are complete: one parallel region fewer per
  // step, with the same arithmetic (bitwise equal).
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
