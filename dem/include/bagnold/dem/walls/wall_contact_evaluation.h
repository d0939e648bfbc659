#pragma once
// One force evaluation of a wall-contact loop around its narrow phase and its law, the same for
// spheres (walls/wall_contacts.h) and rigid bodies (walls/rigid_wall_contacts.h, a rough base's
// fixed spheres: walls/rigid_fixed_sphere_contacts.h): the particles cut into contiguous blocks,
// one per thread; the contacts of each block found (find), their springs attached serially from
// the shared history (attach), each contact evaluated by its block's thread (evaluate, which
// returns its load on the wall), all in one parallel region (wall_contact_phases.h); then the
// walls' loads summed serially in particle order, so that they are bitwise the same for every
// thread count.
#include <cstdint>
#include <exception>
#include <variant>
#include <vector>

#include "bagnold/dem/thread_blocks.h"
#include "bagnold/dem/walls/wall.h"
#include "bagnold/dem/walls/wall_contact_phases.h"
#include "bagnold/dem/walls/wall_loads.h"

namespace bagnold::dem {

// The walls where their motion has taken them at time t, into `out` (a variant of the placed
// shapes).
template <class Placed>
void place_walls(const std::vector<Wall>& walls, double t, std::vector<Placed>& out) {
  out.clear();
  for (const Wall& w : walls) std::visit([&](const auto& s) { out.emplace_back(placed(s, w.motion, t)); }, w.shape);
}

// The scratch a loop keeps between evaluations.
template <class Pending>
struct WallContactScratch {
  std::vector<std::vector<Pending>> found;  // per block: the contacts found, then their loads
  std::vector<std::exception_ptr> errors;   // per block, and one for the serial phase
};

// find(first, last, out) fills `out` with the contacts of particles [first, last) (records with
// fields wall and load); attach(block) gives a block's contacts their springs (serial: the history
// is shared); evaluate(contact) adds the contact's force to its particle and returns its load on
// the wall; overlap_ratio(contact) is what WallLoads::max_overlap_ratio takes the largest of.
template <class Pending, class History, class Find, class Attach, class Evaluate, class OverlapRatio>
void evaluate_wall_contacts(std::size_t particles, int threads, std::size_t walls, History& history,
                            WallContactScratch<Pending>& scratch, Find&& find, Attach&& attach, Evaluate&& evaluate,
                            OverlapRatio&& overlap_ratio, WallLoads& loads) {
  const ThreadBlocks blocks = equal_blocks(particles, threads);
  scratch.found.resize(std::size_t(blocks.count()));
  history.begin();
  run_wall_contact_phases(
      blocks, scratch.errors,
      [&](int b) { find(blocks.first(b), blocks.last(b), scratch.found[std::size_t(b)]); },
      [&] {
        for (auto& block : scratch.found) attach(block);
      },
      [&](int b) {
        for (Pending& c : scratch.found[std::size_t(b)]) c.load = evaluate(c);
      });
  history.end();
  loads.clear(walls);
  for (const auto& block : scratch.found)
    for (const Pending& c : block) {
      loads.force[c.wall] += c.load.force;
      loads.torque[c.wall] += c.load.torque;
      ++loads.contacts;
      loads.max_overlap_ratio = std::max(loads.max_overlap_ratio, overlap_ratio(c));
    }
}

}  // namespace bagnold::dem
