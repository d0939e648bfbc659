#pragma once
// The pair loop of spheres: geometry of every sphere-sphere pair in the neighbour list, the contact
// law, and the scatter of forces and torques (Newton's third law applied once per pair), threaded
// as every pair loop is (pair_loop_threads.h).
#include "bagnold/dem/contact/effective_mass.h"
#include "bagnold/dem/contact/law.h"
#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/dem/pair_loop_threads.h"

namespace bagnold::dem {

// finish(first, last) runs on chunks of particles once all forces are complete
// (for_each_row_in_parallel).
template <class Law, bool gather, class Finish>
void compute_contact_forces(ParticleStore& p, const LeesEdwardsBox& box, NeighborList& list, const Law& law,
                            double dt, int threads, ForceScratch& scratch, ContactSums* sums, Finish&& finish) {
  constexpr int h = Law::history_size;
  const std::uint32_t* row_begin = list.row_begin_data();
  const std::uint32_t* neighbor = list.neighbor_data();
  double* history = list.history_data();
  const Vec3* x = p.position.data();
  const Vec3* v = p.velocity.data();
  const Vec3* w = p.angular_velocity.data();
  const double* radius = p.radius.data();
  const double* mass = p.mass.data();

  for_each_row_in_parallel<gather>(p, list, threads, scratch, sums, [&](std::uint32_t i, const BlockAccumulator& F,
                                                                          const BlockAccumulator& T,
                                                                          ContactSums& local) {
    const Vec3 xi = x[i], vi = v[i], wi = w[i];
    const double ri = radius[i], mi = mass[i];
    Vec3 fi{}, ti{};
    for (std::uint32_t k = row_begin[i]; k < row_begin[i + 1]; ++k) {
      const std::uint32_t j = neighbor[k];
      const MinimumImage mim = box.minimum_image(xi, x[j]);
      const double rj = radius[j];
      const double rsum = ri + rj;
      const double r2 = norm2(mim.dx);
      double* hk = history + std::size_t(k) * h;
      if (r2 >= rsum * rsum) {
        for (int q = 0; q < h; ++q) hk[q] = 0.0;  // contact lost: its history ends
        continue;
      }
      const double r = std::sqrt(r2);
      contact::ContactGeometry g;
      g.normal = (1.0 / r) * mim.dx;
      g.overlap = rsum - r;
      g.r_eff = ri * rj / rsum;
      const double mj = mass[j];
      g.m_eff = contact::effective_mass(mi, mj);  // a fixed particle has infinite mass
      const double ai = ri - 0.5 * g.overlap, aj = rj - 0.5 * g.overlap;  // lever arms to the contact point
      Vec3 dv = vi - v[j];
      dv.x += mim.velocity_shift;
      const Vec3 vc = dv - cross(ai * wi + aj * w[j], g.normal);
      g.normal_velocity = dot(vc, g.normal);
      g.tangential_velocity = vc - g.normal_velocity * g.normal;
      g.relative_angular_velocity = wi - w[j];
      g.dt = dt;
      const contact::ContactForce c = law.evaluate(g, hk);
      fi += c.force;
      F[j] -= c.force;
      ti += ai * c.tangential_lever + c.rolling_torque;
      T[j] += aj * c.tangential_lever - c.rolling_torque;
      if constexpr (gather) {
        local.virial.add_outer(c.force, mim.dx);
        ++local.contacts;
        local.max_overlap_ratio = std::max(local.max_overlap_ratio, g.overlap / (2.0 * std::min(ri, rj)));
        local.max_approach_speed = std::max(local.max_approach_speed, -g.normal_velocity);
      }
    }
    F[i] += fi;
    T[i] += ti;
  }, finish);
}

template <class Law, bool gather>
void compute_contact_forces(ParticleStore& p, const LeesEdwardsBox& box, NeighborList& list, const Law& law,
                            double dt, int threads, ForceScratch& scratch, ContactSums* sums) {
  compute_contact_forces<Law, gather>(p, box, list, law, dt, threads, scratch, sums, NoFinish{});
}

}  // namespace bagnold::dem
