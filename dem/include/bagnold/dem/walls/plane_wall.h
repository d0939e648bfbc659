#pragma once
// An infinite plane bounding a half-space of solid, on the side opposite its normal. A sphere of
// radius r whose centre is at signed distance s = (x - point) . n touches it when s < r, with
// overlap r - s along n. Being a half-space, not a sheet, it also pushes back a centre that went
// behind the plane (s < 0), so a fast particle cannot tunnel through it in one step.
#include "bagnold/dem/walls/wall_touch.h"

namespace bagnold::dem {

struct PlaneWall {
  Vec3 point;   // any point of the plane, m
  Vec3 normal;  // unit, pointing into the space the particles occupy

  WallTouch touch(const Vec3& x, double r) const {
    const double s = dot(x - point, normal);
    if (s >= r) return {};
    return {true, normal, r - s};
  }
};

}  // namespace bagnold::dem
