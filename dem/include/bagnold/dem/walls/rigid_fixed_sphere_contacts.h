#pragma once
// The contacts of rigid bodies of one shape with a layer of fixed spheres: a chute's rough base
// (rough_base.h). For spheres the base is particles of infinite mass in the pair loop
// (fixed_particles.h); a rigid-body simulation holds bodies of one shape only, so for rigid bodies
// the base is a wall made of spheres, evaluated after the pair loop like the other walls
// (rigid_wall_contacts.h), with the same three phases, history and thread-independent sums
// (wall_contact_evaluation.h). Each contact (rigid_fixed_sphere_touches.h) is a wall contact at
// rest (rigid_wall_contact_force.h) with the wall material's law; its springs are kept per (body
// tag, sphere, slot). The base is periodic along x and z with the box (a body near x = 0 touches
// the images of the spheres near x = L_x), and the spheres are found through a grid of cells in
// the (x, z) plane at least the reach wide, the reach being the bodies' bounding radius plus the
// largest sphere radius. Its loads (WallLoads, one wall) are what the bodies exert on the base.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include "bagnold/dem/rigid/rigid_bodies.h"
#include "bagnold/dem/walls/rigid_fixed_sphere_touches.h"
#include "bagnold/dem/walls/rigid_wall_contact_force.h"
#include "bagnold/dem/walls/wall_contact_evaluation.h"
#include "bagnold/dem/walls/wall_contact_history.h"
#include "bagnold/dem/walls/wall_loads.h"

namespace bagnold::dem {

template <class Shape, class Law>
class RigidFixedSphereContacts {
 public:
  // A contact of the last evaluation: body index, sphere index, the sphere's image the body
  // touched, and the contact's point, normal (from the sphere into the body) and force on the body.
  struct Contact {
    std::uint32_t body, sphere;
    Vec3 sphere_centre, point, normal, force;
  };

  // `centres`, `radii`: the fixed spheres; `periods`: the box's lengths, of which x and z are the
  // base's periods.
  RigidFixedSphereContacts(std::vector<Vec3> centres, std::vector<double> radii, const Vec3& periods,
                           const Shape& shape, Law law, int threads = 1)
      : centres_(std::move(centres)), radii_(std::move(radii)), periods_(periods), shape_(shape), law_(law),
        threads_(std::max(1, threads)) {
    double r_max = 0.0;
    for (std::size_t j = 0; j < centres_.size(); ++j) {
      r_max = std::max(r_max, radii_[j]);
      top_ = std::max(top_, centres_[j].y + radii_[j]);
    }
    const double reach = shape_.bounding_radius() + r_max;
    cells_x_ = std::max(1, int(periods_.x / reach));
    cells_z_ = std::max(1, int(periods_.z / reach));
    std::vector<std::vector<std::uint32_t>> cells(std::size_t(cells_x_ * cells_z_));
    for (std::size_t j = 0; j < centres_.size(); ++j) cells[cell_of(centres_[j])].push_back(std::uint32_t(j));
    cell_begin_.push_back(0);
    for (const auto& c : cells) {
      in_cells_.insert(in_cells_.end(), c.begin(), c.end());
      cell_begin_.push_back(std::uint32_t(in_cells_.size()));
    }
    loads_.clear(1);
  }

  // Adds the base's forces and torques on the bodies; dt is the time step the springs are
  // incremented by.
  void apply(RigidBodyStore& s, double dt) {
    if (s.sized())
      throw std::invalid_argument("RigidFixedSphereContacts: bodies of several sizes are not supported (the base "
                                  "poses every body at the shape's own size)");
    const double smallest = shape_.smallest_dimension();
    evaluate_wall_contacts(
        s.size(), threads_, 1, history_, scratch_,
        [&](std::size_t first, std::size_t last, std::vector<Pending>& out) { find_touches(s, first, last, out); },
        [&](std::vector<Pending>& block) {
          for (Pending& c : block) c.history = history_.touch(s.bodies.tag[c.particle], 0, c.feature);
        },
        [&](const Pending& c) {
          const contact::ContactForce f =
              add_rigid_wall_contact(s, c.particle, c.contact, shape_.radius, law_, Vec3{}, Vec3{}, dt, c.history);
          return wall_contact_load(f.force, f.rolling_torque, c.contact.point, Vec3{});
        },
        [&](const Pending& c) { return c.contact.overlap / smallest; }, loads_);
  }

