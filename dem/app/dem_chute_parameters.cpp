#include "dem_chute_parameters.h"

#include "particle_shape_parameters.h"

#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "material_parameters.h"

namespace bagnold::app {

using cli::Pattern;

namespace {
// Declared once, and compared with on a flat base, where the rough base's parameter cannot act.
constexpr const char* default_base_thickness = "0.5";
}  // namespace

void declare_dem_parameters(cli::ParameterHandler& prm) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  prm.enter_subsection("Scene");
  prm.declare_entry("Preset", "chute", Pattern::selection({"chute", "hopper", "none"}),
                    "The scene: chute, particles flowing down a rough inclined base, periodic along and across the "
                    "flow (Silbert et al. 2001); hopper, a silo filled by pouring and discharged through an orifice "
                    "(Hopper/...); none, a scene assembled from walls, insertion and outflow regions (Parts/...).");
  prm.leave_subsection();

  prm.enter_subsection("Particles");
  declare_particle_shape_parameters(prm);
  prm.declare_entry("Equivalent diameter", "1e-3", Pattern::real(0, inf, true),
                    "Sphere diameter d (of the sphere of equal volume for non-spherical shapes).", "m");
  prm.declare_entry("Density", "2500", Pattern::real(0, inf, true), "Material density of the particles.", "kg/m^3");
  prm.leave_subsection();

  declare_material_parameters(prm);

  prm.enter_subsection("Chute");
  prm.declare_entry("Inclination", "24", Pattern::real(0, 90, false, true),
                    "Angle theta of the base to the horizontal; gravity is g (sin theta, -cos theta, 0) with x down "
                    "the slope and y normal to the base. Steady flows of mu = 0.5 spheres exist for about 20-28 deg.",
                    "deg");
  prm.declare_entry("Depth", "20", Pattern::real(1, 1000),
                    "Flow depth H in diameters: the number of spheres is that of a layer of height H at solid "
                    "fraction 0.6 (the measured height is in the profiles).");
  prm.declare_entry("Length", "10", Pattern::real(0, inf, true), "Period along the flow (x), in diameters.");
  prm.declare_entry("Width", "10", Pattern::real(0, inf, true), "Period across the flow (z), in diameters.");
  prm.declare_entry("Base thickness", default_base_thickness, Pattern::real(0, 2),
                    "Spread of the heights of the fixed base spheres' centres, in base sphere diameters (0: a flat "
                    "layer, less rough). The base spheres have the diameter d, for rigid bodies their smallest "
                    "dimension (so that none falls through the base). Only with Base = rough.");
  prm.declare_entry("Base", "rough", Pattern::selection({"rough", "flat"}),
                    "The chute's base: rough, a layer of fixed spheres (Base thickness); flat, none, the bed "
                    "resting on the plane under it (with the Wall friction).");
  prm.declare_entry("Gravity", "9.81", Pattern::real(0, inf, true), "Magnitude g of gravity.", "m/s^2");
  prm.declare_entry("Wall friction", "0.5", Pattern::real(0, inf),
                    "Coulomb friction of the two planes that bound the box in y (under the base, and the lid).");
  prm.leave_subsection();

  prm.enter_subsection("Run");
  prm.declare_entry("Time step factor", "0.02", Pattern::real(0, 0.2, true, false),
                    "Time step as a fraction of the pair contact time at the free-fall speed from the lid to the "
                    "base (Hertz t_c, or pi sqrt(m*/k_n) for the linear model).");
  prm.declare_entry("Time step", "0", Pattern::real(0, inf), "Imposed time step; 0 derives it from the factor.", "s");
  prm.declare_entry("Neighbor skin", "0.2", Pattern::real(0, 2, true, false), "Verlet-list skin in diameters.");
  prm.declare_entry("Settle time", "20", Pattern::real(0, inf),
                    "Settling under gravity normal to the base before tilting, in sqrt(d/g).");
  prm.declare_entry("Flow time", "200", Pattern::real(0, inf, true),
                    "Flow with gravity tilted, in sqrt(d/g); the profiles are averaged over its end.");
  prm.declare_entry("Average time", "100", Pattern::real(0, inf, true),
                    "Length of the averaging window at the end of the flow, in sqrt(d/g).");
  prm.declare_entry("Sample interval", "1", Pattern::real(0, inf, true),
                    "Time between samples of the profiles and time series, in sqrt(d/g).");
  prm.declare_entry("Seed", "1", Pattern::integer(0, std::numeric_limits<long long>::max()),
                    "Seed of the base and the initial placement: the same seed gives the same run.");
  prm.declare_entry("Threads", "1", Pattern::integer(1, 1024), "OpenMP threads.");
  prm.leave_subsection();

