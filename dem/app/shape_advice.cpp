#include "shape_advice.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "bagnold/dem/contact/presets.h"

namespace bagnold::app {

namespace {

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char buf[512];
  std::snprintf(buf, sizeof buf, pattern, a, b, c);
  return buf;
}

// A body of revolution about e_z: cross-section radius, half-length of the part whose normals
// pass through the axis (a cylinder's side, a spherocylinder's axis segment), mass and moments.
struct Revolution {
  double radius, half_length, mass, transverse, axial;
};

template <class Body>
Revolution revolution(const Body& body, double density) {
  const Vec3 moments = body.principal_inertia(density).moments;
  return {body.radius, body.half_length, density * body.volume(), moments.x, moments.z};
}

}  // namespace

ContactModeMasses contact_mode_masses(const ShearCellSettings& s) {
  ContactModeMasses out;
  const double rho = s.material.density, d = s.diameter;
  if (s.shape == ParticleShape::sphere) {
    // Normals pass through the centre; friction at the surface turns the sphere, I = m d^2 / 10:
    // 1/m_t = 1/m + (d/2)^2 / I = 3.5/m.
    out.tangential = 1.0 / 3.5;
    return out;
  }
  Revolution b{};
  double normal_lever2 = 0.0, tangential_lever2 = 0.0;
  switch (s.shape) {
    case ParticleShape::cylinder: {
      b = revolution(dem::CylinderBody::from_equivalent_diameter(d, s.aspect_ratio), rho);
      // A face at radius R or a side at height h pushes along the axis or the radius: the lever
      // of the normal is at most max(R, h); at the rim the normal lies between the two, no longer.
      normal_lever2 = std::max(b.radius * b.radius, b.half_length * b.half_length);
      tangential_lever2 = b.radius * b.radius + b.half_length * b.half_length;
      break;
    }
    case ParticleShape::superquadric: {
      // Its normals miss the centre by at most a box's: bounded by the cylinder of the same half axes.
      const dem::SuperquadricBody q = dem::SuperquadricBody::from_equivalent_diameter(d, s.aspect_ratio, s.blockiness);
      b = revolution(q, rho);
      normal_lever2 = std::max(b.radius * b.radius, b.half_length * b.half_length);
      tangential_lever2 = b.radius * b.radius + b.half_length * b.half_length;
      break;
    }
    case ParticleShape::spherocylinder:
    case ParticleShape::glued_spheres: {
      // Every normal passes through a point of the axis segment |z| <= half_length (a sphere's
      // centre for the glued rod): the lever is at most the half-length, about a transverse axis.
      b = s.shape == ParticleShape::spherocylinder
              ? revolution(dem::SpherocylinderBody::from_equivalent_diameter(d, s.aspect_ratio), rho)
              : revolution(glued_sphere_rod(s), rho);
      normal_lever2 = b.half_length * b.half_length;
      tangential_lever2 = std::pow(b.half_length + b.radius, 2);
      break;
    }
    case ParticleShape::sphere: break;
  }
  out.normal_lever = std::sqrt(normal_lever2) / d;
  out.normal = 1.0 / (1.0 + b.mass * normal_lever2 / b.transverse);
  // Friction turns the body about a transverse axis (lever up to the farthest surface point) or
  // about its own axis (lever R).
  out.tangential = 1.0 / (1.0 + b.mass * std::max(tangential_lever2 / b.transverse, b.radius * b.radius / b.axial));
  return out;
}

void add_shape_advice(const ShearCellSettings& s, SceneAdvice& out) {
  const bool sphere = s.shape == ParticleShape::sphere, frictional = s.material.friction > 0.0;
  const ContactModeMasses m = contact_mode_masses(s);

  // Rotation: frictionless spheres feel no torque, every other scene must integrate it.
  out.groups.push_back({"lever arm of a normal force / d", m.normal_lever,
                        sphere ? (frictional ? "spheres: normals pass through the centre; friction turns them"
                                             : "frictionless spheres: no torque, rotation is decoupled")
                               : "non-spherical: normal forces turn the grains, rotation must be integrated"});
  if (sphere && !frictional)
    out.advice.push_back("Frictionless spheres feel no torque: their rotation does not enter the stress, so the "
                         "scene needs no rotational degrees of freedom (nor rolling friction).");

  // Time step: a mode of effective mass m_eff lasts (m_eff/m)^(2/5) of the translational Hertz
  // contact time (t_c ~ m^(2/5)), or (m_eff/m)^(1/2) for linear springs; a tangential spring of
  // stiffness k_t = ratio k_n on m_t has the period sqrt((m_t/m) / ratio) of the normal one.
  const double exponent = s.normal_model == dem::contact::NormalModel::hertz ? 0.4 : 0.5;
  const double normal_time = std::pow(m.normal, exponent);
  const double tangential_time = std::sqrt(m.tangential / dem::contact::tangential_stiffness_ratio(s.material));
  const bool tangential_first = frictional && tangential_time < normal_time;
  const double shortest = tangential_first ? tangential_time : normal_time;
  const std::string mode = tangential_first ? format("the tangential spring, effective mass %.2g m", m.tangential)
                                            : format("a normal contact that turns the grain, effective mass %.2g m",
                                                     m.normal);
  out.groups.push_back({"stiffest contact mode / translational t_c", shortest,
                        shortest < 0.999 ? mode : "the translational contact is the stiffest mode"});
  // Resolved with 20 steps per contact below 0.05 of the stiffest mode's duration (the blow-up
  // comes later: 0.3 t_c for spheres, 0.5-1 of the engine's t_c for cylinders, studies/stability).
  if (s.time_step == 0.0 && s.time_step_factor > 0.05 * shortest)
    out.advice.push_back("The stiffest contact mode (" + mode + ") lasts " +
                         format("%.2g of the translational contact time: Run/Time step factor = %.3g resolves it in "
                                "fewer than 20 steps; use at most %.2g.",
                                shortest, s.time_step_factor, 0.05 * shortest));

  // Shape model: glued spheres are bumpy spherocylinders.
  if (s.shape == ParticleShape::glued_spheres)
    out.advice.push_back(format("Glued-sphere rods converge, as spheres are added, to the spherocylinder of the same "
                                "L/d, not to the flat-ended cylinder (studies/glued_spheres): use Particles/Shape = "
                                "spherocylinder for smooth rods (one exact contact per pair instead of up to %.0f "
                                "sphere pairs), Particles/Shape = cylinder for flat ends.",
                                double(s.spheres_per_particle) * s.spheres_per_particle));
}

}  // namespace bagnold::app
