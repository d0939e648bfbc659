#pragma once
// The pairs of the neighbour list that the rigid pair loop visits: those whose bounding capsules
// (bounding_capsule.h) come within the skin of each other. The neighbour list is built on bounding
// spheres, and for elongated bodies most of its pairs can never touch before the next rebuild (two
// rods side by side, or end to end, or crossed at a distance): the pair loop posed each of them and
// computed its closest axis points every step to find that out. The candidates are a sub-list of
// the neighbour list, indices of its pairs, so the list keeps carrying every pair's history and
// hands it over at its rebuilds as before.
//
// A pair left out is one whose axis segments were at distance D_0 >= r_i + r_j + skin at the build
// (r the capsule radius, nearest image). It is not visited, so it must stay apart until the next
// build of the candidates, which is made when that could fail:
//
// Bound. Let p_i(s) = x_i + s a_i, |s| <= h, be the axis segment of body i, and let primes denote
// the present pose. For the parameters (s, t) of the present closest points,
//   D = |p_i'(s) - p_j'(t)| >= |p_i(s) - p_j(t)| - |(p_i'(s) - p_i(s)) - (p_j'(t) - p_j(t))|
//     >= D_0 - |(x_i' - x_i) - (x_j' - x_j)| - h |a_i' - a_i| - h |a_j' - a_j|,
// since D_0 is the least distance of any two points of the segments at the build and |s|, |t| <= h.
// The centres move with the mean flow and by their non-affine displacements u (the integrator's
// NeighborList::nonaffine_displacement), so, as in the neighbour list's own criterion
// (neighbor_list.h), the relative displacement of the centres is at most
//   |u_i - u_i^0| + |u_j - u_j^0| + (|strain change| + |relative height change|) * pair range,
// u^0 the displacements at the build and the pair range the largest centre distance of a listed
// pair. With M = max over bodies of |u - u^0| + h |a - a^0|,
//   D >= D_0 - 2 M - (|strain change| + |relative height change|) * pair range,
// and a pair left out stays at D >= r_i + r_j, apart for every shape inside its capsule, while
// 2 M + (|strain change| + |relative height change|) * pair range <= skin. The bound holds for any
// rotation, however fast: |a - a^0| is the chord of the axis' actual motion, not an estimate of it.
//
// Bodies of several sizes (rigid_bodies.h) have capsules scaled by their factors s: the segments
// are |s| <= s_i h, a pair is kept while D_0 < (s_i + s_j) r + skin, and the bound holds with h and
// the pair range of the largest body (M with s_max h, pair range 2 s_max R + skin, R the bounding
// radius); an insertion or a removal renumbers the list and so rebuilds the candidates.
//
// The candidates are rebuilt when that sum exceeds the skin, when the neighbour list was rebuilt
// (its pairs are new), and after invalidate() (the list was renumbered); a checkpoint keeps them
// (State). A pair is left
// out only while it is apart, so its history is what the pair loop would have left: the law's part
// ended (ended_contact, called once per pair left out), the narrow phase's warm start kept. (The
// loop would have refreshed a cylinder's separating witness, or dropped the warm start of a pair
// whose bounding spheres part; a warm start only seeds the search, so cylinders and superquadrics
// can differ from a loop over all pairs by round-off, spherocylinders and glued rods cannot.)
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/dem/neighbor_list.h"
#include "bagnold/dem/rigid/bounding_capsule.h"
#include "bagnold/dem/shapes/segment_closest_points.h"

namespace bagnold::dem {

class CapsuleCandidates {
 public:
  // pair_range: the largest centre distance of a pair of the neighbour list (twice the bounding
  // radius plus the list's skin).
  CapsuleCandidates(BoundingCapsule capsule, double skin, double pair_range)
      : capsule_(capsule), skin_(skin), pair_range_(pair_range) {}

  // `axis` and `displacement`: each body's world-frame axis and non-affine displacement now;
  // `scale`: each body's scale factor, or empty where all are 1.
  bool needs_rebuild(const NeighborList& list, const LeesEdwardsBox& box, const std::vector<Vec3>& axis,
                     const std::vector<Vec3>& displacement, const std::vector<double>& scale = {}) const {
    if (stale_ || list.builds() != list_builds_ || axis.size() != axis_at_build_.size()) return true;
    const double largest = scale.empty() ? 1.0 : *std::max_element(scale.begin(), scale.end());
    // M <= max |u - u^0| + h max |a - a^0|: two maxima of squares, no root per body.
    double moved2 = 0.0, turned2 = 0.0;
    for (std::size_t k = 0; k < axis.size(); ++k) {
      moved2 = std::max(moved2, norm2(displacement[k] - displacement_at_build_[k]));
      turned2 = std::max(turned2, norm2(axis[k] - axis_at_build_[k]));
    }
    const double moved = std::sqrt(moved2) + largest * capsule_.half_length * std::sqrt(turned2);
    const double range = pair_range_ + (largest - 1.0) * (pair_range_ - skin_);
    const double affine = std::abs(box.strain() - strain_at_build_) * range;
    const double dilation = std::abs(box.lengths().y / height_at_build_ - 1.0) * range;
    return 2.0 * moved + affine + dilation > skin_;
  }

