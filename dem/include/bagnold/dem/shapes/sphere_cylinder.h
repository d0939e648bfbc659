#pragma once
// Sphere-cylinder contact (exact): the overlap is the sphere's radius minus the signed distance
// from its centre to the solid cylinder (negative inside: minus the distance to the nearest face or
// side), along the direction from the nearest surface point to the centre.
#include "bagnold/dem/shapes/shape_contact.h"
#include "bagnold/dem/shapes/shapes.h"

namespace bagnold::dem::shapes {

// A centre on the axis of a cylinder whose side is nearer than its faces has no unique nearest
// point; an arbitrary radial direction is used.
ShapeContact sphere_cylinder_contact(const Sphere& i, const Cylinder& j);

}  // namespace bagnold::dem::shapes
