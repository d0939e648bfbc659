#pragma once
// The sphere-wall contact loop, run after the sphere pair loop and kept apart from it. A wall is a
// body of infinite mass and radius, so the contact law sees r* = r_i and m* = m_i, and otherwise the
// same geometry as a pair (contact_force_loop.h): the contact point sits in the middle of the overlap,
// a lever arm a = r_i - delta/2 from the centre, and the relative velocity there is
//   v_c = v_i + a w_i x (-n) - v_wall(contact point),   with v_wall from the wall's motion,
// and the relative spin w_i - w_wall. The law is the particles' own composition with the wall
// material's parameters (e.g. its friction); history is kept per (particle tag, wall, feature).
// A triangle mesh may touch a sphere at several places (mesh_wall.h), each a contact of its own.
// Fixed particles (infinite mass) do not touch walls.
//
// Threads: the particles are cut into contiguous blocks, one per thread, and each particle's wall
// contacts are found and evaluated by the thread of its block, which alone writes its force and
// torque, adding them in the same order (wall by wall, a mesh's contacts nearest first) whatever
// the number of threads. Only the contact history, a hash map, is shared: it is looked up between
// the two parallel phases, serially, in a pass over the contacts found (few against the distance
// tests of every particle with every wall). The walls' loads are summed afterwards, serially, in
// particle order. Trajectories and loads are therefore bitwise the same for every thread count.
#include <algorithm>
#include <vector>

#include "bagnold/dem/contact/geometry.h"
#include "bagnold/dem/fixed_particles.h"
#include "bagnold/dem/thread_blocks.h"
#include "bagnold/dem/walls/wall.h"
#include "bagnold/dem/walls/wall_contact_history.h"
#include "bagnold/dem/walls/wall_contact_law.h"
#include "bagnold/dem/walls/wall_contact_evaluation.h"
#include "bagnold/dem/walls/wall_history_attachment.h"
#include "bagnold/dem/walls/wall_loads.h"

namespace bagnold::dem {

template <class Law>
class WallContacts {
 public:
  WallContacts(std::vector<Wall> walls, Law law, int threads = 1)
      : walls_(std::move(walls)), law_(law), threads_(std::max(1, threads)) {
    loads_.clear(walls_.size());
  }

  // Adds the wall forces and torques on the particles at time t (the walls placed by their motion);
  // dt is the time step the springs are incremented by.
  void apply(ParticleStore& p, double dt, double t) {
    place_walls(walls_, t, placed_);
    evaluate_wall_contacts(
        p.size(), threads_, walls_.size(), history_, scratch_,
        [&](std::size_t first, std::size_t last, std::vector<Pending>& out) { find_touches(p, first, last, out); },
        [&](std::vector<Pending>& block) { attach_history(p, block); },
        [&](Pending& c) { return add_contact(p, c, dt, t); },
        [&](const Pending& c) { return c.touch.overlap / (2.0 * p.radius[c.particle]); }, loads_);
  }

  const std::vector<Wall>& walls() const { return walls_; }
  const WallLoads& loads() const { return loads_; }
  std::size_t history_entries() const { return history_.size(); }

 private:
  using PlacedShape = std::variant<PlaneWall, RectangleWall, ConeWall, PlacedMesh>;

  // A contact found in the first phase, its history attached in the second, its load on the wall
  // stored in the third.
  struct Pending {
    std::uint32_t particle, wall, feature;
    WallTouch touch;
    double* history = nullptr;
    WallContactLoad load;
  };

  // The touches of particles [first, last), wall by wall.
  void find_touches(const ParticleStore& p, std::size_t first, std::size_t last, std::vector<Pending>& out) const {
    out.clear();
    std::vector<MeshTouch> mesh_touches;
    for (std::size_t w = 0; w < placed_.size(); ++w)
      std::visit(
          [&](const auto& shape) {
            for (std::size_t i = first; i < last; ++i) {
              if (is_fixed(p, i)) continue;
              if constexpr (requires(std::vector<MeshTouch>& m) { shape.touches(Vec3{}, 0.0, m); }) {
                mesh_touches.clear();
                shape.touches(p.position[i], p.radius[i], mesh_touches);
                for (const MeshTouch& m : mesh_touches)
                  out.push_back({std::uint32_t(i), std::uint32_t(w), m.triangle, m.touch, nullptr, {}});
              } else {
                const WallTouch touch = shape.touch(p.position[i], p.radius[i]);
                if (touch.touching) out.push_back({std::uint32_t(i), std::uint32_t(w), 0, touch, nullptr, {}});
              }
            }
          },
          placed_[w]);
  }

  // The springs of each contact (wall_history_attachment.h); a new mesh contact may inherit those of
  // a triangle sharing a vertex with its own.
  void attach_history(const ParticleStore& p, std::vector<Pending>& found) {
    if constexpr (Law::history_size > 0)
      attach_wall_history(
          history_, p.tag, found, placed_,
          [](const MeshWall& mesh, std::uint32_t tri, std::vector<std::uint32_t>& out) {
            out.assign(mesh.neighbours_begin(tri), mesh.neighbours_end(tri));
          },
          related_);
  }

  // Adds the contact's force and torque to its particle; returns its load on the wall.
  WallContactLoad add_contact(ParticleStore& p, Pending& c, double dt, double t) const {
    const WallMotion& motion = walls_[c.wall].motion;
    const std::size_t i = c.particle;
    const double r = p.radius[i];
    contact::ContactGeometry g;
    g.normal = c.touch.normal;
    g.overlap = c.touch.overlap;
    g.r_eff = r;
    g.m_eff = p.mass[i];
    const double a = r - 0.5 * g.overlap;
    const Vec3 point = p.position[i] - a * g.normal;
    const Vec3 vc = p.velocity[i] - cross(a * p.angular_velocity[i], g.normal) - motion.surface_velocity(point, t);
    const contact::ContactForce f =
        evaluate_wall_contact(law_, g, vc, p.angular_velocity[i] - motion.angular_velocity, dt, c.history);
    p.force[i] += f.force;
    p.torque[i] += a * f.tangential_lever + f.rolling_torque;
    return wall_contact_load(f.force, f.rolling_torque, point, motion.pivot_at(t));
  }

  std::vector<Wall> walls_;
  Law law_;
  int threads_;
  WallContactHistory<(Law::history_size > 0 ? Law::history_size : 1)> history_;
  WallLoads loads_;
  std::vector<PlacedShape> placed_;              // the walls at the time of the evaluation
  WallContactScratch<Pending> scratch_;
  std::vector<std::uint32_t> related_;           // a new mesh contact's neighbouring triangles
};

}  // namespace bagnold::dem
