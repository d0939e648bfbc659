#pragma once
// The wall-contact loop of rigid non-spherical bodies of one shape, the counterpart of the spheres'
// WallContacts (wall_contacts.h) and run, like it, after the pair loop. Where each body touches each
// wall is rigid_wall_touches.h (several contacts per body and wall: a rod lying flat touches a plane
// at both ends of its bottom line, a glued rod through each of its spheres). Each contact is then
// what a rigid pair contact is (rigid/rigid_pair_contact.h) with a body j of infinite mass and
// inertia that moves with the wall (rigid_wall_contact_force.h):
//   lever arm b = c - x, c the contact point (the middle of the overlap), x the centre of mass;
//   relative velocity v_c = v + w x b - v_wall(c), relative spin w - w_wall;
//   1/m* = 1/m + (b x n) . I^-1 (b x n),   R* = min(R*_contact, r)  (r the cross-section radius,
//   the cap of the pairs: a flat face on a plane is a conformal contact, R* infinite);
//   force F on the body, torque b x F (+ the rolling torque).
// The law is the pairs' law with the wall material's parameters. Spring history is kept per (body
// tag, wall, feature) exactly as for spheres, the feature naming the body point and, on a mesh, the
// triangle, so that a contact moving onto a neighbouring triangle keeps its springs.
//
// Threads, as for spheres: the bodies are cut into contiguous blocks, one per thread; each body's
// contacts are found and evaluated by the thread of its block, which alone writes its force and
// torque, in the same order (wall by wall, in each wall the features in order) whatever the number
// of threads; the history is attached serially in between; the walls' loads are summed serially in
// body order. Trajectories and loads are bitwise the same for every thread count.
//
// Bodies of several sizes (RigidBodyStore::scale) touch as their scaled shapes, within their own
// bounding radii, with the cap and the overlap scale of their own cross-section.
#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "bagnold/dem/contact/geometry.h"
#include "bagnold/dem/rigid/rigid_bodies.h"
#include "bagnold/dem/walls/rigid_cone_touches.h"
#include "bagnold/dem/walls/rigid_wall_contact_force.h"
#include "bagnold/dem/walls/rigid_wall_touches.h"
#include "bagnold/dem/walls/wall.h"
#include "bagnold/dem/walls/wall_contact_history.h"
#include "bagnold/dem/walls/wall_contact_evaluation.h"
#include "bagnold/dem/walls/wall_history_attachment.h"
#include "bagnold/dem/walls/wall_loads.h"

namespace bagnold::dem {

template <class Shape, class Law>
class RigidWallContacts {
 public:
  RigidWallContacts(std::vector<Wall> walls, const Shape& shape, Law law, int threads = 1)
      : walls_(std::move(walls)), shape_(shape), law_(law), threads_(std::max(1, threads)) {
    loads_.clear(walls_.size());
  }

  // Adds the wall forces and torques on the bodies at time t (the walls placed by their motion);
  // dt is the time step the springs are incremented by. Throws std::invalid_argument where a mesh
  // wall's reach is below a body's own bounding radius (the body's scale times the shape's: a mesh
  // lists only the triangles within its reach, so it must be built with the largest body's).
  void apply(RigidBodyStore& s, double dt, double t) {
    place_walls(walls_, t, placed_);
    const double smallest = shape_.smallest_dimension();
    evaluate_wall_contacts(
        s.size(), threads_, walls_.size(), history_, scratch_,
        [&](std::size_t first, std::size_t last, std::vector<Pending>& out) { find_touches(s, first, last, out); },
        [&](std::vector<Pending>& block) { attach_history(s.bodies, block); },
        [&](const Pending& c) { return add_contact(s, c, dt, t); },
        [&](const Pending& c) { return c.contact.overlap / (s.scale_of(c.particle) * smallest); },
        loads_);
  }

  const std::vector<Wall>& walls() const { return walls_; }
  // As for spheres (the torques about each wall's reference point); max_overlap_ratio is over the
  // shape's smallest dimension.
  const WallLoads& loads() const { return loads_; }
  std::size_t history_entries() const { return history_.size(); }

 private:
  using PlacedShape = std::variant<PlaneWall, RectangleWall, ConeWall, PlacedMesh>;

  struct Pending {
    std::uint32_t particle, wall, feature;  // particle: the body's index
    shapes::ShapeContact contact;
    double* history = nullptr;
    WallContactLoad load;
  };