  // The contacts of the last evaluation, f(contact), in body order.
  template <class F>
  void for_each_contact(F&& f) const {
    for (const auto& block : scratch_.found)
      for (const Pending& c : block)
        f(Contact{c.particle, c.feature / std::uint32_t(slots()), c.sphere_centre, c.contact.point, c.contact.normal,
                  -1.0 * c.load.force});
  }

  const std::vector<Vec3>& centres() const { return centres_; }
  const std::vector<double>& radii() const { return radii_; }
  // One wall: the base. Torques about the origin.
  const WallLoads& loads() const { return loads_; }
  std::size_t history_entries() const { return history_.size(); }

 private:
  struct Pending {
    std::uint32_t particle, wall, feature;  // feature: sphere * slots + the body's slot
    Vec3 sphere_centre;                     // the image touched
    shapes::ShapeContact contact;
    double* history = nullptr;
    WallContactLoad load;
  };

  int slots() const { return fixed_sphere_contact_slots(shape_.posed(Vec3{}, Quaternion{1, 0, 0, 0})); }

  static int wrapped(int k, int n) { return ((k % n) + n) % n; }
  std::size_t cell_of(const Vec3& x) const {
    const int i = wrapped(int(std::floor(x.x / periods_.x * cells_x_)), cells_x_);
    const int k = wrapped(int(std::floor(x.z / periods_.z * cells_z_)), cells_z_);
    return std::size_t(i * cells_z_ + k);
  }

  // The touches of bodies [first, last): of each body within reach of the base's top, with the
  // spheres of its cell and the neighbouring ones (each cell once however few there are).
  void find_touches(const RigidBodyStore& s, std::size_t first, std::size_t last, std::vector<Pending>& out) const {
    out.clear();
    const std::uint32_t n_slots = std::uint32_t(slots());
    // The a-th of the cells to search along an axis of n cells from the body's cell `home`.
    const auto nearby = [](int home, int a, int n) { return n < 3 ? a : wrapped(home + a - 1, n); };
    for (std::size_t i = first; i < last; ++i) {
      const Vec3& x = s.bodies.position[i];
      if (x.y - top_ >= shape_.bounding_radius()) continue;  // above the base: the common case
      const auto body = shape_.posed(x, s.orientation[i]);
      const std::size_t home = cell_of(x);
      const int ci = int(home) / cells_z_, ck = int(home) % cells_z_;
      for (int a = 0; a < std::min(cells_x_, 3); ++a)
        for (int b = 0; b < std::min(cells_z_, 3); ++b) {
          const int cx = nearby(ci, a, cells_x_), cz = nearby(ck, b, cells_z_);
          const std::size_t cell = std::size_t(cx * cells_z_ + cz);
          for (std::uint32_t k = cell_begin_[cell]; k < cell_begin_[cell + 1]; ++k) {
            const std::uint32_t j = in_cells_[k];
            Vec3 c = centres_[j];
            c.x -= periods_.x * std::round((c.x - x.x) / periods_.x);
            c.z -= periods_.z * std::round((c.z - x.z) / periods_.z);
            const double range = shape_.bounding_radius() + radii_[j];
            if (norm2(c - x) >= range * range) continue;
            rigid_touches(shapes::Sphere{c, radii_[j]}, body, [&](int slot, const shapes::ShapeContact& contact) {
              out.push_back({std::uint32_t(i), 0, j * n_slots + std::uint32_t(slot), c, contact, nullptr, {}});
            });
          }
        }
    }
  }

  std::vector<Vec3> centres_;
  std::vector<double> radii_;
  Vec3 periods_;
  Shape shape_;
  Law law_;
  int threads_;
  double top_ = -std::numeric_limits<double>::infinity();  // the highest sphere top
  int cells_x_ = 1, cells_z_ = 1;
  std::vector<std::uint32_t> cell_begin_, in_cells_;  // the spheres of each cell, cell by cell
  WallContactHistory<(Law::history_size > 0 ? Law::history_size : 1)> history_;
  WallLoads loads_;
  WallContactScratch<Pending> scratch_;
};

}  // namespace bagnold::dem
