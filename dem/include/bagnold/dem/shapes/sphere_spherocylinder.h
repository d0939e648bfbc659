#pragma once
// Sphere-spherocylinder contact (exact): the sphere is a spherocylinder of zero length.
#include "bagnold/dem/shapes/shape_contact.h"
#include "bagnold/dem/shapes/shapes.h"

namespace bagnold::dem::shapes {

ShapeContact sphere_spherocylinder_contact(const Sphere& i, const Spherocylinder& j);

}  // namespace bagnold::dem::shapes
