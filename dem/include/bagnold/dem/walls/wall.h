#pragma once
// A wall: one of the analytic shapes in its position at t = 0, and its prescribed motion. The
// wall-contact loop places each wall once per force evaluation (placed()) and then asks the placed
// shape where each sphere touches it. New shapes (cylinders, cones, triangle meshes) join the
// variant with the same two members: touch(x, r) and placed(shape, motion, t).
#include <variant>

#include "bagnold/dem/walls/plane_wall.h"
#include "bagnold/dem/walls/rectangle_wall.h"
#include "bagnold/dem/walls/wall_motion.h"

namespace bagnold::dem {

using WallShape = std::variant<PlaneWall, RectangleWall>;

inline PlaneWall placed(const PlaneWall& w, const WallMotion& m, double t) {
  return {m.place(w.point, t), m.rotate(w.normal, t)};
}

inline RectangleWall placed(const RectangleWall& w, const WallMotion& m, double t) {
  return {m.place(w.centre, t), m.rotate(w.half_edge_a, t), m.rotate(w.half_edge_b, t)};
}

struct Wall {
  WallShape shape;
  WallMotion motion{};
};

}  // namespace bagnold::dem
