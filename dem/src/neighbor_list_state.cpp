// The neighbour list's whole state, taken out and put back for checkpoints (kept apart from the
// build so that the hot path's file stays about building).
#include <stdexcept>

#include "bagnold/dem/neighbor_list.h"

namespace bagnold::dem {

NeighborList::State NeighborList::state() const {
  return {row_begin_,       neighbor_,        history_,    displacement_, max_displacement2_,
          strain_at_build_, height_at_build_, pair_range_, builds_};
}

void NeighborList::restore(State s) {
  const std::size_t rows = s.row_begin.empty() ? 0 : s.row_begin.size() - 1;
  if (s.displacement.size() != rows || (rows > 0 && s.row_begin.back() != s.neighbor.size()) ||
      s.history.size() != s.neighbor.size() * std::size_t(history_size_))
    throw std::invalid_argument("NeighborList::restore: the saved rows, neighbours, history and displacements "
                                "do not fit together (a checkpoint of another contact law or shape?)");
  row_begin_ = std::move(s.row_begin);
  neighbor_ = std::move(s.neighbor);
  history_ = std::move(s.history);
  displacement_ = std::move(s.displacement);
  max_displacement2_ = s.max_displacement2;
  strain_at_build_ = s.strain_at_build;
  height_at_build_ = s.height_at_build;
  pair_range_ = s.pair_range;
  builds_ = s.builds;
}

}  // namespace bagnold::dem
