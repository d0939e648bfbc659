#include "bagnold/dem/rigid/rigid_packing.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "bagnold/dem/contact/restitution.h"
#include "bagnold/dem/random.h"
#include "bagnold/dem/random_orientation.h"
#include "bagnold/dem/rigid/rigid_body_simulation.h"

namespace bagnold::dem {
namespace {

constexpr double rsa_fraction = 0.25;
constexpr int nematic_spin_rounds = 200;     // RigidPackingStart::nematic (rigid_packing.h)
constexpr double nematic_spin_turn = 0.5;    // rad

// `scales`: of each body, or empty for one size.
template <class Shape>
RigidBodyStore random_sequential_addition(const Shape& shape, std::size_t number, const std::vector<double>& scales,
                                          double density, const Vec3& L, RigidPackingStart start, Random& rng) {
  const double largest = scales.empty() ? 1.0 : *std::max_element(scales.begin(), scales.end());
  const double reach = 2.0 * largest * shape.bounding_radius();
  const int nx = std::max(1, int(L.x / reach)), ny = std::max(1, int(L.y / reach)), nz = std::max(1, int(L.z / reach));
  std::vector<std::vector<std::uint32_t>> grid(std::size_t(nx) * ny * nz);
  const auto cell = [&](int cx, int cy, int cz) -> auto& {
    cx = (cx % nx + nx) % nx; cy = (cy % ny + ny) % ny; cz = (cz % nz + nz) % nz;
    return grid[(std::size_t(cz) * ny + cy) * nx + cx];
  };
  const LeesEdwardsBox box(L, 0.0);
  RigidBodyStore s;
  s.inertia = shape.principal_inertia(density);
  for (std::size_t k = 0; k < number; ++k) {
    const double s_k = scales.empty() ? 1.0 : scales[k];
    const Shape shape_k = scales.empty() ? shape : shape.scaled(s_k);
    const double mass = density * shape_k.volume();
    bool placed = false;
    for (int attempt = 0; attempt < 200'000 && !placed; ++attempt) {
      const Vec3 x{rng.uniform(0, L.x), rng.uniform(0, L.y), rng.uniform(0, L.z)};
      const Quaternion q = start == RigidPackingStart::isotropic ? random_orientation(rng) : Quaternion{};
      const auto body = shape_k.posed(x, q);
      const int cx = std::min(nx - 1, int(x.x / L.x * nx)), cy = std::min(ny - 1, int(x.y / L.y * ny)),
                cz = std::min(nz - 1, int(x.z / L.z * nz));
      bool free = true;
      for (int dx = -1; dx <= 1 && free; ++dx)
        for (int dy = -1; dy <= 1 && free; ++dy)
          for (int dz = -1; dz <= 1 && free; ++dz)
            for (std::uint32_t j : cell(cx + dx, cy + dy, cz + dz)) {
              const Vec3 d = box.minimum_image(x, s.bodies.position[j]).dx;
              const double reach_kj = shape_k.bounding_radius() + s.bodies.radius[j];
              if (norm2(d) >= reach_kj * reach_kj) continue;
              if (Shape::intersect(body, s.shape_of(shape, j).posed(x - d, s.orientation[j]))) {
                free = false;
                break;
              }
            }
      if (!free) continue;
      cell(cx, cy, cz).push_back(std::uint32_t(s.size()));
      s.add_body(x, q, mass, shape_k.bounding_radius(), s_k);
      placed = true;
    }
    if (!placed) throw std::runtime_error("random sequential addition failed to place a body");
  }
  return s;
}

// Frictionless soft bodies in units of the smallest body's mass and a spring of time scale tau = 1:
// the smallest effective mass of a contact (at the tip of a rod of aspect ratio 6) is about m/8, so
// dt = 0.05 tau still resolves the shortest contact in some 20 steps (of a size spread too).
using RelaxLaw = contact::ContactLaw<contact::HookeNormal, contact::RestitutionDamping, contact::NoTangential,
                                     contact::NoRolling>;
constexpr double relaxation_time_step = 0.05;

// The shape as the relaxation sees it. Cylinders skip the tracking's global re-check of overlaps
// beyond 2% of their smallest dimension (track_cylinder_contact): a compression step of 0.02 in nu
// shortens every distance by ~1.2%, so the contacts of long rods that meet end-on or at an angle
// start up to 1.2% of their length (7% of the diameter at aspect ratio 6) deep, and the re-check,
// ~0.15 ms a call, ran for each at every step until the relaxation brought it below 2%: 300
// cylinders of aspect ratio 6 from the nematic start had not reached nu = 0.55 after 15 minutes
// (now 41 CPU s). The relaxation only needs the bodies pushed apart, and an overestimated overlap
// (all that the re-check guards against) only makes it relax longer: the packing's overlaps are
// measured by the same contacts, so they are never underestimated.
struct RelaxedCylinder : CylinderBody {
  static shapes::ShapeContact contact(const Posed& i, const Posed& j, double* state) {
    return shapes::track_cylinder_contact(i, j, state, false);
  }
  RelaxedCylinder scaled(double s) const { return {CylinderBody::scaled(s)}; }
};
template <class Shape>
using RelaxationShape = std::conditional_t<std::is_same_v<Shape, CylinderBody>, RelaxedCylinder, Shape>;

template <class Shape>
RigidBodySimulation<RelaxationShape<Shape>, RelaxLaw> soft_body_simulation(RigidBodyStore&& s, const Shape& shape,
                                                                           const Vec3& L, int threads) {
  const double m = *std::min_element(s.bodies.mass.begin(), s.bodies.mass.end());
  const RelaxLaw law{{m}, {contact::damping_for_restitution(0.3, contact::ElasticExponent::linear)}, {}, {}};
  return RigidBodySimulation<RelaxationShape<Shape>, RelaxLaw>(std::move(s), RelaxationShape<Shape>{shape},
                                                               LeesEdwardsBox(L, 0.0), law, relaxation_time_step,
                                                               0.3 * shape.smallest_dimension(), threads);
}

// Sends the request's progress callback the packing's state: solid fraction and target, spin rounds.
class ProgressReporter {
 public:
  ProgressReporter(const RigidPackingRequest& q, double nu) : progress_(q.progress) {
    state_.solid_fraction = nu;
    state_.target = q.solid_fraction;
  }
  void set_solid_fraction(double nu) { state_.solid_fraction = nu; }
  void set_spin_rounds(int done, int of) { state_.spin_round = done, state_.spin_rounds = of; }
  void report(double overlap, double tolerance) {
    if (!progress_) return;
    state_.overlap = overlap, state_.tolerance = tolerance;
    progress_(state_);
  }