  prm.enter_subsection("Profile");
  prm.declare_entry("Kernel", "gaussian", Pattern::selection({"gaussian", "lucy"}),
                    "Coarse-graining kernel along the depth: the Gaussian of standard deviation w cut at 3w, or "
                    "Lucy's quartic of standard deviation w (cutoff 3.24 w) (homogenization/coarse_graining_kernel.h).");
  prm.declare_entry("Kernel width", "0.5", Pattern::real(0, inf, true),
                    "Width w of the coarse-graining kernel along the depth, in diameters (nodes every half width).");
  prm.declare_entry("Bin width", "1", Pattern::real(0, inf, true),
                    "Bin height of the binned velocity profile of the flowing spheres, in diameters.");
  prm.leave_subsection();
}

DemChuteSettings parse_dem_chute_parameters(const cli::ParameterHandler& prm) {
  const auto fail = [&](const std::string& key, const std::string& why) {
    throw cli::ParameterError("Parameter \"" + key + "\" = \"" + prm.get(key) + "\" " + why);
  };
  DemChuteSettings s;
  s.diameter = prm.get_double("Particles/Equivalent diameter");
  s.shape = parse_particle_shape_parameters(prm, s.diameter);
  const MaterialSettings material = parse_material_parameters(prm);
  s.material = material.material;
  s.material.density = prm.get_double("Particles/Density");
  s.normal_model = material.normal_model;
  s.normal_stiffness = material.normal_stiffness;
  s.inclination = prm.get_double("Chute/Inclination") * std::numbers::pi / 180.0;
  s.depth = prm.get_double("Chute/Depth");
  s.length = prm.get_double("Chute/Length");
  s.width = prm.get_double("Chute/Width");
  s.base_thickness = prm.get_double("Chute/Base thickness");
  s.flat_base = prm.get("Chute/Base") == "flat";
  s.gravity = prm.get_double("Chute/Gravity");
  s.wall_friction = prm.get_double("Chute/Wall friction");
  s.time_step_factor = prm.get_double("Run/Time step factor");
  s.time_step = prm.get_double("Run/Time step");
  s.neighbor_skin = prm.get_double("Run/Neighbor skin");
  s.settle_time = prm.get_double("Run/Settle time");
  s.flow_time = prm.get_double("Run/Flow time");
  s.average_time = prm.get_double("Run/Average time");
  s.sample_interval = prm.get_double("Run/Sample interval");
  s.seed = std::uint64_t(prm.get_integer("Run/Seed"));
  s.threads = int(prm.get_integer("Run/Threads"));
  s.kernel = prm.get("Profile/Kernel") == "lucy" ? homogenization::KernelShape::lucy
                                                 : homogenization::KernelShape::gaussian;
  s.kernel_width = prm.get_double("Profile/Kernel width");
  s.bin_width = prm.get_double("Profile/Bin width");
  // Each pair needs one nearest image: the periods must exceed twice the pair range, d + skin for
  // spheres, the bounding diameter 2b + skin for rigid bodies.
  const double reach = s.shape.shape == ParticleShape::sphere
                           ? 1.0
                           : with_body_shape(s.shape, s.diameter, [&](const auto& b) { return b.bounding_radius(); }) *
                                 2.0 / s.diameter;
  const double needed = 2.0 * (reach + s.neighbor_skin);
  std::ostringstream why;
  why << "must exceed " << needed << " diameters (twice the pair range "
      << (s.shape.shape == ParticleShape::sphere ? "d" : "2b, the bodies' bounding diameter,") << " + skin)";
  if (s.length <= needed) fail("Chute/Length", why.str());
  if (s.width <= needed) fail("Chute/Width", why.str());
  // A flat base has no base spheres, so their thickness cannot act: refused rather than ignored.
  if (s.flat_base && s.base_thickness != std::stod(default_base_thickness))
    fail("Chute/Base thickness", "has no effect with \"Chute/Base\" = \"flat\" (no base spheres): leave it at its "
                                 "default " + std::string(default_base_thickness) + " or set Chute/Base = rough");
  if (s.average_time > s.flow_time) fail("Run/Average time", "must not exceed Run/Flow time");
  if (s.sample_interval > s.average_time) fail("Run/Sample interval", "must not exceed Run/Average time");
  return s;
}

}  // namespace bagnold::app
