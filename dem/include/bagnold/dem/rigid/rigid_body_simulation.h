#pragma once
// One time step of rigid bodies of one shape in a Lees-Edwards box, in the order of the sphere
// path (sphere_simulation.h):
//   box offset advance -> first half-kick, free rotation, drift, wrap -> neighbour rebuild if needed
//   -> contact forces and torques -> second half-kick.
// The neighbour list is built on bounding spheres and carries, per pair, the law's history followed
// by the shape's narrow-phase state (the cylinder's tracked direction), or the sub-contact slots of
// glued spheres (pair_contacts.h). The pair loop visits the pairs of it whose bounding capsules can
// touch (capsule_candidates.h), rebuilt before the forces when the bodies have moved or turned too
// far, with the list's skin, and of those the ones not still proven apart (separation_margins.h:
// the margins and the bodies' turns since are restarted with each build of the candidates). Bodies
// of several sizes (RigidBodyStore::scale) take the loop compiled for them; the caller chooses the
// time step from the smallest body.
//
// Order::spatial puts the bodies in spatial order at every rebuild, as the spheres are
// (sphere_simulation.h), so that the pair loop's reads of each neighbour hit the cache; body indices
// change then (ParticleStore::tag is the identity). A re-sort can reverse the order of a touching
// pair: the list then reverses its history (pair_history_reversal, pair_contacts.h), which is written
// for one order of the two bodies. Order::keep keeps the caller's order.
#include <algorithm>
#include <functional>
#include <optional>
#include <vector>

#include "bagnold/dem/rigid/rigid_body_verlet.h"
#include "bagnold/dem/rigid/rigid_contact_force_loop.h"
#include "bagnold/dem/spatial_order.h"

namespace bagnold::dem {

template <class Shape, class Law>
class RigidBodySimulation {
 public:
  enum class Order { spatial, keep };

  RigidBodySimulation(RigidBodyStore bodies, const Shape& shape, LeesEdwardsBox box, Law law, double dt, double skin,
                      int threads, Order order = Order::spatial)
      : state_(std::move(bodies)), shape_(shape), box_(box), law_(law),
        list_(pair_history_size<Law>(shape), skin, threads, pair_history_reversal<Law>(shape)),
        candidates_(bounding_capsule(shape), skin, 2.0 * shape.bounding_radius() + skin), dt_(dt),
        threads_(threads), order_(order) {
    rebuild();
    compute_forces(false, 0.0);
  }

  // As SphereSimulation::step: `before_forces` sees the state the forces are computed from.
  void step(bool gather = false, const std::function<void(const RigidBodySimulation&)>& before_forces = {}) {
    box_.advance(dt_);
    rigid_body_verlet_first_half(state_, box_, list_, dt_, threads_);
    if (list_.needs_rebuild(box_)) rebuild();
    if (before_forces) before_forces(*this);
    compute_forces(gather, double(steps_ + 1) * dt_);
    rigid_body_verlet_second_half(state_, dt_, threads_);
    ++steps_;
  }

  // Rescales the box height and, affinely, the heights of the centres (pressure servo).
  void scale_height(double scale) {
    for (Vec3& x : state_.bodies.position) x.y *= scale;
    box_.scale_height(scale);
  }

  // Resumes from a checkpoint (the bodies, forces included, are restored through state() before
  // this call: the margins' turns start from their orientations). The candidates are those of the
  // checkpoint, or rebuilt at the next step where it has none; the margins those of the checkpoint,
  // or none (every candidate visited) where it has candidates without them.
  void restore(const LeesEdwardsBox& box, NeighborList::State list, std::uint64_t steps,
               std::optional<CapsuleCandidates::State> candidates = {},
               std::optional<SeparationMargins::State> margins = {}) {
    box_ = box;
    list_.restore(std::move(list));
    if (candidates) {
      candidates_.restore(std::move(*candidates), list_);
      if (margins)
        margins_.restore(std::move(*margins), candidates_.pairs(), state_.orientation, shape_.bounding_radius());
      else
        margins_.reset(candidates_.pairs(), state_.orientation, shape_.bounding_radius());
    } else {
      candidates_.invalidate();
    }
    scratch_ = ForceScratch{};  // its row blocks belong to the list it saw last
    steps_ = steps;
  }

