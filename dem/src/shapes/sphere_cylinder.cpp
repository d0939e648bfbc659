#include "bagnold/dem/shapes/sphere_cylinder.h"

#include <algorithm>
#include <cmath>

#include "bagnold/dem/shapes/cylinder_geometry.h"

namespace bagnold::dem::shapes {

ShapeContact sphere_cylinder_contact(const Sphere& i, const Cylinder& j) {
  // Cylindrical coordinates of the sphere's centre: z along the axis, rho away from it.
  const Vec3 x = i.centre - j.centre;
  const double z = dot(x, j.axis);
  Vec3 radial = x - z * j.axis;
  const double rho = norm(radial);
  if (rho > 1e-12 * (j.radius + j.half_length)) {
    radial *= 1.0 / rho;
  } else {
    const Vec3 helper = std::abs(j.axis.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    radial = cross(j.axis, helper);
    radial *= 1.0 / norm(radial);
  }
  const double beyond_face = std::abs(z) - j.half_length, beyond_side = rho - j.radius;
  Vec3 surface_point, normal;  // nearest point of the cylinder's surface; unit normal from it to the centre
  double signed_distance;
  ShapeContact contact;
  if (beyond_face > 0.0 || beyond_side > 0.0) {  // outside: the nearest point of the solid
    surface_point = j.centre + std::clamp(z, -j.half_length, j.half_length) * j.axis + std::min(rho, j.radius) * radial;
    const Vec3 gap = i.centre - surface_point;
    signed_distance = norm(gap);
    normal = (1.0 / signed_distance) * gap;
    contact.feature_j = beyond_face > 0.0 && beyond_side > 0.0 ? SurfaceFeature::edge
                        : beyond_face > 0.0                    ? SurfaceFeature::face
                                                               : SurfaceFeature::side;
  } else if (beyond_face > beyond_side) {  // inside, nearer to a face
    normal = std::copysign(1.0, z) * j.axis;
    signed_distance = beyond_face;
    surface_point = i.centre - beyond_face * normal;
    contact.feature_j = SurfaceFeature::face;
  } else {  // inside, nearer to the side
    normal = radial;
    signed_distance = beyond_side;
    surface_point = i.centre - beyond_side * normal;
    contact.feature_j = SurfaceFeature::side;
  }
  contact.overlap = i.radius - signed_distance;
  contact.touching = contact.overlap > 0.0;
  contact.normal = normal;
  contact.point = surface_point - (0.5 * contact.overlap) * normal;  // mid-way to the sphere's deepest point
  contact.feature_i = SurfaceFeature::sphere;
  contact.r_eff = hertz_equivalent_radius(sphere_curvature(-1.0 * normal, i.radius),
                                          cylinder_feature_curvature(j, contact.feature_j, normal));
  return contact;
}

}  // namespace bagnold::dem::shapes