  // The touches of bodies [first, last), wall by wall.
  void find_touches(const RigidBodyStore& s, std::size_t first, std::size_t last, std::vector<Pending>& out) const {
    out.clear();
    const double unit_reach = shape_.bounding_radius();
    const bool sized = s.sized();
    for (std::size_t w = 0; w < placed_.size(); ++w)
      std::visit(
          [&](const auto& wall) {
            for (std::size_t i = first; i < last; ++i) {
              const Vec3& x = s.bodies.position[i];
              const Shape shape = s.shape_of(shape_, i);
              const double reach = sized ? s.bodies.radius[i] : unit_reach;
              const auto push = [&](std::uint32_t feature, const shapes::ShapeContact& c) {
                out.push_back({std::uint32_t(i), std::uint32_t(w), feature, c, nullptr, {}});
              };
              using W = std::decay_t<decltype(wall)>;
              if constexpr (std::is_same_v<W, PlacedMesh>) {
                // The body carried back to the mesh's frame at t = 0, the contacts forward from it.
                const WallMotion& motion = wall.motion;
                const Vec3 x0 = motion.pivot + motion.rotate(x - motion.pivot_at(wall.t), -wall.t);
                const Quaternion q0 = motion.rotation(-wall.t) * s.orientation[i];
                // (Within round-off: a body's bounding radius and the reach are computed apart.)
                if (reach > (1.0 + 1e-12) * wall.mesh->reach())
                  throw std::invalid_argument("mesh wall " + std::to_string(w + 1) + " has a reach of " +
                                              std::to_string(wall.mesh->reach()) + " m, below the bounding radius " +
                                              std::to_string(reach) + " m of a body of scale " +
                                              std::to_string(s.scale_of(i)));
                rigid_touches(*wall.mesh, shape.posed(x0, q0), reach, [&](std::uint32_t f, shapes::ShapeContact c) {
                  c.normal = motion.rotate(c.normal, wall.t);
                  c.point = motion.place(c.point, wall.t);
                  push(f, c);
                });
              } else {
                if constexpr (std::is_same_v<W, PlaneWall>) {
                  if (dot(x - wall.point, wall.normal) >= reach) continue;  // out of reach: the common case
                } else if constexpr (std::is_same_v<W, RectangleWall>) {
                  if (norm2(x - wall.nearest_point(x)) >= reach * reach) continue;
                }
                const auto touched = [&](int k, const shapes::ShapeContact& c) { push(std::uint32_t(k), c); };
                if constexpr (std::is_same_v<W, PlaneWall>)
                  rigid_touches(wall, shape.posed(x, s.orientation[i]), touched);
                else  // rectangles and cone walls: edges and rims within the bounding radius
                  rigid_touches(wall, shape.posed(x, s.orientation[i]), reach, touched);
              }
            }
          },
          placed_[w]);
  }

  // The springs of each contact (wall_history_attachment.h); a new mesh contact may inherit those of
  // the same body point on a triangle sharing a vertex with its own (an edge's contact does not).
  void attach_history(const ParticleStore& p, std::vector<Pending>& found) {
    if constexpr (Law::history_size > 0) {
      const auto posed = shape_.posed(Vec3{}, Quaternion{1, 0, 0, 0});
      const std::uint32_t slots = std::uint32_t(shapes::half_space_contact_slots(posed));
      const std::uint32_t stride = mesh_feature_stride(int(slots), shapes::edge_contact_slots(posed));
      attach_wall_history(
          history_, p.tag, found, placed_,
          [slots, stride](const MeshWall& mesh, std::uint32_t feature, std::vector<std::uint32_t>& out) {
            const std::uint32_t tri = feature / stride, point = feature % stride;
            if (point >= slots) return;  // an edge's or a corner's contact starts afresh
            for (auto u = mesh.neighbours_begin(tri); u != mesh.neighbours_end(tri); ++u) out.push_back(*u * stride + point);
          },
          related_);
    }
  }

  // Adds the contact's force and torque to its body; returns its load on the wall.
  WallContactLoad add_contact(RigidBodyStore& s, const Pending& c, double dt, double t) const {
    const WallMotion& motion = walls_[c.wall].motion;
    const shapes::ShapeContact& sc = c.contact;
    const contact::ContactForce f = add_rigid_wall_contact(s, c.particle, sc, s.scale_of(c.particle) * shape_.radius, law_,
                                                           motion.surface_velocity(sc.point, t),
                                                           motion.angular_velocity, dt, c.history);
    return wall_contact_load(f.force, f.rolling_torque, sc.point, motion.pivot_at(t));
  }

  std::vector<Wall> walls_;
  Shape shape_;
  Law law_;
  int threads_;
  WallContactHistory<(Law::history_size > 0 ? Law::history_size : 1)> history_;
  WallLoads loads_;
  std::vector<PlacedShape> placed_;  // the walls at the time of the evaluation
  WallContactScratch<Pending> scratch_;
  std::vector<std::uint32_t> related_;       // a new mesh contact's neighbouring features
};

}  // namespace bagnold::dem
