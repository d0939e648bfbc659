#pragma once
// The pair loop of rigid non-spherical bodies: broad phase on bounding spheres (the neighbour list
// is built on them), the shape's narrow phase, the shape-independent contact law, and the scatter of
// forces and torques, with the same deterministic threading as the sphere loop
// (for_each_row_in_parallel in contact_force_loop.h).
//
// From the ShapeContact (normal n from j to i, contact point c) the law's ContactGeometry is built as
// for spheres, with the rigid-body kinematics of the contact point:
//   lever arms b_i = c - x_i, b_j = c - x_j (x_j: the nearest image of j's centre),
//   relative velocity v_c = (v_i + w_i x b_i) - (v_j + w_j x b_j) + the Lees-Edwards image shift,
//   torques b_i x F on i and -b_j x F on j (plus any rolling torque).
// Effective mass: the mass that resists relative motion of the two contact points along n,
//   1/m* = 1/m_i + 1/m_j + (b_i x n).I_i^-1 (b_i x n) + (b_j x n).I_j^-1 (b_j x n),
// so that the normal motion of the contact is the one-degree-of-freedom impact the damping was
// calibrated on and an eccentric impact has the same restitution coefficient as a central one
// (for spheres the lever terms vanish and m* = m_i m_j / (m_i + m_j)).
// Effective radius: Hertz's R* = 1/sqrt(det K) is infinite for conformal contacts (parallel sides,
// a face on a face or on a side), where the force of a line or area contact is not Hertzian. We cap
// R* at the cross-section radius r of the bodies, the value of two sides crossing at right angles:
// the stiffness is then continuous as a crossing angle closes to parallel, bounded (so the time
// step chosen from R* = r resolves every contact) and of the right order for the width of a real
// line contact. See RigidBodySimulation for the time step.
#include <algorithm>

#include "bagnold/dem/contact/law.h"
#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/dem/pair_loop_threads.h"
#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/rigid/rigid_bodies.h"

namespace bagnold::dem {

template <class Shape, class Law, bool gather>
void compute_rigid_contact_forces(RigidBodyStore& s, const Shape& shape, const LeesEdwardsBox& box,
                                  NeighborList& list, const Law& law, double dt, int threads, ForceScratch& scratch,
                                  ContactSums* sums) {
  constexpr int h = Law::history_size + Shape::history_size;
  ParticleStore& p = s.bodies;
  const std::uint32_t* row_begin = list.row_begin_data();
  const std::uint32_t* neighbor = list.neighbor_data();
  double* history = list.history_data();
  const double r_eff_cap = shape.radius;
  const double smallest = shape.smallest_dimension();
  const double reach = 2.0 * shape.bounding_radius();

  for_each_row_in_parallel<gather>(p, list, threads, scratch, sums, [&](std::uint32_t i, const BlockAccumulator& F,
                                                                          const BlockAccumulator& T,
                                                                          ContactSums& local) {
    const Vec3 xi = p.position[i], vi = p.velocity[i], wi = p.angular_velocity[i];
    const Quaternion qi = s.orientation[i];
    const typename Shape::Posed body_i = shape.posed(xi, body_axis(qi));
    const double mi = p.mass[i];
    Vec3 fi{}, ti{};
    for (std::uint32_t k = row_begin[i]; k < row_begin[i + 1]; ++k) {
      const std::uint32_t j = neighbor[k];
      const MinimumImage mim = box.minimum_image(xi, p.position[j]);
      double* hk = history + std::size_t(k) * h;
      if (norm2(mim.dx) >= reach * reach) {  // bounding spheres apart: no contact, no tracking
        std::fill_n(hk, h, 0.0);
        continue;
      }
      const Vec3 xj = xi - mim.dx;  // the nearest image of j's centre
      const shapes::ShapeContact sc = Shape::contact(body_i, shape.posed(xj, body_axis(s.orientation[j])),
                                                     hk + Law::history_size);
      if (!sc.touching) {
        std::fill_n(hk, Law::history_size, 0.0);  // contact lost: the law's history ends
        continue;
      }
      const Vec3 bi = sc.point - xi, bj = sc.point - xj;
      const Vec3 ni = cross(bi, sc.normal), nj = cross(bj, sc.normal);
      const double mj = p.mass[j];
      contact::ContactGeometry g;
      g.normal = sc.normal;
      g.overlap = sc.overlap;
      g.r_eff = std::min(sc.r_eff, r_eff_cap);
      g.m_eff = 1.0 / (1.0 / mi + 1.0 / mj + dot(ni, inverse_inertia_times(qi, s.inertia, ni)) +
                       dot(nj, inverse_inertia_times(s.orientation[j], s.inertia, nj)));
      const Vec3 wj = p.angular_velocity[j];
      Vec3 vc = (vi + cross(wi, bi)) - (p.velocity[j] + cross(wj, bj));
      vc.x += mim.velocity_shift;
      g.normal_velocity = dot(vc, g.normal);
      g.tangential_velocity = vc - g.normal_velocity * g.normal;
      g.relative_angular_velocity = wi - wj;
      g.dt = dt;
      const contact::ContactForce c = law.evaluate(g, hk);
      fi += c.force;
      F[j] -= c.force;
      ti += cross(bi, c.force) + c.rolling_torque;
      T[j] -= cross(bj, c.force) + c.rolling_torque;
      if constexpr (gather) {
        // Branch vectors from each centre of mass to the contact point: sum over the two bodies of
        // -F_on_body (x) (c - x_body) = F (x) (b_j - b_i), the pair form F (x) (x_i - x_j).
        local.virial.add_outer(c.force, bj - bi);
        ++local.contacts;
        local.max_overlap_ratio = std::max(local.max_overlap_ratio, g.overlap / smallest);
        local.max_approach_speed = std::max(local.max_approach_speed, -g.normal_velocity);
      }
    }
    F[i] += fi;
    T[i] += ti;
  });
}

}  // namespace bagnold::dem
