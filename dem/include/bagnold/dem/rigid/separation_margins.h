#pragma once
// Separation margins: which candidate pairs of the rigid pair loop (capsule_candidates.h) are still
// provably apart, so that the loop can pass them over without their narrow phase. Most candidates
// are apart, and proving each of them apart again every step was most of a superquadric's step
// (the tangent-plane check, support functions with roots and cube roots, for about half its time)
// and much of a cylinder's: at the time steps of stiff contacts a pair moves by 1e-4 of a diameter
// per step, so a pair with a gap of a few percent of a diameter stays apart for hundreds of steps.
//
// When the narrow phase finds a pair apart, the loop keeps a clearance g with it, a lower bound of
// the distance between the two bodies (pair_clearance.h), and the pose of the proof; the pair is
// then passed over while the bodies cannot have closed that gap.
//
// Bound. Let dx = x_i - x_j be the offset of the centres as the loop poses the pair (j at the
// nearest image of its centre), and R_i, R_j the orientations; at the proof dx^p, R_i^p, R_j^p.
// A point of body i is P = x_i + R_i r for a body-frame point r, |r| <= rho_i (the bounding radius),
// and it was P^p = x_i^p + R_i^p r at the proof; likewise Q and Q^p of body j with s, |s| <= rho_j.
// Then
//   |P - Q| >= |P^p - Q^p| - |(P - P^p) - (Q - Q^p)|
//           >= g - |dx - dx^p| - |R_i r - R_i^p r| - |R_j s - R_j^p s|,
// and, summing over the time steps k since the proof (the triangle inequality),
//   |R_i r - R_i^p r| <= sum_k |R_i^(k+1) r - R_i^k r| <= rho_i sum_k c_i^k,
// with c^k the chord of the step's turn per unit distance from the centre (body_turn.h: exact, for
// any rotation however large; for a body of revolution the turn of its axis, since spin about the
// axis moves none of its points). With the running sums T = rho sum_k c^k of each body (`turn`),
// the pair is apart while
//   |dx - dx^p| + (T_i - T_i^p) + (T_j - T_j^p) < g.
// The offset dx holds everything that moves the two centres relative to each other: both bodies'
// motion, the mean shear flow, the Lees-Edwards shift of j's image, the servo's rescaling of the
// heights. Where the nearest image of j changes, |dx - dx^p| jumps by a box length and the pair is
// visited. Each margin is stored as dx^p and limit = g + T_i^p + T_j^p, and holds while
// |dx - dx^p| + T_i + T_j < limit; limit 0 is no margin (it never holds).
//
// The running sums restart, and every margin is forgotten, when the candidates are rebuilt (their
// indices are new); a checkpoint keeps both (State), so that a resumed run passes over the pairs
// the uninterrupted run does.
//
// Round-off: the clearances are computed from absolute positions (a cylinder's support function),
// so they err by about 1e-16 of the box size; each is reduced by 1e-9 of the bounding radius, which
// covers boxes up to some 1e6 radii and is far below the motion of one step.
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "bagnold/dem/quaternion.h"
#include "bagnold/dem/rigid/body_turn.h"

namespace bagnold::dem {

class SeparationMargins {
 public:
  // Every body's turn since the orientations seen last (at the last reset or call) added to its
  // running sum; `scale` holds each body's size factor (empty: all of the shape's size), which
  // scales its bounding radius.
  template <class Shape>
  void add_turns(const Shape& shape, const std::vector<Quaternion>& orientation, const std::vector<double>& scale,
                 int threads) {
    const double rho = shape.bounding_radius();
    const std::size_t n = orientation.size();
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t k = 0; k < n; ++k) {
      turn_[k] += (scale.empty() ? rho : scale[k] * rho) * turn_chord(shape, seen_[k], orientation[k]);
      seen_[k] = orientation[k];
    }
  }

  // Forgets every margin: `pairs` candidates, bodies at `orientation` with no turn yet; the
  // clearances are reduced by 1e-9 of `bounding_radius` (above).
  void reset(std::size_t pairs, const std::vector<Quaternion>& orientation, double bounding_radius) {
    margin_.assign(pairs, Margin{});
    turn_.assign(orientation.size(), 0.0);
    seen_ = orientation;
    allowance_ = 1e-9 * bounding_radius;
  }

  // Whether candidate c, of bodies i and j at centre offset dx, is still proven apart.
  bool holds(std::size_t c, const Vec3& dx, std::uint32_t i, std::uint32_t j) const {
    const Margin& m = margin_[c];
    const double left = m.limit - turn_[i] - turn_[j];
    return left > 0.0 && norm2(dx - m.offset) < left * left;
  }

  // Whether candidate c has a margin (which may or may not still hold).
  bool proven(std::size_t c) const { return margin_[c].limit > 0.0; }

  // Candidate c was just found apart with `clearance` (<= 0: nothing proven), or touching (call
  // with clearance 0).
  void record(std::size_t c, const Vec3& dx, double clearance, std::uint32_t i, std::uint32_t j) {
    const double g = clearance - allowance_;
    margin_[c] = g > 0.0 ? Margin{dx, g + turn_[i] + turn_[j]} : Margin{};
  }

  // What a checkpoint keeps: per candidate the offset at the proof and the limit, per body the
  // running sum of its turn.
  struct State {
    std::vector<Vec3> offset;
    std::vector<double> limit, turn;
  };
  State state() const {
    State st;
    st.offset.reserve(margin_.size());
    st.limit.reserve(margin_.size());
    for (const Margin& m : margin_) {
      st.offset.push_back(m.offset);
      st.limit.push_back(m.limit);
    }
    st.turn = turn_;
    return st;
  }
  // Throws std::invalid_argument where the state does not fit `pairs` candidates and the bodies.
  void restore(State st, std::size_t pairs, const std::vector<Quaternion>& orientation, double bounding_radius) {
    if (st.offset.size() != pairs || st.limit.size() != pairs || st.turn.size() != orientation.size())
      throw std::invalid_argument("the separation margins do not fit the capsule candidates");
    reset(pairs, orientation, bounding_radius);
    for (std::size_t c = 0; c < pairs; ++c) margin_[c] = {st.offset[c], st.limit[c]};
    turn_ = std::move(st.turn);
  }

 private:
  struct Margin {
    Vec3 offset;  // dx at the proof, m
    double limit = 0.0;  // g + T_i + T_j at the proof, m
  };
  std::vector<Margin> margin_;
  std::vector<double> turn_;     // running sum T of each body, m
  std::vector<Quaternion> seen_;  // orientations at the last reset or add_turns
  double allowance_ = 0.0;
};

}  // namespace bagnold::dem
