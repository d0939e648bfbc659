#pragma once
// The serial phase of a wall-contact evaluation (wall_contacts.h for spheres, rigid_wall_contacts.h
// for rigid bodies): the springs of each contact found, from the history keyed by (tag, wall,
// feature). A mesh's contacts with one particle (consecutive in `found`) look up their continuing
// contacts first and create the new ones after, so that a new contact may take over the springs of
// a related feature's contact that ended (a neighbouring triangle's: wall_contact_history.h), and a
// continuing contact never hands its springs away.
#include <cstdint>
#include <variant>
#include <vector>

#include "bagnold/dem/walls/mesh_wall.h"

namespace bagnold::dem {

// `found`: contacts with fields particle, wall, feature and history; `placed`: the walls, a
// PlacedMesh among the alternatives for meshes; related(mesh, feature, out) fills `out` with the
// features a new contact on `mesh` at `feature` may inherit from; `scratch` is kept by the caller.
template <class History, class Contact, class Placed, class Related>
void attach_wall_history(History& history, const std::vector<std::uint64_t>& tags, std::vector<Contact>& found,
                         const std::vector<Placed>& placed, Related&& related, std::vector<std::uint32_t>& scratch) {
  for (std::size_t k = 0; k < found.size();) {
    std::size_t end = k + 1;
    while (end < found.size() && found[end].particle == found[k].particle && found[end].wall == found[k].wall) ++end;
    const std::uint64_t tag = tags[found[k].particle];
    const std::uint32_t wall = found[k].wall;
    if (const auto* mesh = std::get_if<PlacedMesh>(&placed[wall])) {
      for (std::size_t j = k; j < end; ++j) found[j].history = history.find(tag, wall, found[j].feature);
      for (std::size_t j = k; j < end; ++j) {
        if (found[j].history) continue;
        scratch.clear();
        related(*mesh->mesh, found[j].feature, scratch);
        found[j].history = history.create(tag, wall, found[j].feature, scratch.begin(), scratch.end());
      }
    } else {
      for (std::size_t j = k; j < end; ++j) found[j].history = history.touch(tag, wall, found[j].feature);
    }
    k = end;
  }
}

}  // namespace bagnold::dem
