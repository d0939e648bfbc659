#pragma once
// The pair loop of rigid non-spherical bodies: broad phase on bounding spheres (the neighbour list
// is built on them) narrowed to the pairs whose bounding capsules can touch (capsule_candidates.h),
// less those still proven apart since their last visit (separation_margins.h), the shape's narrow
// phase, the shape-independent contact law, and the scatter of forces and torques, with the same
// deterministic threading as the sphere loop (for_each_row_in_parallel in contact_force_loop.h).
//
// A pair passed over on its margin keeps its history as the visit that proved it apart left it: no
// law history (an apart pair has no spring), no glued sub-contact, and a convex shape's warm start
// as it was then. The visits skipped would have found the pair apart again, so spherocylinders and
// glued rods go on bitwise as without the margins; cylinders and superquadrics differ by the warm
// starts those visits would have refreshed, or dropped where the bounding spheres part (a warm
// start only seeds the search: round-off).
//
// Each body's world-frame axis is computed once per step (`axis`), not from the quaternion again for
// every pair the body takes part in (posed_along.h).
//
// The contacts of each pair (one for convex shapes, sphere-pair sub-contacts for glued spheres, each
// with its lever arms, effective mass and capped effective radius) are pair_contacts.h, shared with
// the samplers that re-evaluate contacts. `contacts` counts sub-contacts.
//
// Bodies of several sizes (`sized`, rigid_bodies.h) are posed from the shape scaled by each body's
// factor; a pair's bounding spheres reach the sum of the bodies' bounding radii, and its effective
// radius cap and overlap scale are those of the smaller body. One size compiles to the loop with
// the shape's own dimensions, so that it pays nothing for the feature.
#include <algorithm>
#include <cmath>

#include "bagnold/dem/contact/law.h"
#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/dem/pair_loop_threads.h"
#include "bagnold/dem/rigid/capsule_candidates.h"
#include "bagnold/dem/rigid/pair_clearance.h"
#include "bagnold/dem/rigid/pair_contacts.h"
#include "bagnold/dem/rigid/posed_along.h"
#include "bagnold/dem/rigid/separation_margins.h"

