#pragma once
// The two engines of the DEM chute (dem_chute.h), which its protocol runs alike: spheres, whose
// rough base is fixed spheres among the particles (fixed_particles.h), and rigid bodies of one
// shape, whose base is a wall of fixed spheres (walls/rigid_fixed_sphere_contacts.h). Each puts
// its particles at the layout's fill positions, bounds the box in y with the guard plane and the
// lid (the wall friction), applies gravity (tilted when the flow starts), and gives the
// homogenization library its particles (the base's included, as solid at rest) and contacts
// (the base's included) on sampling steps.
#include <algorithm>
#include <memory>
#include <vector>

#include "bagnold/dem/gravity.h"
#include "bagnold/dem/random.h"
#include "bagnold/dem/random_orientation.h"
#include "bagnold/dem/rigid/rigid_body_simulation.h"
#include "bagnold/dem/sphere_simulation.h"
#include "bagnold/dem/walls/rigid_fixed_sphere_contacts.h"
#include "bagnold/dem/walls/rigid_wall_contacts.h"
#include "bagnold/dem/walls/wall_contacts.h"
#include "bagnold/homogenization/engine_contact_samples.h"
#include "bagnold/homogenization/engine_particle_samples.h"
#include "dem_chute.h"
#include "sphere_contact_samples.h"

namespace bagnold::app {

// The chute's geometry: the base's fixed spheres, where the flowing particles start (their centres),
// and the walls that bound the box in y.
struct ChuteLayout {
  dem::ParticleStore base;
  std::vector<dem::Vec3> fill;
  dem::Vec3 box;
  double base_surface = 0.0, lid = 0.0;
};

// The guard plane under the base (wall 0: the floor a flat base's bed rests on) and the lid.
inline std::vector<dem::Wall> chute_walls(const ChuteLayout& c) {
  return {dem::Wall{dem::PlaneWall{{0, 0, 0}, {0, 1, 0}}}, dem::Wall{dem::PlaneWall{{0, c.lid, 0}, {0, -1, 0}}}};
}

// The y force of the guard plane on the particles at the last force evaluation (minus theirs on it):
// part of the base's load, all of it on a flat base. The lid's is not: it bounds the top, and what
// it pushes down (a grain bouncing off it) the base then carries as part of its load.
inline double floor_load(const dem::WallLoads& loads) { return -loads.force[0].y; }

// What a sampling step hands to the coarse graining and the velocity profile.
struct ChuteSample {
  std::vector<homogenization::ParticleSample> particles;  // the base's included
  std::vector<homogenization::ContactSample> contacts;
  std::vector<homogenization::ParticleSample> flowing;    // the flowing particles only
  double base_load = 0.0;  // the y force of the base's contacts (the floor's too) on the flowing particles, N
};

template <class Law>
class SphereChuteEngine {
 public:
  SphereChuteEngine(const ChuteLayout& c, const DemChuteSettings& s, const Law& law, double dt)
      : sim_(spheres(c, s), dem::LeesEdwardsBox(c.box, 0.0), law, dt, s.neighbor_skin * s.diameter, s.threads),
        walls_(std::make_shared<dem::WallContacts<Law>>(chute_walls(c), dem::with_wall_friction(law, s.wall_friction),
                                                         s.threads)),
        gravity_(std::make_shared<dem::Gravity>(dem::Gravity{{0, -s.gravity, 0}})), density_(s.material.density) {
    sim_.add_external_force([walls = walls_, gravity = gravity_, dt](dem::ParticleStore& p, double t) {
      walls->apply(p, dt, t);
      gravity->apply(p);
    });
  }

  void step(bool sample) { sim_.step(sample); }
  void set_gravity(const dem::Gravity& g) { *gravity_ = g; }
  const dem::ParticleStore& particles() const { return sim_.particles(); }
  // The pairs' largest overlap of the last gathered step; the walls' of the last step.
  double pair_overlap_ratio() const { return sim_.contact_sums().max_overlap_ratio; }
  double wall_overlap_ratio() const { return walls_->loads().max_overlap_ratio; }
  std::uint64_t steps() const { return sim_.steps(); }
  std::uint64_t neighbor_builds() const { return sim_.neighbors().builds(); }
  ChuteSample sample() const {
    const dem::ParticleStore& p = sim_.particles();
    ChuteSample out{sphere_samples(p, density_), sphere_contact_samples(sim_), {}};
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!dem::is_fixed(p, i)) out.flowing.push_back(out.particles[i]);
    for (const homogenization::ContactSample& k : out.contacts)  // force: on i from j
      if (dem::is_fixed(p, k.i) != dem::is_fixed(p, k.j)) out.base_load += dem::is_fixed(p, k.j) ? k.force.y : -k.force.y;
    out.base_load += floor_load(walls_->loads());
    return out;
  }

