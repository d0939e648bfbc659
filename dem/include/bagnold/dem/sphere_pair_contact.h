#pragma once
// The contact of two spheres as the contact law sees it, for samplers that re-evaluate contacts on
// sampling steps: the same expressions as the pair loop (contact_force_loop.h), which keeps its own
// inlined copy because calling this from the loop measured about 30% slower (values re-read through
// the store on every pair). Change both together.
#include <optional>

#include "bagnold/dem/contact/effective_mass.h"
#include "bagnold/dem/contact/geometry.h"
#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/dem/particles.h"

namespace bagnold::dem {

struct SpherePairContact {
  contact::ContactGeometry geometry;
  // Distances from each centre to the contact point, the middle of the overlap along the normal:
  // a_i = r_i - delta/2, a_j = r_j - delta/2, m.
  double lever_i, lever_j;
};

// The contact of spheres i and j (j at the nearest image `mim`), or nothing when they do not touch.
inline std::optional<SpherePairContact> sphere_pair_contact(const ParticleStore& p, std::uint32_t i, std::uint32_t j,
                                                            const MinimumImage& mim, double dt) {
  const double ri = p.radius[i], rj = p.radius[j], rsum = ri + rj;
  const double r2 = norm2(mim.dx);
  if (r2 >= rsum * rsum) return std::nullopt;
  const double r = std::sqrt(r2);
  SpherePairContact c;
  contact::ContactGeometry& g = c.geometry;
  g.normal = (1.0 / r) * mim.dx;
  g.overlap = rsum - r;
  g.r_eff = ri * rj / rsum;
  const double mi = p.mass[i], mj = p.mass[j];
  g.m_eff = contact::effective_mass(mi, mj);  // a fixed particle has infinite mass
  c.lever_i = ri - 0.5 * g.overlap;
  c.lever_j = rj - 0.5 * g.overlap;
  Vec3 dv = p.velocity[i] - p.velocity[j];
  dv.x += mim.velocity_shift;
  const Vec3 vc = dv - cross(c.lever_i * p.angular_velocity[i] + c.lever_j * p.angular_velocity[j], g.normal);
  g.normal_velocity = dot(vc, g.normal);
  g.tangential_velocity = vc - g.normal_velocity * g.normal;
  g.relative_angular_velocity = p.angular_velocity[i] - p.angular_velocity[j];
  g.dt = dt;
  return c;
}

}  // namespace bagnold::dem
