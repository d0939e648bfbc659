#pragma once
// Contact history (the tangential and rolling springs) of sphere-wall contacts, keyed by the
// particle's tag and the wall's index. Tags survive the spatial re-sorting of particles at
// neighbour-list rebuilds, so no remapping is needed; a removed particle's entries expire with its
// contacts. Only current contacts are stored: each force evaluation stamps the entries it uses and
// then drops the others (the contact ended), in a pass over this small map, not over all particles.
#include <array>
#include <cstdint>
#include <unordered_map>

namespace bagnold::dem {

template <int history_size>
class WallContactHistory {
 public:
  explicit WallContactHistory(std::size_t walls) : walls_(walls) {}

  // Starts a force evaluation.
  void begin() { ++stamp_; }

  // History of a touching pair, zero for a new contact.
  double* touch(std::uint64_t tag, std::size_t wall) {
    Entry& e = entries_[tag * walls_ + wall];
    e.stamp = stamp_;
    return e.history.data();
  }

  // Ends the force evaluation: pairs not touched in it have separated.
  void end() { std::erase_if(entries_, [&](const auto& kv) { return kv.second.stamp != stamp_; }); }

  std::size_t size() const { return entries_.size(); }

 private:
  struct Entry {
    std::array<double, history_size> history{};
    std::uint64_t stamp = 0;
  };
  std::size_t walls_;
  std::uint64_t stamp_ = 0;
  std::unordered_map<std::uint64_t, Entry> entries_;
};

}  // namespace bagnold::dem