 private:
  static dem::ParticleStore spheres(const ChuteLayout& c, const DemChuteSettings& s) {
    dem::ParticleStore p = c.base;
    for (const dem::Vec3& x : c.fill) p.add_sphere(x, 0.5 * s.diameter, s.material.density, 0);
    return p;
  }

  dem::SphereSimulation<Law> sim_;
  std::shared_ptr<dem::WallContacts<Law>> walls_;
  std::shared_ptr<dem::Gravity> gravity_;  // normal to the base while settling
  double density_;
};

// Rigid bodies, started at the fill positions with random orientations (from the run's seed). The
// base's contacts use the particles' law, as the spheres' fixed spheres do in their pair loop.
template <class Shape, class Law>
class RigidChuteEngine {
 public:
  RigidChuteEngine(const ChuteLayout& c, const DemChuteSettings& s, const Shape& shape, const Law& law, double dt)
      : sim_(bodies(c, s, shape), shape, dem::LeesEdwardsBox(c.box, 0.0), law, dt, s.neighbor_skin * s.diameter,
             s.threads),
        walls_(std::make_shared<dem::RigidWallContacts<Shape, Law>>(
            chute_walls(c), shape, dem::with_wall_friction(law, s.wall_friction), s.threads)),
        base_(std::make_shared<dem::RigidFixedSphereContacts<Shape, Law>>(c.base.position, c.base.radius, c.box, shape,
                                                                          law, s.threads)),
        gravity_(std::make_shared<dem::Gravity>(dem::Gravity{{0, -s.gravity, 0}})),
        base_samples_(sphere_samples(c.base, s.material.density)), threads_(s.threads) {
    sim_.add_external_force([walls = walls_, base = base_, gravity = gravity_, dt](dem::RigidBodyStore& b, double t) {
      walls->apply(b, dt, t);
      base->apply(b, dt);
      gravity->apply(b.bodies);
    });
  }

  void step(bool sample) { sim_.step(sample); }
  void set_gravity(const dem::Gravity& g) { *gravity_ = g; }
  const dem::ParticleStore& particles() const { return sim_.particles(); }
  // The pairs' largest overlap of the last gathered step; the walls' and the base's of the last step.
  double pair_overlap_ratio() const { return sim_.contact_sums().max_overlap_ratio; }
  double wall_overlap_ratio() const {
    return std::max(walls_->loads().max_overlap_ratio, base_->loads().max_overlap_ratio);
  }
  std::uint64_t steps() const { return sim_.steps(); }
  std::uint64_t neighbor_builds() const { return sim_.neighbors().builds(); }
  // The bodies, then the base's spheres (index bodies + sphere); the contacts of the pair loop,
  // then those with the base, from the last force evaluation.
  ChuteSample sample() const {
    namespace hom = homogenization;
    const dem::RigidBodyStore& st = sim_.state();
    ChuteSample out;
    out.flowing = hom::particle_samples(st, sim_.shape(), threads_);
    out.particles = out.flowing;
    out.particles.insert(out.particles.end(), base_samples_.begin(), base_samples_.end());
    out.contacts = hom::rigid_contact_samples(st, sim_.shape(), sim_.box(), sim_.neighbors(), sim_.law(),
                                              sim_.time_step(), threads_);
    base_->for_each_contact([&](const auto& c) {
      hom::ContactSample k;
      k.i = c.body;
      k.j = st.size() + c.sphere;
      k.point = c.point;
      k.normal = c.normal;
      k.force = c.force;
      k.branch_i = c.point - st.bodies.position[c.body];
      k.branch_j = c.point - c.sphere_centre;
      k.branch = st.bodies.position[c.body] - c.sphere_centre;
      out.contacts.push_back(k);
      out.base_load += c.force.y;
    });
    out.base_load += floor_load(walls_->loads());
    return out;
  }

 private:
  static dem::RigidBodyStore bodies(const ChuteLayout& c, const DemChuteSettings& s, const Shape& shape) {
    dem::RigidBodyStore b;
    b.inertia = shape.principal_inertia(s.material.density);
    dem::Random random(s.seed + 2);
    for (const dem::Vec3& x : c.fill)
      b.add_body(x, dem::random_orientation(random), s.material.density * shape.volume(), shape.bounding_radius());
    return b;
  }

  dem::RigidBodySimulation<Shape, Law> sim_;
  std::shared_ptr<dem::RigidWallContacts<Shape, Law>> walls_;
  std::shared_ptr<dem::RigidFixedSphereContacts<Shape, Law>> base_;
  std::shared_ptr<dem::Gravity> gravity_;
  std::vector<homogenization::ParticleSample> base_samples_;
  int threads_;
};

}  // namespace bagnold::app
