#pragma once
// The homogenization library's records of a sphere simulation's current state: one ParticleSample
// per sphere and one ContactSample per touching pair of the neighbour list.
//
// The pair loop keeps no per-contact forces, so they are evaluated again here, with the same
// geometry and law, on a copy of each pair's history and with dt = 0: the tangential spring is not
// stretched further, so the force is the one the last step applied, up to the dashpot seeing
// v(t + dt) instead of v(t + dt/2). The simulation is left untouched.
// Fixed spheres (infinite mass) are recorded with the mass of their volume at `density` and zero
// velocity, so that coarse-grained densities count them as solid.
#include <cmath>
#include <numbers>
#include <vector>

#include "bagnold/dem/contact/effective_mass.h"
#include "bagnold/dem/fixed_particles.h"
#include "bagnold/dem/sphere_simulation.h"
#include "bagnold/homogenization/snapshot.h"

namespace bagnold::app {

inline std::vector<homogenization::ParticleSample> sphere_samples(const dem::ParticleStore& p, double density) {
  std::vector<homogenization::ParticleSample> out(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    homogenization::ParticleSample& s = out[i];
    const double r = p.radius[i];
    s.position = p.position[i];
    s.diameter = s.length = 2.0 * r;
    if (dem::is_fixed(p, i)) {
      s.mass = density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    } else {
      s.mass = p.mass[i];
      s.velocity = p.velocity[i];
      s.angular_velocity = p.angular_velocity[i];
    }
    s.axial_inertia = s.transverse_inertia = 0.4 * s.mass * r * r;
  }
  return out;
}

template <class Law>
std::vector<homogenization::ContactSample> sphere_contact_samples(const dem::SphereSimulation<Law>& sim) {
  const dem::ParticleStore& p = sim.particles();
  const dem::NeighborList& list = sim.neighbors();
  const std::uint32_t* row_begin = list.row_begin_data();
  const std::uint32_t* neighbor = list.neighbor_data();
  constexpr int h = Law::history_size;
  double history[h > 0 ? h : 1];
  std::vector<homogenization::ContactSample> out;
  for (std::uint32_t i = 0; i + 1 < list.row_begin().size(); ++i)
    for (std::uint32_t k = row_begin[i]; k < row_begin[i + 1]; ++k) {
      const std::uint32_t j = neighbor[k];
      const dem::MinimumImage mim = sim.box().minimum_image(p.position[i], p.position[j]);
      const double rsum = p.radius[i] + p.radius[j], dist = norm(mim.dx);
      if (dist >= rsum) continue;
      dem::contact::ContactGeometry g;
      g.normal = (1.0 / dist) * mim.dx;
      g.overlap = rsum - dist;
      g.r_eff = p.radius[i] * p.radius[j] / rsum;
      g.m_eff = dem::contact::effective_mass(p.mass[i], p.mass[j]);
      const double ai = p.radius[i] - 0.5 * g.overlap, aj = p.radius[j] - 0.5 * g.overlap;
      dem::Vec3 dv = p.velocity[i] - p.velocity[j];
      dv.x += mim.velocity_shift;
      const dem::Vec3 vc = dv - cross(ai * p.angular_velocity[i] + aj * p.angular_velocity[j], g.normal);
      g.normal_velocity = dot(vc, g.normal);
      g.tangential_velocity = vc - g.normal_velocity * g.normal;
      g.relative_angular_velocity = p.angular_velocity[i] - p.angular_velocity[j];
      g.dt = 0.0;
      for (int q = 0; q < h; ++q) history[q] = list.history()[std::size_t(k) * h + q];
      homogenization::ContactSample c;
      c.i = i;
      c.j = j;
      c.normal = g.normal;
      c.force = sim.law().evaluate(g, history).force;
      c.branch = mim.dx;
      c.branch_i = -ai * g.normal;
      c.branch_j = aj * g.normal;
      c.point = p.position[i] + c.branch_i;
      out.push_back(c);
    }
  return out;
}

}  // namespace bagnold::app
