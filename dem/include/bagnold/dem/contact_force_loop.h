#pragma once
// The pair loop: geometry of every sphere-sphere pair in the neighbour list, the contact law, and
// the scatter of forces and torques (Newton's third law applied once per pair).
//
// Parallel and deterministic: rows are split into as many contiguous blocks as threads, balanced by
// pair count; each thread accumulates into its own force/torque arrays, and these are summed in
// thread order. For a given thread count every sum is carried out in the same order, so results
// are bitwise reproducible; another thread count changes the order of additions only (round-off).
#include <omp.h>

#include <algorithm>
#include <vector>

#include "bagnold/dem/contact/law.h"
#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/dem/neighbor_list.h"
#include "bagnold/dem/particles.h"

namespace bagnold::dem {

// Observables gathered by the pair loop on sampling steps only, so other steps pay nothing.
struct ContactSums {
  Tensor3 virial;               // sum over contacts of F_ij (x) r_ij, r_ij = x_i - x_j (nearest image), N m
  std::size_t contacts = 0;     // pairs in contact
  double max_overlap_ratio = 0; // largest delta / (smaller diameter of the pair)
  double max_approach_speed = 0;  // largest -(v_i - v_j).n among contacts, m/s

  void merge(const ContactSums& o) {
    virial += o.virial;
    contacts += o.contacts;
    max_overlap_ratio = std::max(max_overlap_ratio, o.max_overlap_ratio);
    max_approach_speed = std::max(max_approach_speed, o.max_approach_speed);
  }
};

// Per-thread accumulation buffers, kept between steps to avoid reallocation.
class ForceScratch {
 public:
  void prepare(int threads, std::size_t particles, const NeighborList& list) {
    if (int(force_.size()) != threads - 1 || (threads > 1 && force_[0].size() != particles)) {
      force_.assign(threads - 1, std::vector<Vec3>(particles));
      torque_.assign(threads - 1, std::vector<Vec3>(particles));
    }
    if (builds_seen_ != list.builds() || int(block_begin_.size()) != threads + 1) {
      // Split rows so that each thread gets about the same number of pairs.
      block_begin_.assign(threads + 1, std::uint32_t(list.rows()));
      block_begin_[0] = 0;
      const std::uint32_t* rb = list.row_begin_data();
      const std::size_t pairs = list.pairs();
      std::size_t row = 0;
      for (int t = 1; t < threads; ++t) {
        const std::size_t target = pairs * t / threads;
        while (row < list.rows() && rb[row] < target) ++row;
        block_begin_[t] = std::uint32_t(row);
      }
      builds_seen_ = list.builds();
    }
  }
  std::vector<std::vector<Vec3>> force_, torque_;
  std::vector<std::uint32_t> block_begin_;
  std::size_t builds_seen_ = ~std::size_t(0);
};

template <class Law, bool gather>
void compute_contact_forces(ParticleStore& p, const LeesEdwardsBox& box, NeighborList& list, const Law& law,
                            double dt, int threads, ForceScratch& scratch, ContactSums* sums) {
  const std::size_t n = p.size();
  scratch.prepare(threads, n, list);
  std::vector<ContactSums> thread_sums(gather ? threads : 0);
  constexpr int h = Law::history_size;
  const std::uint32_t* row_begin = list.row_begin_data();
  const std::uint32_t* neighbor = list.neighbor_data();
  double* history = list.history_data();
  const Vec3* x = p.position.data();
  const Vec3* v = p.velocity.data();
  const Vec3* w = p.angular_velocity.data();
  const double* radius = p.radius.data();
  const double* mass = p.mass.data();

#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    Vec3* F = t == 0 ? p.force.data() : scratch.force_[t - 1].data();
    Vec3* T = t == 0 ? p.torque.data() : scratch.torque_[t - 1].data();
    std::fill_n(F, n, Vec3{});
    std::fill_n(T, n, Vec3{});
#pragma omp barrier
    ContactSums local;
    for (std::uint32_t i = scratch.block_begin_[t]; i < scratch.block_begin_[t + 1]; ++i) {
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
        g.m_eff = mi * mj / (mi + mj);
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
    }
    if constexpr (gather) thread_sums[t] = local;
#pragma omp barrier
    // Sum the other threads' buffers into the particle arrays, in thread order.
    if (threads > 1) {
#pragma omp for schedule(static)
      for (std::size_t i = 0; i < n; ++i)
        for (int s = 0; s < threads - 1; ++s) {
          p.force[i] += scratch.force_[s][i];
          p.torque[i] += scratch.torque_[s][i];
        }
    }
  }
  if constexpr (gather) {
    *sums = ContactSums{};
    for (const auto& s : thread_sums) sums->merge(s);
  }
}

}  // namespace bagnold::dem
