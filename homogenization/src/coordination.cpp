#include "bagnold/homogenization/coordination.h"

#include <algorithm>
#include <vector>

namespace bagnold::homogenization {

Coordination coordination(std::size_t particle_count, std::span<const ContactSample> contacts,
                          std::size_t rattler_threshold) {
  std::vector<bool> rattler(particle_count, false);
  std::vector<std::size_t> degree(particle_count, 0);
  // Contacts between particles that are not (yet) rattlers, and each particle's count of them.
  const auto count_network_contacts = [&] {
    std::fill(degree.begin(), degree.end(), 0);
    std::size_t count = 0;
    for (const ContactSample& c : contacts)
      if (c.kind == InteractionKind::contact && !rattler[c.i] && !rattler[c.j]) {
        ++degree[c.i];
        ++degree[c.j];
        ++count;
      }
    return count;
  };
  const std::size_t contact_count = count_network_contacts();

  // Peel rattlers off until every remaining particle has enough contacts among the remaining ones.
  std::size_t rattlers = 0, network_contacts = contact_count;
  for (;;) {
    bool removed = false;
    for (std::size_t p = 0; p < particle_count; ++p)
      if (!rattler[p] && degree[p] < rattler_threshold) {
        rattler[p] = removed = true;
        ++rattlers;
      }
    if (!removed) break;
    network_contacts = count_network_contacts();
  }
  const std::size_t network = particle_count - rattlers;
  return {2.0 * double(contact_count) / double(particle_count), double(rattlers) / double(particle_count),
          network == 0 ? 0.0 : 2.0 * double(network_contacts) / double(network)};
}

}  // namespace bagnold::homogenization
