#include "bagnold/dem/shapes/spherocylinder_spherocylinder.h"

#include <cmath>

#include "bagnold/dem/shapes/contact_curvature.h"
#include "bagnold/dem/shapes/segment_closest_points.h"

namespace bagnold::dem::shapes {
namespace {

// A unit vector perpendicular to the unit vector a.
Vec3 any_perpendicular(const Vec3& a) {
  const Vec3 helper = std::abs(a.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 p = cross(a, helper);
  return (1.0 / norm(p)) * p;
}

// The surface of a spherocylinder around the axis point at parameter s: a hemispherical cap at the
// ends of the segment, the side in between.
SurfaceFeature feature_at(const Spherocylinder& b, double s) {
  return std::abs(s) == b.half_length ? SurfaceFeature::cap : SurfaceFeature::side;
}

Tensor3 curvature_at(const Spherocylinder& b, SurfaceFeature feature, const Vec3& n) {
  return feature == SurfaceFeature::side ? cylinder_side_curvature(n, b.axis, b.radius) : sphere_curvature(n, b.radius);
}

}  // namespace

ShapeContact spherocylinder_spherocylinder_contact(const Spherocylinder& i, const Spherocylinder& j) {
  const SegmentParameters st =
      segment_closest_points(i.centre, i.axis, i.half_length, j.centre, j.axis, j.half_length);
  const Vec3 x_i = i.centre + st.s * i.axis, x_j = j.centre + st.t * j.axis;
  const Vec3 d = x_i - x_j;
  const double distance = norm(d);
  const double size = i.half_length + i.radius + j.half_length + j.radius;
  Vec3 normal;
  if (distance > 1e-12 * size) {
    normal = (1.0 / distance) * d;
  } else {
    const Vec3 c = cross(i.axis, j.axis);
    normal = norm(c) > 1e-12 ? (1.0 / norm(c)) * c : any_perpendicular(i.axis);
  }
  ShapeContact contact;
  contact.overlap = i.radius + j.radius - distance;
  contact.touching = contact.overlap > 0.0;
  contact.normal = normal;
  // Middle of the overlap: j's surface point advanced by half the overlap.
  contact.point = x_j + (j.radius - 0.5 * contact.overlap) * normal;
  contact.feature_i = feature_at(i, st.s);
  contact.feature_j = feature_at(j, st.t);
  // The curvature tensors cost several times the rest; most pairs a caller asks about are apart.
  if (!contact.touching) return contact;
  contact.r_eff = hertz_equivalent_radius(curvature_at(i, contact.feature_i, -normal),
                                          curvature_at(j, contact.feature_j, normal));
  return contact;
}

}  // namespace bagnold::dem::shapes
