#pragma once
// Spherocylinder-spherocylinder contact (exact): two spherocylinders overlap by
// r_i + r_j - |x_i - x_j|, where x_i, x_j are the closest points of their axis segments, along the
// line joining those points.
#include "bagnold/dem/shapes/shape_contact.h"
#include "bagnold/dem/shapes/shapes.h"

namespace bagnold::dem::shapes {

// If the axes intersect (|x_i - x_j| below 1e-12 of the size), the normal is a_i x a_j, the direction
// in which the axis lines are separated, or for coincident parallel axes an arbitrary perpendicular.
// The Hertz radius is computed for touching pairs only (r_eff = 0 when apart, as for the other shapes).
ShapeContact spherocylinder_spherocylinder_contact(const Spherocylinder& i, const Spherocylinder& j);

}  // namespace bagnold::dem::shapes