namespace bagnold::dem {

template <class Shape, class Law, bool gather, bool sized = false>
void compute_rigid_contact_forces(RigidBodyStore& s, const Shape& shape, const Vec3* axis,
                                  const LeesEdwardsBox& box, NeighborList& list, const CapsuleCandidates& candidates,
                                  SeparationMargins& margins, const Law& law, double dt, int threads, ForceScratch& scratch, ContactSums* sums) {
  const std::size_t h = std::size_t(list.history_size());
  ParticleStore& p = s.bodies;
  const std::uint32_t* row_begin = candidates.row_begin_data();
  const std::uint32_t* pair = candidates.pair_data();
  const std::size_t candidate_count = candidates.pairs();
  constexpr std::size_t ahead = 4;
  const std::uint32_t* neighbor = list.neighbor_data();
  double* history = list.history_data();
  const double r_eff_cap = shape.radius;
  const double smallest = shape.smallest_dimension();
  const double reach = 2.0 * shape.bounding_radius();
  // Where a convex pair's narrow-phase state begins in its history (a glued pair's clearance needs none).
  const std::size_t state_offset = HasSubContacts<Shape> ? 0 : std::size_t(Law::history_size);
  const double* scale = s.scale.data();
  const auto shape_of = [&](std::uint32_t k) {
    if constexpr (sized)
      return shape.scaled(scale[k]);
    else
      return shape;
  };

  for_each_row_in_parallel<gather>(p, list, threads, scratch, sums, [&](std::uint32_t i, const BlockAccumulator& F,
                                                                          const BlockAccumulator& T,
                                                                          ContactSums& local) {
    const Quaternion* q = s.orientation.data();
    const PosedBody<Shape> body_i{p.position[i], posed_along(shape_of(i), p.position[i], axis[i], q[i]), i};
    Vec3 fi{}, ti{};
    for (std::uint32_t c = row_begin[i]; c < row_begin[i + 1]; ++c) {
      // The history of the candidate `ahead` places on is requested now, unless a margin may pass
      // it over. The candidates are a sparse subset of the list's pairs, so their histories (a
      // glued pair's count of taken slots, a convex pair's warm start) are read in strides the
      // hardware prefetcher does not follow: that load was four fifths of a glued pair's own time
      // in the loop (N = 10k).
      if (h > 0 && c + ahead < candidate_count && !margins.proven(c + ahead)) {
        const double* next = history + std::size_t(pair[c + ahead]) * h;
        __builtin_prefetch(next);
        __builtin_prefetch(next + h - 1);
      }
      const std::uint32_t k = pair[c], j = neighbor[k];
      const MinimumImage mim = box.minimum_image(body_i.centre, p.position[j]);
      if (margins.holds(c, mim.dx, i, j)) continue;  // still apart: its history stays as it is
      double* hk = history + std::size_t(k) * h;
      const double reach_ij = sized ? p.radius[i] + p.radius[j] : reach;
      if (const double d2 = norm2(mim.dx); d2 >= reach_ij * reach_ij) {
        // Bounding spheres apart: no contact, no tracking, and a gap of at least |dx| - R_i - R_j.
        clear_pair_history<Law>(shape, hk);
        margins.record(c, mim.dx, std::sqrt(d2) - reach_ij, i, j);
        continue;
      }
      const Vec3 centre_j = body_i.centre - mim.dx;  // j at the nearest image of its centre
      const PosedBody<Shape> body_j{centre_j, posed_along(shape_of(j), centre_j, axis[j], q[j]), j};
      const double smaller = sized ? std::min(scale[i], scale[j]) : 1.0;
      bool touching = false;
      const PairContactIssues issues = for_each_pair_contact<Law>(
          shape, body_i, body_j, mim, s, sized ? smaller * r_eff_cap : r_eff_cap, dt, hk,
          [&](const RigidPairContact& pc, double* law_history) {
            touching = true;
            const Vec3 bi = pc.lever_i, bj = pc.lever_j;
            const contact::ContactForce c = law.evaluate(pc.geometry, law_history);
            fi += c.force;
            F[j] -= c.force;
            ti += cross(bi, c.force) + c.rolling_torque;
            T[j] -= cross(bj, c.force) + c.rolling_torque;
            if constexpr (gather) {
              // Branch vectors from each centre of mass to the contact point: sum over the two bodies
              // of -F_on_body (x) (c - x_body) = F (x) (b_j - b_i), the pair form F (x) (x_i - x_j).
              local.virial.add_outer(c.force, bj - bi);
              ++local.contacts;
              local.max_overlap_ratio = std::max(local.max_overlap_ratio, pc.geometry.overlap / (sized ? smaller * smallest : smallest));
              local.max_approach_speed = std::max(local.max_approach_speed, -pc.geometry.normal_velocity);
            }
          });
      const bool apart = !touching && issues.unresolved == 0;
      margins.record(c, mim.dx, apart ? pair_clearance(shape_of(i), shape_of(j), body_i.posed, body_j.posed, hk + state_offset) : 0.0, i, j);
      if constexpr (gather) {
        local.contacts_without_history += std::size_t(issues.without_history);
        local.unresolved_contacts += std::size_t(issues.unresolved);
        if (issues.unresolved > 0) {
          NarrowPhaseFailure pose;  // the runner adds step, strain and shape
          pose.tag_i = p.tag[i];
          pose.tag_j = p.tag[j];
          pose.centre_i = body_i.centre;
          pose.centre_j = body_i.centre - mim.dx;
          pose.orientation_i = s.orientation[i];
          pose.orientation_j = s.orientation[j];
          keep_lowest_tags(local.unresolved_pose, pose);
        }
      }
    }
    F[i] += fi;
    T[i] += ti;
  });
}

}  // namespace bagnold::dem