  // Keeps the pairs of `list` whose capsules are closer than (s_i + s_j) r + skin (`scale` as for
  // needs_rebuild); ended_contact(k) for each pair k left out.
  template <class EndedContact>
  void build(const NeighborList& list, const std::vector<Vec3>& position, const std::vector<Vec3>& axis,
             const LeesEdwardsBox& box, const std::vector<Vec3>& displacement, int threads,
             EndedContact&& ended_contact, const std::vector<double>& scale = {}) {
    const std::size_t n = list.rows();
    const std::uint32_t* row_begin = list.row_begin_data();
    const std::uint32_t* neighbor = list.neighbor_data();
    const double h = capsule_.half_length, r = capsule_.radius;
    const auto s = [&](std::uint32_t k) { return scale.empty() ? 1.0 : scale[k]; };
    std::vector<std::uint8_t> kept(list.pairs());
#pragma omp parallel for schedule(static) num_threads(threads)
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = row_begin[i]; k < row_begin[i + 1]; ++k) {
        const std::uint32_t j = neighbor[k];
        const Vec3 x_j = position[i] - box.minimum_image(position[i], position[j]).dx;
        const double s_i = s(std::uint32_t(i)), s_j = s(j), reach = (s_i + s_j) * r + skin_;
        const shapes::SegmentParameters st =
            shapes::segment_closest_points(position[i], axis[i], s_i * h, x_j, axis[j], s_j * h);
        kept[k] = norm2((position[i] + st.s * axis[i]) - (x_j + st.t * axis[j])) < reach * reach;
      }
    row_begin_.assign(n + 1, 0);
    pair_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::uint32_t k = row_begin[i]; k < row_begin[i + 1]; ++k)
        if (kept[k])
          pair_.push_back(k);
        else
          ended_contact(k);
      row_begin_[i + 1] = std::uint32_t(pair_.size());
    }
    axis_at_build_ = axis;
    displacement_at_build_ = displacement;
    strain_at_build_ = box.strain();
    height_at_build_ = box.lengths().y;
    list_builds_ = list.builds();
    stale_ = false;
    ++builds_;
  }

  void invalidate() { stale_ = true; }

  // What a checkpoint keeps, so that a resumed run rebuilds its candidates at the steps the
  // uninterrupted one does: which pairs are left out decides which pairs' narrow-phase state the
  // loop refreshes (a cylinder's witness direction, a superquadric's midway point), and so the
  // bits that follow.
  struct State {
    std::vector<std::uint32_t> row_begin, pair;
    std::vector<Vec3> axis_at_build, displacement_at_build;
    double strain_at_build = 0, height_at_build = 0;
    std::uint64_t list_builds = 0, builds = 0;
    bool stale = true;
  };
  State state() const {
    return {row_begin_, pair_, axis_at_build_, displacement_at_build_, strain_at_build_, height_at_build_,
            std::uint64_t(list_builds_), std::uint64_t(builds_), stale_};
  }
  // Throws std::invalid_argument where the state does not fit `list` (its rows and pairs).
  void restore(State st, const NeighborList& list) {
    const std::size_t n = list.rows();
    if (!st.stale && (st.row_begin.size() != n + 1 || st.axis_at_build.size() != n ||
                      st.displacement_at_build.size() != n || st.row_begin.front() != 0 ||
                      !std::is_sorted(st.row_begin.begin(), st.row_begin.end()) ||
                      st.row_begin.back() != st.pair.size() ||
                      std::any_of(st.pair.begin(), st.pair.end(), [&](std::uint32_t k) { return k >= list.pairs(); })))
      throw std::invalid_argument("the capsule candidates do not fit the neighbour list");
    row_begin_ = std::move(st.row_begin);
    pair_ = std::move(st.pair);
    axis_at_build_ = std::move(st.axis_at_build);
    displacement_at_build_ = std::move(st.displacement_at_build);
    strain_at_build_ = st.strain_at_build;
    height_at_build_ = st.height_at_build;
    list_builds_ = std::size_t(st.list_builds);
    builds_ = std::size_t(st.builds);
    stale_ = st.stale;
  }

  // Row i holds the list's pairs pair_data()[c], c in [row_begin(i), row_begin(i+1)).
  const std::uint32_t* row_begin_data() const { return row_begin_.data(); }
  const std::uint32_t* pair_data() const { return pair_.data(); }
  std::size_t pairs() const { return pair_.size(); }
  std::size_t builds() const { return builds_; }

 private:
  BoundingCapsule capsule_;
  double skin_, pair_range_;
  std::vector<std::uint32_t> row_begin_, pair_;
  std::vector<Vec3> axis_at_build_, displacement_at_build_;
  double strain_at_build_ = 0.0, height_at_build_ = 0.0;
  std::size_t list_builds_ = ~std::size_t(0);
  std::size_t builds_ = 0;
  bool stale_ = true;
};

}  // namespace bagnold::dem
