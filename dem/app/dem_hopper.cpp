#include "dem_hopper.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace bagnold::app {

namespace {

using dem::Vec3;

constexpr double margin = 2.0;          // d, between the silo and the box's x (and z) faces
constexpr double orifice_level = 6.0;   // d above the box bottom: room for the outflow region below
constexpr double outflow_depth = 3.0;   // d under the orifice where particles are removed
constexpr double pour_band = 5.0;       // d, height of the pouring band under the lid

// Width of the silo's cross-section (slot) or its radius (cylinder) at height y above the orifice.
double opening(const HopperSettings& s, double y) {
  const double full = s.geometry == HopperSettings::Geometry::slot ? s.width : 0.5 * s.width;
  const double base = s.geometry == HopperSettings::Geometry::slot ? s.orifice : 0.5 * s.orifice;
  if (s.half_angle >= 90.0) return full;
  const double t = std::tan(s.half_angle * std::numbers::pi / 180.0);
  return std::min(full, base + (s.geometry == HopperSettings::Geometry::slot ? 2.0 : 1.0) * y * t);
}

double mean_particle_volume(const HopperSettings& s) {
  dem::Random random(s.seed + 99);
  double v = 0.0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) v += std::pow(dem::draw_particle(s.sizes, s.density, random).diameter, 3);
  return std::numbers::pi / 6.0 * v / n;
}

}  // namespace

std::size_t hopper_fill_count(const HopperSettings& s) {
  const double d = s.diameter;
  const int steps = 2000;
  double volume = 0.0;  // in d^3
  for (int k = 0; k < steps; ++k) {
    const double y = (k + 0.5) * s.fill_height / steps, w = opening(s, y);
    volume += (s.geometry == HopperSettings::Geometry::slot ? w * s.depth : std::numbers::pi * w * w) * s.fill_height / steps;
  }
  return std::size_t(std::llround(0.6 * volume * d * d * d / mean_particle_volume(s)));
}

DemScene hopper_scene(const HopperSettings& s) {
  if (!(s.orifice < s.width)) throw std::invalid_argument("the orifice must be narrower than the silo");
  const double d = s.diameter;
  const bool slot = s.geometry == HopperSettings::Geometry::slot;
  DemScene sc;
  sc.name = "hopper";
  sc.gravity = {0, -s.gravity, 0};
  sc.refill = s.refill;
  sc.wall_friction = s.wall_friction;
  const double yo = orifice_level * d, top = yo + s.height * d;
  const double lx = (s.width + 2 * margin) * d, lz = slot ? s.depth * d : lx;
  sc.box = {lx, top + 2 * d, lz};
  const double xc = 0.5 * lx, zc = 0.5 * lz, half_w = 0.5 * s.width * d, half_o = 0.5 * s.orifice * d;
  const double t = s.half_angle >= 90.0 ? 0.0 : 1.0 / std::tan(s.half_angle * std::numbers::pi / 180.0);
  const double overhang = 0.5 * d;  // the bottom runs this far past the side wall: no gap in the corner

  if (slot) {
    sc.walls.push_back({dem::PlaneWall{{xc - half_w, 0, 0}, {1, 0, 0}}});
    sc.walls.push_back({dem::PlaneWall{{xc + half_w, 0, 0}, {-1, 0, 0}}});
    // Each half of the bottom: from the orifice's edge out to the side wall (and the overhang),
    // rising by (run) cot(half-angle).
    for (double side : {-1.0, 1.0}) {
      const Vec3 from{xc + side * half_o, yo, zc};
      const double run = half_w - half_o + overhang;
      const Vec3 to{xc + side * (half_o + run), yo + run * t, zc};
      // Twice the period deep: the bottom has no edge across z, where a rigid body crossing the
      // periodic faces would find one (a sphere's centre is always inside, so spheres see the same).
      sc.walls.push_back({dem::RectangleWall{0.5 * (from + to), 0.5 * (to - from), {0, 0, lz}}});
    }
  } else {
    const Vec3 axis_base{xc, yo, zc};
    sc.walls.push_back({dem::cylinder_wall(axis_base, {0, 1, 0}, half_w, top - yo)});
    const double r1 = half_w + overhang;
    sc.walls.push_back({dem::ConeWall{axis_base, {0, 1, 0}, 0.0, half_o, (r1 - half_o) * t, r1,
                                      dem::ConeWall::Side::inside}});
  }
  sc.walls.push_back({dem::PlaneWall{{0, top, 0}, {0, -1, 0}}});  // the lid
  // The gate: half a diameter under the orifice, so that it leaves no seam with the bottom.
  sc.gate.push_back({dem::PlaneWall{{0, yo - 0.5 * d, 0}, {0, 1, 0}}});
  sc.outflows.push_back({{0, 0, 0}, {lx, yo - outflow_depth * d, lz}});

  // Bulk density from a slab of the fill 2 d above the bottom's top to 3 d under the fill height.
  const double bottom_top = yo + (half_w - half_o) * t, slab_top = yo + (s.fill_height - 3) * d;
  if (slab_top > bottom_top + 2 * d + d) {
    sc.bulk_region = {{xc - half_w, bottom_top + 2 * d, slot ? 0.0 : zc - half_w}, {xc + half_w, slab_top, slot ? lz : zc + half_w}};
    const double h = slab_top - bottom_top - 2 * d;
    sc.bulk_volume = slot ? 2 * half_w * lz * h : std::numbers::pi * half_w * half_w * h;
  }

  dem::InsertionRequest pour;
  const double inset = slot ? half_w - 0.1 * d : half_w / std::sqrt(2.0) - 0.1 * d;  // inside the walls
  pour.region = {{xc - inset, top - (pour_band + 0.5) * d, slot ? 0.0 : zc - inset},
                 {xc + inset, top - 0.5 * d, slot ? lz : zc + inset}};
  pour.sizes = s.sizes;
  pour.density = s.density;
  pour.count = hopper_fill_count(s);
  pour.rate = s.fill_rate;
  pour.seed = s.seed;
  sc.insertions.push_back(pour);
  return sc;
}

}  // namespace bagnold::app
