#include "bagnold/dem/shapes/sphere_spherocylinder.h"

#include "bagnold/dem/shapes/spherocylinder_spherocylinder.h"

namespace bagnold::dem::shapes {

ShapeContact sphere_spherocylinder_contact(const Sphere& i, const Spherocylinder& j) {
  ShapeContact contact = spherocylinder_spherocylinder_contact({i.centre, j.axis, 0.0, i.radius}, j);
  contact.feature_i = SurfaceFeature::sphere;  // a zero-length spherocylinder is all cap
  return contact;
}

}  // namespace bagnold::dem::shapes