  // External forces and torques (walls, gravity), added after the contact forces in the order added,
  // as SphereSimulation::add_external_force: each gets the bodies and the time t = steps * dt.
  void add_external_force(std::function<void(RigidBodyStore&, double)> f) {
    f(state_, double(steps_) * dt_);
    external_forces_.push_back(std::move(f));
  }

  const RigidBodyStore& state() const { return state_; }
  RigidBodyStore& state() { return state_; }
  // The centre-of-mass columns, as the sphere path's particles() (stresses, temperature).
  const ParticleStore& particles() const { return state_.bodies; }
  const Shape& shape() const { return shape_; }
  const LeesEdwardsBox& box() const { return box_; }
  const NeighborList& neighbors() const { return list_; }
  // Insertions and removals tell the list; a renumbering moves its pairs, so the candidates, which
  // index them, are rebuilt before the next forces.
  NeighborList& neighbors() {
    candidates_.invalidate();
    return list_;
  }
  const CapsuleCandidates& capsule_candidates() const { return candidates_; }
  const SeparationMargins& separation_margins() const { return margins_; }
  const ContactSums& contact_sums() const { return sums_; }
  const Law& law() const { return law_; }
  double time_step() const { return dt_; }
  std::uint64_t steps() const { return steps_; }

 private:
  // Spatial re-sort (the list and its pair histories follow the bodies), then a fresh list.
  void rebuild() {
    rebuild_in_spatial_order(list_, state_.bodies, box_, order_ == Order::spatial,
                             [this](const std::vector<std::uint32_t>& order) { state_.reorder(order); });
  }

  // Each body's axis, once per step, for the candidates and the pair loop.
  void find_axes() {
    const std::size_t n = state_.size();
    axis_.resize(n);
#pragma omp parallel for schedule(static) num_threads(threads_)
    for (std::size_t k = 0; k < n; ++k) axis_[k] = body_axis(state_.orientation[k]);
  }

  void compute_forces(bool gather, double time) {
    find_axes();
    const std::vector<Vec3>& u = list_.nonaffine_displacement();
    const std::vector<double>& scale = state_.scale;
    if (candidates_.needs_rebuild(list_, box_, axis_, u, scale)) {
      candidates_.build(
          list_, state_.bodies.position, axis_, box_, u, threads_,
          [this](std::uint32_t k) {
            end_pair_contacts<Law>(shape_, list_.history_data() + std::size_t(k) * std::size_t(list_.history_size()));
          },
          scale);
      margins_.reset(candidates_.pairs(), state_.orientation, shape_.bounding_radius());
    } else {
      margins_.add_turns(shape_, state_.orientation, scale, threads_);
    }
    if (state_.sized())
      pair_forces<true>(gather);
    else
      pair_forces<false>(gather);
    for (auto& f : external_forces_) f(state_, time);
  }

  template <bool sized>
  void pair_forces(bool gather) {
    if (gather)
      compute_rigid_contact_forces<Shape, Law, true, sized>(state_, shape_, axis_.data(), box_, list_, candidates_,
                                                            margins_, law_, dt_, threads_, scratch_, &sums_);
    else
      compute_rigid_contact_forces<Shape, Law, false, sized>(state_, shape_, axis_.data(), box_, list_, candidates_,
                                                             margins_, law_, dt_, threads_, scratch_, nullptr);
  }

  RigidBodyStore state_;
  Shape shape_;
  LeesEdwardsBox box_;
  Law law_;
  NeighborList list_;
  CapsuleCandidates candidates_;
  SeparationMargins margins_;
  std::vector<Vec3> axis_;  // each body's world-frame axis
  ForceScratch scratch_;
  ContactSums sums_;
  std::vector<std::function<void(RigidBodyStore&, double)>> external_forces_;
  double dt_;
  int threads_;
  Order order_;
  std::uint64_t steps_ = 0;
};

}  // namespace bagnold::dem
