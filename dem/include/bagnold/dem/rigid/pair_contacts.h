#pragma once
// The contacts of one pair of rigid bodies and the history each keeps, for every shape: what the
// pair loop and the contact samplers iterate over.
//
// A convex shape (cylinder, spherocylinder) touches another through one contact. Its pair history
// is the law's history followed by the narrow phase's state (Shape::history_size doubles).
//
// A glued-sphere rod touches another through any number of sphere-sphere sub-contacts, each with
// its own history of the law (the tangential spring of one sphere pair must not jump to another).
// Its pair history is the number of taken slots followed by a table of Shape::sub_contact_slots()
// slots, each [key + 1, law history...], key + 1 = 0 marking a free slot. (The count lets a pair
// with no sub-contact, nearly every pair of the list, be passed over by reading one double rather
// than the first double of every slot: 12 slots of 4 doubles span 6 cache lines, and scanning them
// was a fifth of a glued step.) Every step the touching sub-contacts find their slot by key,
// slots whose sphere pair no longer touches are freed (their history ends, as a lost contact's
// does), and new sub-contacts take free slots with a fresh history. A sub-contact that finds no
// free slot (more sub-contacts than slots, far beyond the overlaps a run keeps) is still applied,
// with a history that starts afresh every step, and is counted (ContactSums::contacts_without_history).
// Slot tags and the count are integers stored as doubles: exact below 2^53.
#include <algorithm>
#include <array>
#include <bitset>
#include <concepts>

#include "bagnold/dem/neighbor_list.h"
#include "bagnold/dem/rigid/rigid_pair_contact.h"

