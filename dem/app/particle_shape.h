#pragma once
// The particle shape of a run (Particles/Shape and its parameters), shared by the shear cell and the
// DEM scenes, and the rigid body shape it names.
#include <stdexcept>

#include "bagnold/dem/rigid/body_shape.h"

namespace bagnold::app {

// Spheres take the sphere path; the others are rigid bodies (dem/rigid/).
enum class ParticleShape { sphere, spherocylinder, cylinder, glued_spheres, superquadric };

struct ParticleShapeSettings {
  ParticleShape shape = ParticleShape::sphere;
  double aspect_ratio = 1.0;     // L/d of the non-spherical shapes (rigid/body_shape.h)
  int spheres_per_particle = 5;  // of a glued-sphere rod
  double blockiness = 2.0;       // of a superquadric
};

// Calls f(body) with the body shape of the settings at equivalent diameter d (not for spheres:
// throws std::invalid_argument), returning what f returns; the shapes' own range checks throw
// std::invalid_argument too.
template <class F>
decltype(auto) with_body_shape(const ParticleShapeSettings& s, double d, F&& f) {
  switch (s.shape) {
    case ParticleShape::spherocylinder:
      return f(dem::SpherocylinderBody::from_equivalent_diameter(d, s.aspect_ratio));
    case ParticleShape::cylinder:
      return f(dem::CylinderBody::from_equivalent_diameter(d, s.aspect_ratio));
    case ParticleShape::glued_spheres:
      return f(dem::GluedSphereRodBody::from_equivalent_diameter(d, s.aspect_ratio, s.spheres_per_particle));
    case ParticleShape::superquadric:
      return f(dem::SuperquadricBody::from_equivalent_diameter(d, s.aspect_ratio, s.blockiness));
    default:
      throw std::invalid_argument("spheres have no rigid body shape");
  }
}

}  // namespace bagnold::app
