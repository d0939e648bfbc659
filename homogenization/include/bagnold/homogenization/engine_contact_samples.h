#pragma once
// ContactSamples of the DEM engine's current contacts: every pair of the neighbour list is
// re-evaluated (narrow phase and contact law) on a copy of its contact history, so that sampling
// changes nothing in the run. Called where the step computes its forces from (the before_forces
// hook of SphereSimulation::step and RigidBodySimulation::step: half-step velocities, history not
// yet updated), the samples carry exactly the forces the step applies; elsewhere a frictional or
// damped law would see other velocities or an already advanced tangential spring.
//
// Each sample holds one contact point, shared by both bodies, so branch_j - branch_i = branch =
// x_i - x_j (the nearest image) up to round-off. The rows run on `threads` threads; the samples come
// in row order whatever their number (collect_in_index_order.h).
#include <algorithm>
#include <array>
#include <vector>

#include "bagnold/dem/neighbor_list.h"
#include "bagnold/dem/rigid/pair_contacts.h"
#include "bagnold/dem/sphere_pair_contact.h"
#include "bagnold/homogenization/collect_in_index_order.h"
#include "bagnold/homogenization/snapshot.h"

namespace bagnold::homogenization {

// Spheres: the contact point is the middle of the overlap along the normal.
template <class Law>
std::vector<ContactSample> sphere_contact_samples(const dem::ParticleStore& p, const dem::LeesEdwardsBox& box,
                                                  const dem::NeighborList& list, const Law& law, double dt,
                                                  int threads = 1) {
  constexpr int h = Law::history_size;
  const std::uint32_t* row_begin = list.row_begin_data();
  const std::uint32_t* neighbor = list.neighbor_data();
  const auto rows = [&](std::size_t first, std::size_t last, std::vector<ContactSample>& samples) {
    std::array<double, std::max(h, 1)> history{};
    for (std::size_t i = first; i < last; ++i)
      for (std::uint32_t k = row_begin[i]; k < row_begin[i + 1]; ++k) {
        const std::uint32_t j = neighbor[k];
        const dem::MinimumImage mim = box.minimum_image(p.position[i], p.position[j]);
        const std::optional<dem::SpherePairContact> pc = dem::sphere_pair_contact(p, std::uint32_t(i), j, mim, dt);
        if (!pc) continue;
        std::copy_n(list.history_data() + std::size_t(k) * h, h, history.data());
        const Vec3 n = pc->geometry.normal;
        ContactSample c;
        c.i = i;
        c.j = j;
        c.normal = n;
        c.force = law.evaluate(pc->geometry, history.data()).force;
        c.branch_i = -pc->lever_i * n;
        c.branch_j = pc->lever_j * n;
        c.point = p.position[i] + c.branch_i;
        c.branch = mim.dx;
        samples.push_back(c);
      }
  };
  return collect_in_index_order<ContactSample>(list.rows(), threads, rows);
}

// Rigid bodies of one shape, each scaled by its factor (RigidBodyStore::scale): the narrow phase's
// contact point and normal (glued spheres: the pair's sub-contacts merged).
template <class Shape, class Law>
std::vector<ContactSample> rigid_contact_samples(const dem::RigidBodyStore& s, const Shape& shape,
                                                 const dem::LeesEdwardsBox& box, const dem::NeighborList& list,
                                                 const Law& law, double dt, int threads = 1) {
  const std::size_t h = std::size_t(list.history_size());
  const double reach = 2.0 * shape.bounding_radius();
  const std::uint32_t* row_begin = list.row_begin_data();
  const std::uint32_t* neighbor = list.neighbor_data();
  const auto rows = [&](std::size_t first, std::size_t last, std::vector<ContactSample>& samples) {
    std::vector<double> history(h);
    for (std::uint32_t i = std::uint32_t(first); i < last; ++i) {
      const dem::PosedBody<Shape> body_i = dem::posed_body(s, shape, i, s.bodies.position[i]);
      for (std::uint32_t k = row_begin[i]; k < row_begin[i + 1]; ++k) {
        const std::uint32_t j = neighbor[k];
        const dem::MinimumImage mim = box.minimum_image(body_i.centre, s.bodies.position[j]);
        const double reach_ij = s.sized() ? s.bodies.radius[i] + s.bodies.radius[j] : reach;
        if (dem::norm2(mim.dx) >= reach_ij * reach_ij) continue;
        std::copy_n(list.history_data() + std::size_t(k) * h, h, history.data());
        // One sample per pair: the sub-contacts of glued spheres merge into their total force at
        // the force-weighted mean point, along the force-weighted mean normal (the stress is
        // unchanged, since every sub-contact's branch_j - branch_i is x_i - x_j).
        ContactSample c;
        Vec3 point_sum, normal_sum, plain_point_sum, plain_normal_sum;  // force-weighted, and plain
        double weight = 0.0;
        int sub_contacts = 0;
        dem::for_each_pair_contact<Law>(
            shape, body_i, dem::posed_body(s, shape, j, body_i.centre - mim.dx), mim, s,
            std::min(s.scale_of(i), s.scale_of(j)) * shape.radius, dt,
            history.data(), [&](const dem::RigidPairContact& pc, double* law_history) {
              const Vec3 f = law.evaluate(pc.geometry, law_history).force;
              const double w = dem::norm(f);
              c.force += f;
              point_sum += w * pc.point;
              normal_sum += w * pc.geometry.normal;
              plain_point_sum += pc.point;
              plain_normal_sum += pc.geometry.normal;
              weight += w;
              ++sub_contacts;
            });
        if (sub_contacts == 0) continue;
        // Without force (a contact just touching) the plain means stand in for the weighted ones.
        const bool weighted = weight > 0.0 && dem::norm(normal_sum) > 0.0;
        c.i = i;
        c.j = j;
        c.point = weighted ? (1.0 / weight) * point_sum : (1.0 / sub_contacts) * plain_point_sum;
        c.normal = weighted ? (1.0 / dem::norm(normal_sum)) * normal_sum
                            : (1.0 / dem::norm(plain_normal_sum)) * plain_normal_sum;
        c.branch_i = c.point - body_i.centre;
        c.branch_j = c.point - (body_i.centre - mim.dx);
        c.branch = mim.dx;
        samples.push_back(c);
      }
    }
  };
  return collect_in_index_order<ContactSample>(list.rows(), threads, rows);
}

}  // namespace bagnold::homogenization