namespace bagnold::dem {

// A shape whose narrow phase begins with a cheap test that proves most pairs apart can offer it
// inline as Shape::proven_apart(i, j, state), the very test contact() makes first: the pair loop
// then skips the call, and the ShapeContact it returns, for the commonest pair, one the bounding
// spheres pass on that is apart (about 30% of a cylinder's shear step went to that call).
template <class Shape>
concept HasInlineRejection = requires(const typename Shape::Posed& b, const double* state) {
  { Shape::proven_apart(b, b, state) } -> std::convertible_to<bool>;
};

template <class Shape>
concept HasSubContacts = requires(const Shape& shape) {
  { shape.sub_contact_slots() } -> std::convertible_to<int>;
};

// Doubles of pair history in the neighbour list.
template <class Law, class Shape>
int pair_history_size(const Shape& shape) {
  if constexpr (HasSubContacts<Shape>)
    return 1 + shape.sub_contact_slots() * (1 + Law::history_size);
  else
    return Law::history_size + Shape::history_size;
}

// The history of a pair seen as (j, i) from the one kept for (i, j) (NeighborList::PairReversal):
// the law's part of every contact reversed (ContactLaw::reverse_pair), a convex shape's narrow-phase
// state by the shape, and a glued pair's slot keys (sphere a of i with sphere b of j) swapped.
template <class Law, class Shape>
NeighborList::PairReversal pair_history_reversal(const Shape& shape) {
  if constexpr (HasSubContacts<Shape>) {
    return [shape](double* pair_history) {
      constexpr int stride = 1 + Law::history_size;
      for (int slot = 0; slot < shape.sub_contact_slots(); ++slot)
        if (double* h = pair_history + 1 + std::size_t(slot) * stride; h[0] != 0.0) {
          h[0] = double(shape.reversed_key(int(h[0]) - 1) + 1);
          Law::reverse_pair(h + 1);
        }
    };
  } else {
    return [](double* pair_history) {
      Law::reverse_pair(pair_history);
      Shape::reverse_state(pair_history + Law::history_size);
    };
  }
}

// Ends every contact of a pair whose bounding spheres are apart. A glued pair's free slots are
// already zero (a slot is zeroed whole when freed), so only the taken ones are written, and none
// is looked at when the count says none is taken: most pairs of the list are apart, and zeroing
// all their slots every step was a tenth of a glued step.
template <class Law, class Shape>
void clear_pair_history(const Shape& shape, double* pair_history) {
  if constexpr (HasSubContacts<Shape>) {
    if (pair_history[0] == 0.0) return;
    constexpr int stride = 1 + Law::history_size;
    for (int slot = 0; slot < shape.sub_contact_slots(); ++slot)
      if (double* h = pair_history + 1 + std::size_t(slot) * stride; h[0] != 0.0) std::fill_n(h, stride, 0.0);
    pair_history[0] = 0.0;
  } else {
    std::fill_n(pair_history, pair_history_size<Law>(shape), 0.0);
  }
}

// Ends every contact of a pair that is apart without visiting it (capsule_candidates.h), as
// for_each_pair_contact does for a pair its narrow phase finds apart: the law's history ends, a
// glued pair's slots are freed, a convex shape's narrow-phase state (its warm start) is kept.
template <class Law, class Shape>
void end_pair_contacts(const Shape& shape, double* pair_history) {
  if constexpr (HasSubContacts<Shape>)
    clear_pair_history<Law>(shape, pair_history);
  else
    std::fill_n(pair_history, Law::history_size, 0.0);
}

// What went wrong in one pair's contacts (both counts are normally 0).
struct PairContactIssues {
  int without_history = 0;  // glued-sphere sub-contacts applied without a slot
  int unresolved = 0;       // contacts the narrow phase could not resolve, applied with no force
};

// Calls apply(contact, law_history) for every contact of i with j (posed at the nearest image `mim`
// of j's centre), bodies of the store `s`, updating the pair history.
template <class Law, class Shape, class F>
PairContactIssues for_each_pair_contact(const Shape& shape, const PosedBody<Shape>& i, const PosedBody<Shape>& j,
                          const MinimumImage& mim, const RigidBodyStore& s, double r_eff_cap, double dt,
                          double* pair_history, F&& apply) {
  constexpr int law_size = Law::history_size;
  if constexpr (!HasSubContacts<Shape>) {
    if constexpr (HasInlineRejection<Shape>)
      if (Shape::proven_apart(i.posed, j.posed, pair_history + law_size)) {
        std::fill_n(pair_history, law_size, 0.0);  // as for a contact() that is not touching
        return {};
      }
    const shapes::ShapeContact sc = Shape::contact(i.posed, j.posed, pair_history + law_size);
    if (!sc.touching) {
      std::fill_n(pair_history, law_size, 0.0);  // contact lost: the law's history ends
      return {0, sc.converged ? 0 : 1};
    }
    apply(rigid_pair_contact(sc, i, j, mim, s, r_eff_cap, dt), pair_history);
    return {};
  } else {
    constexpr int stride = 1 + law_size;
    const int slots = shape.sub_contact_slots();
    double& taken = pair_history[0];
    const auto slot_history = [&](int slot) { return pair_history + 1 + std::size_t(slot) * stride; };
    // Sub-contacts come in the same order every step, so the search starts after the last slot found.
    int hint = 0;
    const auto find = [&](double tag) {
      for (int k = 0, slot = hint; k < slots; ++k, slot = slot + 1 == slots ? 0 : slot + 1)  // no modulo
        if (slot_history(slot)[0] == tag) return hint = slot;
      return -1;
    };
    std::bitset<2 * Shape::max_count + 2> seen;  // the slots of this step's sub-contacts
    const auto take = [&](int key, const shapes::ShapeContact& c) {
      const int slot = find(0.0);
      if (slot < 0) return false;
      double* h = slot_history(slot);
      h[0] = double(key + 1);
      std::fill_n(h + 1, law_size, 0.0);
      taken += 1.0;
      seen.set(std::size_t(slot));
      apply(rigid_pair_contact(c, i, j, mim, s, r_eff_cap, dt), h + 1);
      return true;
    };
    int deferred = 0;
    Shape::for_each_sub_contact(i.posed, j.posed, [&](int key, const shapes::ShapeContact& c) {
      const int slot = find(double(key + 1));
      if (slot < 0) {
        if (!take(key, c)) ++deferred;
        return;
      }
      seen.set(std::size_t(slot));
      apply(rigid_pair_contact(c, i, j, mim, s, r_eff_cap, dt), slot_history(slot) + 1);
    });
    if (taken > double(seen.count()))  // some sphere pairs no longer touch: their history ends
      for (int slot = 0; slot < slots; ++slot)
        if (!seen.test(std::size_t(slot)) && slot_history(slot)[0] != 0.0) {
          std::fill_n(slot_history(slot), stride, 0.0);
          taken -= 1.0;
        }
    if (deferred == 0) return {};
    // New sub-contacts that found every slot taken: the freed slots, else a fresh history each step.
    int without_slot = 0;
    std::array<double, std::max(law_size, 1)> fresh{};
    Shape::for_each_sub_contact(i.posed, j.posed, [&](int key, const shapes::ShapeContact& c) {
      if (find(double(key + 1)) >= 0 || take(key, c)) return;
      fresh.fill(0.0);
      ++without_slot;
      apply(rigid_pair_contact(c, i, j, mim, s, r_eff_cap, dt), fresh.data());
    });
    return {without_slot, 0};
  }
}

}  // namespace bagnold::dem
