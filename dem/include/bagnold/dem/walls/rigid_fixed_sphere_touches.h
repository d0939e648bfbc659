#pragma once
// Where a rigid body (a posed shape of shapes/shapes.h) touches a fixed sphere, one of a rough
// base's (walls/rigid_fixed_sphere_contacts.h): touching(k, contact) for each contact, with the
// body as i and the sphere as j (the normal from the sphere into the body), k naming it among the
// body's fixed_sphere_contact_slots for its spring history.
//
//  * spherocylinder, cylinder: the exact sphere-shape contacts of the pair narrow phase
//    (shapes/sphere_spherocylinder.h, shapes/sphere_cylinder.h), seen from the body;
//  * glued spheres: one sphere-sphere contact per sphere of the rod, slot k for sphere k;
//  * superquadric: from its support function h. The sphere (centre v, radius r) overlaps the
//    body by
//      delta = min over unit u of  h(-u) + v . u + r,
//    the least translation along u that takes the body off the sphere: the vertex contact of
//    shapes/vertex_contact.h with the corner v inflated by r. delta is smooth (the body is strictly
//    convex), so its minimum is found by the same scan and compass search about the direction
//    from v to the body's centre (vertex_candidates), with no cone to stay in. The minimiser u* is
//    the contact normal; the body's support point s(-u*) and the sphere's point v + r u* face each
//    other along it, the contact point midway. R* = 1 / (1/r + sqrt(K)), K the body's Gaussian
//    curvature at s(-u*) (the umbilic approximation of the relative curvature, exact for a sphere).
#include <cmath>
#include <limits>

#include "bagnold/dem/shapes/half_space_contacts.h"
#include "bagnold/dem/shapes/sphere_cylinder.h"
#include "bagnold/dem/shapes/sphere_sphere.h"
#include "bagnold/dem/shapes/sphere_spherocylinder.h"
#include "bagnold/dem/shapes/vertex_contact.h"

namespace bagnold::dem {

constexpr int fixed_sphere_contact_slots(const shapes::Spherocylinder&) { return 1; }
constexpr int fixed_sphere_contact_slots(const shapes::Cylinder&) { return 1; }
constexpr int fixed_sphere_contact_slots(const shapes::SphereChain& c) { return c.count; }
constexpr int fixed_sphere_contact_slots(const shapes::Superquadric&) { return 1; }

template <class F>
void rigid_touches(const shapes::Sphere& fixed, const shapes::Spherocylinder& body, F&& touching) {
  if (const shapes::ShapeContact c = shapes::sphere_spherocylinder_contact(fixed, body); c.touching)
    touching(0, shapes::swapped(c));
}

template <class F>
void rigid_touches(const shapes::Sphere& fixed, const shapes::Cylinder& body, F&& touching) {
  if (const shapes::ShapeContact c = shapes::sphere_cylinder_contact(fixed, body); c.touching)
    touching(0, shapes::swapped(c));
}

template <class F>
void rigid_touches(const shapes::Sphere& fixed, const shapes::SphereChain& body, F&& touching) {
  for (int k = 0; k < body.count; ++k) {
    shapes::ShapeContact c = shapes::sphere_sphere_contact({body.sphere_centre(k), body.radius}, fixed, body.axis);
    c.feature_i = c.feature_j = shapes::SurfaceFeature::sphere;
    if (c.touching) touching(k, c);
  }
}

template <class F>
void rigid_touches(const shapes::Sphere& fixed, const shapes::Superquadric& body, F&& touching) {
  const Vec3& v = fixed.centre;
  const double r = fixed.radius;
  double best = std::numeric_limits<double>::infinity();
  Vec3 u;
  shapes::vertex_candidates(
      body, v, shapes::away_from(v, body.centre), [](const Vec3&) { return true; }, [&](const Vec3& w) {
        if (const double o = shapes::vertex_overlap(body, v, w) + r; o < best) best = o, u = w;
      });
  if (!(best > 0.0)) return;
  const shapes::Support s = shapes::support(body, -1.0 * u);
  shapes::ShapeContact c = shapes::sharp_feature_contact(s, u, best);
  const double k = shapes::superquadric_gaussian_curvature(body.half_axes, body.blockiness,
                                                           rotate_inverse(body.orientation, s.point - body.centre));
  c.r_eff = 1.0 / (1.0 / r + std::sqrt(std::max(k, 0.0)));
  c.feature_i = shapes::SurfaceFeature::side;
  c.feature_j = shapes::SurfaceFeature::sphere;
  touching(0, c);
}

}  // namespace bagnold::dem
