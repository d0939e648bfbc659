#include "particle_shape_parameters.h"

#include <limits>
#include <string>

namespace bagnold::app {

using cli::Pattern;

void declare_particle_shape_parameters(cli::ParameterHandler& prm) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  prm.declare_entry("Shape", "sphere", Pattern::selection({"sphere", "spherocylinder", "cylinder", "glued spheres", "superquadric"}),
                    "Particle shape: spheres, or rigid spherocylinders, flat-ended cylinders (rods, and disks "
                    "for an aspect ratio below 1) or glued-sphere rods (Spheres per particle equal spheres on the "
                    "axis, the end ones touching the ends of a cylinder of this aspect ratio) or superquadrics "
                    "(|x|^n + |y|^n) / r^n + |z/h|^n <= 1 with h/r the aspect ratio and n the Blockiness) with "
                    "isotropic initial orientations.");
  prm.declare_entry("Aspect ratio", "1", Pattern::real(0, inf, true),
                    "L/d: total length over the diameter of the circular cross-section (for a spherocylinder L "
                    "includes both caps, so at least 1). Must be 1 for spheres.");
  prm.declare_entry("Spheres per particle", "5", Pattern::integer(1, dem::GluedSphereRodBody::max_count),
                    "Shape = glued spheres: spheres per rod, at least the aspect ratio (neighbours overlap or touch) "
                    "and 1 only for an aspect ratio of 1. Sphere pairs of two rods are sub-contacts whose forces "
                    "add up (the multi-sphere model, which stiffens contacts shared by several sphere pairs).");
  prm.declare_entry("Blockiness", "2", Pattern::real(2, dem::SuperquadricBody::max_blockiness),
                    "Shape = superquadric: the exponent n, 2 for an ellipsoid of revolution, larger for flatter "
                    "faces and sharper edges; above 10 the midway-point narrow phase is untested (its Newton "
                    "iteration degrades as the faces flatten).");
}

ParticleShapeSettings parse_particle_shape_parameters(const cli::ParameterHandler& prm, double diameter) {
  ParticleShapeSettings s;
  const auto fail = [](const std::string& key, const std::string& value, const std::string& why) {
    throw cli::ParameterError("Parameter \"" + key + "\" = \"" + value + "\" " + why);
  };
  const std::string shape = prm.get("Particles/Shape");
  s.shape = shape == "cylinder"         ? ParticleShape::cylinder
            : shape == "spherocylinder" ? ParticleShape::spherocylinder
            : shape == "glued spheres"  ? ParticleShape::glued_spheres
            : shape == "superquadric"   ? ParticleShape::superquadric
                                        : ParticleShape::sphere;
  s.aspect_ratio = prm.get_double("Particles/Aspect ratio");
  if (s.shape == ParticleShape::sphere && s.aspect_ratio != 1.0)
    fail("Particles/Aspect ratio", prm.get("Particles/Aspect ratio"), "must be 1 for Shape = sphere");
  if (s.shape == ParticleShape::spherocylinder && s.aspect_ratio < 1.0)
    fail("Particles/Aspect ratio", prm.get("Particles/Aspect ratio"),
         "must be at least 1 for Shape = spherocylinder (L includes both caps)");
  s.spheres_per_particle = int(prm.get_integer("Particles/Spheres per particle"));
  s.blockiness = prm.get_double("Particles/Blockiness");
  if (s.shape == ParticleShape::glued_spheres) {
    if (s.aspect_ratio < 1.0)
      fail("Particles/Aspect ratio", prm.get("Particles/Aspect ratio"), "must be at least 1 for Shape = glued spheres");
    try {
      dem::GluedSphereRodBody::from_equivalent_diameter(diameter, s.aspect_ratio, s.spheres_per_particle);
    } catch (const std::invalid_argument& e) {
      fail("Particles/Spheres per particle", prm.get("Particles/Spheres per particle"), std::string("is invalid: ") + e.what());
    }
  }
  return s;
}

}  // namespace bagnold::app