 private:
  std::function<void(const RigidPackingProgress&)> progress_;
  RigidPackingProgress state_;
};

// Quenched soft-body dynamics (velocities and angular momenta zeroed every 20 steps) until the
// largest overlap is below the tolerance.
template <class Shape>
double relax_overlaps(RigidBodyStore& s, const Shape& shape, const Vec3& L, double tolerance, int threads,
                      ProgressReporter& progress) {
  auto sim = soft_body_simulation(std::move(s), shape, L, threads);
  const auto quench = [&sim] {
    RigidBodyStore& q = sim.state();
    std::fill(q.bodies.velocity.begin(), q.bodies.velocity.end(), Vec3{});
    std::fill(q.bodies.angular_velocity.begin(), q.bodies.angular_velocity.end(), Vec3{});
    std::fill(q.angular_momentum.begin(), q.angular_momentum.end(), Vec3{});
  };
  double overlap = 1.0;
  for (int chunk = 0; chunk < 4000; ++chunk) {
    for (int k = 0; k < 19; ++k) sim.step(false);
    sim.step(true);
    quench();
    overlap = sim.contact_sums().max_overlap_ratio;
    progress.report(overlap, tolerance);
    if (overlap < tolerance) break;
  }
  s = std::move(sim.state());
  return overlap;
}

// Randomises the orientations of a packing by spins: each round gives every body an angular
// velocity of random direction and of the magnitude that would turn it by `turn` rad in the round's
// steps of free rotation, and runs the soft-body dynamics for that round (the contacts stop what the
// cage of neighbours does not allow). Every `rounds_per_relaxation` rounds the overlaps this
// creates are relaxed below 2% of the smallest dimension, so that they never grow beyond what the
// quenched relaxation removes quickly.
template <class Shape>
void spin_orientations(RigidBodyStore& s, const Shape& shape, const Vec3& L, int rounds, double turn, Random& rng,
                       int threads, ProgressReporter& progress) {
  constexpr int steps_per_round = 40, rounds_per_relaxation = 20;
  const double speed = turn / (steps_per_round * relaxation_time_step);
  for (int done = 0; done < rounds; done += rounds_per_relaxation) {
    auto sim = soft_body_simulation(std::move(s), shape, L, threads);
    for (int round = done; round < std::min(rounds, done + rounds_per_relaxation); ++round) {
      RigidBodyStore& q = sim.state();
      for (std::size_t k = 0; k < q.size(); ++k) {
        q.bodies.velocity[k] = {};
        q.set_angular_velocity(k, speed * rotate(random_orientation(rng), Vec3{0, 0, 1}));
      }
      for (int k = 0; k < steps_per_round; ++k) sim.step(false);
    }
    s = std::move(sim.state());
    progress.set_spin_rounds(std::min(rounds, done + rounds_per_relaxation), rounds);
    relax_overlaps(s, shape, L, 0.02, threads, progress);
  }
}

}  // namespace

template <class Shape>
RigidPacking generate_rigid_packing(const Shape& shape, const RigidPackingRequest& q) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument("rigid packing: " + what); };
  if (q.number < 2) fail("need at least 2 bodies");
  if (!(q.solid_fraction > 0.0 && q.solid_fraction <= max_rigid_packing_fraction)) {
    std::ostringstream m;
    m << "solid fraction " << q.solid_fraction << " is outside (0, " << max_rigid_packing_fraction << "]";
    fail(m.str());
  }
  if (!(q.density > 0.0)) fail("density must be positive");
  if (!(q.size_spread >= 0.0 && q.size_spread < 0.5)) fail("size spread must be in [0, 0.5)");

  Random rng(q.seed);
  std::vector<double> scales;
  if (q.size_spread > 0.0) {
    scales.resize(q.number);
    for (double& s : scales) s = 1.0 + q.size_spread * (2.0 * rng.uniform() - 1.0);
  }
  const double solid_volume = dem::solid_volume(scales, q.number, shape.volume());
  const double aspect_volume = q.box_aspect.x * q.box_aspect.y * q.box_aspect.z;
  const auto box_for = [&](double nu) { return std::cbrt(solid_volume / nu / aspect_volume) * q.box_aspect; };
  double nu = std::min(q.solid_fraction, rsa_fraction);
  Vec3 L = box_for(nu);
  RigidBodyStore s = random_sequential_addition(shape, q.number, scales, q.density, L, q.start, rng);

  ProgressReporter progress(q, nu);
  double overlap = 0.0;
  while (nu < q.solid_fraction) {
    const double nu_next = std::min(q.solid_fraction, nu + 0.02);
    const double scale = std::cbrt(nu / nu_next);
    for (Vec3& x : s.bodies.position) x *= scale;
    L *= scale;
    nu = nu_next;
    progress.set_solid_fraction(nu);
    overlap = relax_overlaps(s, shape, L, nu < q.solid_fraction ? 0.02 : q.overlap_tolerance, q.threads, progress);
  }
  if (q.start == RigidPackingStart::nematic) {
    spin_orientations(s, shape, L, nematic_spin_rounds, nematic_spin_turn, rng, q.threads, progress);
    overlap = relax_overlaps(s, shape, L, q.overlap_tolerance, q.threads, progress);
  }
  if (overlap > q.overlap_tolerance) {
    std::ostringstream m;
    m << "compression to solid fraction " << q.solid_fraction << " left overlaps of " << overlap
      << " of the smallest body dimension (tolerance " << q.overlap_tolerance << ")";
    throw std::runtime_error(m.str());
  }
  return {std::move(s), L, overlap};
}

template RigidPacking generate_rigid_packing(const SpherocylinderBody&, const RigidPackingRequest&);
template RigidPacking generate_rigid_packing(const CylinderBody&, const RigidPackingRequest&);
template RigidPacking generate_rigid_packing(const GluedSphereRodBody&, const RigidPackingRequest&);
template RigidPacking generate_rigid_packing(const SuperquadricBody&, const RigidPackingRequest&);

}  // namespace bagnold::dem
