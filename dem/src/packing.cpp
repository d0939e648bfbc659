#include "bagnold/dem/packing.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "bagnold/dem/contact/law.h"
#include "bagnold/dem/contact/restitution.h"
#include "bagnold/dem/random.h"
#include "bagnold/dem/sphere_simulation.h"

namespace bagnold::dem {

namespace {

constexpr double rsa_fraction = 0.30;

double sphere_volume(double d) { return std::numbers::pi / 6.0 * d * d * d; }

// Random sequential addition into a periodic box (no shear), checked against a cell grid.
ParticleStore random_sequential_addition(const std::vector<double>& diameters, const Vec3& L, double density,
                                         Random& rng) {
  const double d_max = *std::max_element(diameters.begin(), diameters.end());
  const int nx = std::max(1, int(L.x / d_max)), ny = std::max(1, int(L.y / d_max)), nz = std::max(1, int(L.z / d_max));
  std::vector<std::vector<std::uint32_t>> grid(std::size_t(nx) * ny * nz);
  const auto cell = [&](int cx, int cy, int cz) -> auto& {
    cx = (cx % nx + nx) % nx; cy = (cy % ny + ny) % ny; cz = (cz % nz + nz) % nz;
    return grid[(std::size_t(cz) * ny + cy) * nx + cx];
  };
  const LeesEdwardsBox box(L, 0.0);
  ParticleStore p;
  for (double d : diameters) {
    const double r = 0.5 * d;
    bool placed = false;
    for (int attempt = 0; attempt < 1'000'000 && !placed; ++attempt) {
      const Vec3 x{rng.uniform(0, L.x), rng.uniform(0, L.y), rng.uniform(0, L.z)};
      const int cx = std::min(nx - 1, int(x.x / L.x * nx)), cy = std::min(ny - 1, int(x.y / L.y * ny)),
                cz = std::min(nz - 1, int(x.z / L.z * nz));
      bool free = true;
      for (int dx = -1; dx <= 1 && free; ++dx)
        for (int dy = -1; dy <= 1 && free; ++dy)
          for (int dz = -1; dz <= 1 && free; ++dz)
            for (std::uint32_t j : cell(cx + dx, cy + dy, cz + dz)) {
              const double contact = r + p.radius[j];
              if (norm2(box.minimum_image(x, p.position[j]).dx) < contact * contact) { free = false; break; }
            }
      if (!free) continue;
      cell(cx, cy, cz).push_back(std::uint32_t(p.size()));
      p.add_sphere(x, r, density);
      placed = true;
    }
    if (!placed) throw std::runtime_error("random sequential addition failed to place a sphere");
  }
  return p;
}

// Damped frictionless soft-sphere dynamics until the largest overlap is below the tolerance.
double relax_overlaps(ParticleStore& p, const Vec3& L, double mean_diameter, double tolerance, int threads) {
  using RelaxLaw = contact::ContactLaw<contact::HookeNormal, contact::RestitutionDamping, contact::NoTangential,
                                       contact::NoRolling>;
  // Units: the mean sphere's mass and a spring giving a unit contact time scale; a strong viscous drag
  // (relaxation time of a few contact times) removes the kinetic energy the overlaps release.
  const double m = p.mass[0];
  const double tau = 1.0;
  RelaxLaw law{{m / (tau * tau)}, {contact::damping_for_restitution(0.3, contact::ElasticExponent::linear)}, {}, {}};
  for (Vec3& v : p.velocity) v = {};
  SphereSimulation<RelaxLaw> sim(std::move(p), LeesEdwardsBox(L, 0.0), law, 0.1 * tau, 0.3 * mean_diameter, threads);
  const double drag_rate = 1.0 / (3.0 * tau);
  sim.add_external_force([drag_rate](ParticleStore& q, double) {
    for (std::size_t i = 0; i < q.size(); ++i) q.force[i] -= (drag_rate * q.mass[i]) * q.velocity[i];
  });
  double overlap = 1.0;
  for (int chunk = 0; chunk < 2000; ++chunk) {
    for (int s = 0; s < 99; ++s) sim.step(false);
    sim.step(true);
    overlap = sim.contact_sums().max_overlap_ratio;
    if (overlap < tolerance) break;
  }
  p = std::move(sim.particles());
  for (Vec3& v : p.velocity) v = {};
  for (Vec3& w : p.angular_velocity) w = {};
  return overlap;
}

}  // namespace

Packing generate_packing(const PackingRequest& q) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("packing: " + what); };
  if (q.number < 2) fail("need at least 2 particles");
  if (!(q.solid_fraction > 0.0 && q.solid_fraction <= max_packing_fraction)) {
    std::ostringstream m;
    m << "solid fraction " << q.solid_fraction << " is outside (0, " << max_packing_fraction << "]";
    fail(m.str());
  }
  if (!(q.size_spread >= 0.0 && q.size_spread < 0.5)) fail("size spread must be in [0, 0.5)");
  if (!(q.diameter > 0.0 && q.density > 0.0)) fail("diameter and density must be positive");

  Random rng(q.seed);
  std::vector<double> diameters(q.number, q.diameter);
  if (q.size_spread > 0.0)
    for (double& d : diameters) d = q.diameter * (1.0 + q.size_spread * (2.0 * rng.uniform() - 1.0));
  double solid_volume = 0.0;
  for (double d : diameters) solid_volume += sphere_volume(d);
  // Insert large spheres first: RSA of a mixture stays efficient that way.
  std::sort(diameters.begin(), diameters.end(), std::greater<>());

  const double aspect_volume = q.box_aspect.x * q.box_aspect.y * q.box_aspect.z;
  const auto box_for = [&](double nu) { return std::cbrt(solid_volume / nu / aspect_volume) * q.box_aspect; };
  double nu = std::min(q.solid_fraction, rsa_fraction);
  Vec3 L = box_for(nu);
  ParticleStore p = random_sequential_addition(diameters, L, q.density, rng);

  double overlap = 0.0;
  while (nu < q.solid_fraction) {
    const double nu_next = std::min(q.solid_fraction, nu + 0.02);
    const double s = std::cbrt(nu / nu_next);
    for (Vec3& x : p.position) x *= s;
    L *= s;
    nu = nu_next;
    overlap = relax_overlaps(p, L, q.diameter, nu < q.solid_fraction ? 0.02 : q.overlap_tolerance, q.threads);
  }
  if (overlap > q.overlap_tolerance) {
    std::ostringstream m;
    m << "compression to solid fraction " << q.solid_fraction << " left overlaps of " << overlap
      << " diameters (tolerance " << q.overlap_tolerance << "): the packing is too close to jamming";
    throw std::runtime_error(m.str());
  }
  return {std::move(p), L, overlap};
}

}  // namespace bagnold::dem
