#include "shear_cell_parameters.h"

#include "material_parameters.h"
#include "microstructure_parameters.h"
#include "particle_shape_parameters.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "bagnold/dem/packing.h"
#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/rigid/rigid_packing.h"

namespace bagnold::app {

using cli::Pattern;

namespace {
constexpr double inf = std::numeric_limits<double>::infinity();
}

void declare_shear_cell_parameters(cli::ParameterHandler& prm) {
  prm.enter_subsection("Particles");
  declare_particle_shape_parameters(prm);
  prm.declare_entry("Equivalent diameter", "1e-3", Pattern::real(0, inf, true),
                    "Diameter of the sphere of equal volume (the mean diameter for a size spread).", "m");
  prm.declare_entry("Size spread", "0", Pattern::real(0, 0.5, false, true),
                    "Relative half-width s of a uniform diameter distribution d (1 +- s); 0 for monodisperse. "
                    "Non-spherical bodies are the shape scaled (equivalent diameter d (1 +- s)).");
  prm.declare_entry("Density", "2500", Pattern::real(0, inf, true), "Material density of the particles.", "kg/m^3");
  prm.declare_entry("Number", "1000", Pattern::integer(2, 100'000'000), "Number of particles in the cell.");
  prm.leave_subsection();

  declare_material_parameters(prm);

  prm.enter_subsection("Shear cell");
  prm.declare_entry("Control", "fixed solid fraction", Pattern::selection({"fixed solid fraction", "fixed pressure"}),
                    "Hold the solid fraction (the box is rigid), or hold sigma_yy at the pressure below by a servo "
                    "on the box height (the mu(I) protocol).");
  std::ostringstream nu_doc;
  nu_doc << "Solid fraction of the cell (fixed solid fraction), or of the initial packing (fixed pressure). The "
            "packer reaches at most " << dem::max_packing_fraction << ".";
  prm.declare_entry("Solid fraction", "0.3", Pattern::real(0, dem::max_packing_fraction, true, false), nu_doc.str());
  prm.declare_entry("Pressure", "1000", Pattern::real(0, inf, true),
                    "Imposed normal stress sigma_yy for fixed pressure control.", "Pa");
  prm.declare_entry("Shear rate", "1000", Pattern::real(0, inf, true), "Imposed shear rate du_x/dy.", "1/s");
  prm.declare_entry("Box aspect", "1, 1, 1", Pattern::list_of_reals(0.1, 10),
                    "Box length ratios L_x : L_y : L_z (x flow, y gradient, z vorticity).");
  prm.declare_entry("Initial orientations", "isotropic", Pattern::selection({"isotropic", "nematic"}),
                    "Non-spherical shapes: how the packing starts. isotropic: random orientations, compressed "
                    "(long rods jam on the way: 300 cylinders of aspect ratio 6 were stuck at 0.53 after 11 "
                    "minutes); nematic: every axis along z, compressed, then turned by random spins at the "
                    "final solid fraction (300 rods of aspect ratio 6 reach 0.55 in about a minute, with an "
                    "order parameter of 0.5 for spherocylinders and 0.66 for cylinders; rigid_packing.h). "
                    "Spheres ignore it.");
  prm.declare_entry("Servo gain", "1", Pattern::real(0, 100, true),
                    "Pressure servo: relative height rate per shear rate per relative pressure error.");
  prm.leave_subsection();

  prm.enter_subsection("Run");
  prm.declare_entry("Time step factor", "0.02", Pattern::real(0, 0.2, true, false),
                    "Time step as a fraction of the contact time at the impact speed scale (Hertz: t_c at the larger "
                    "of the shear speed across a diameter and the kinetic-theory thermal speed).");
  prm.declare_entry("Time step", "0", Pattern::real(0, inf),
                    "Imposed time step; 0 derives it from the time step factor.", "s");
  prm.declare_entry("Neighbor skin", "0.2", Pattern::real(0, 2, true, false),
                    "Verlet-list skin in equivalent diameters.");
  prm.declare_entry("Max steps", "1e8", Pattern::integer(1, std::numeric_limits<long long>::max()),
                    "Stop after this many steps.");
  prm.declare_entry("Max strain", "200", Pattern::real(0, inf, true), "Stop at this accumulated shear strain.");
  prm.declare_entry("Min steady strain", "20", Pattern::real(0, inf),
                    "Average over at least this much strain of steady shear before stopping on the error target.");
  prm.declare_entry("Target relative error", "0.02", Pattern::real(0, 1, true, false),
                    "Stop when the standard errors of pressure and shear stress fall below this fraction of "
                    "their means.");
  prm.declare_entry("Sample strain", "0.01", Pattern::real(0, 1, true, false),
                    "Strain between samples of the time series.");
  prm.declare_entry("Seed", "1", Pattern::integer(0, std::numeric_limits<long long>::max()),
                    "Seed of the packing and initial velocities: the same seed gives the same run.");
  prm.declare_entry("Threads", "1", Pattern::integer(1, 1024), "OpenMP threads.");
  prm.declare_entry("Checkpoint interval steps", "0", Pattern::integer(0, std::numeric_limits<long long>::max()),
                    "Write DIR/checkpoint.h5 (the whole state, replaced atomically) once this many steps have passed "
                    "since the last one, at the end of a sample; 0: not by steps. `--resume` continues from it.");
  prm.declare_entry("Checkpoint interval minutes", "30", Pattern::real(0, inf),
                    "Write DIR/checkpoint.h5 once this much wall time has passed since the last one (checked at the "
                    "end of each sample); 0: not by time.",
                    "min");
  prm.leave_subsection();

  prm.enter_subsection("Output");
  prm.declare_entry("Snapshot interval", "0", Pattern::real(0, inf),
                    "Write a particle snapshot (DIR/particles.h5 and DIR/particles.xmf for ParaView) at the start, at "
                    "the first step past every multiple of this strain, and at the end; 0: not by strain.");
  prm.declare_entry("Snapshot interval steps", "0", Pattern::integer(0, std::numeric_limits<long long>::max()),
                    "Write a particle snapshot every this many steps (and at the start and the end); 0: not by steps.");
  prm.declare_entry("Snapshot contacts", "false", Pattern::boolean(),
                    "Particle snapshots also hold their step's contacts (/contacts: pair tags, contact point, "
                    "normal, force, branch vectors), which `bagnold homogenize` needs for the collisional stress, "
                    "fabric and coordination of saved snapshots; about 150 bytes per contact.");
  declare_microstructure_parameters(prm);
  prm.leave_subsection();
}

ShearCellSettings parse_shear_cell_parameters(const cli::ParameterHandler& prm) {
  ShearCellSettings s;
  const auto fail = [](const std::string& key, const std::string& value, const std::string& why) {
    throw cli::ParameterError("Parameter \"" + key + "\" = \"" + value + "\" " + why);
  };
  s.diameter = prm.get_double("Particles/Equivalent diameter");
  const ParticleShapeSettings shape = parse_particle_shape_parameters(prm, s.diameter);
  s.shape = shape.shape;
  s.aspect_ratio = shape.aspect_ratio;
  s.spheres_per_particle = shape.spheres_per_particle;
  s.blockiness = shape.blockiness;
  s.size_spread = prm.get_double("Particles/Size spread");
  s.material.density = prm.get_double("Particles/Density");
  s.number = std::size_t(prm.get_integer("Particles/Number"));

  const MaterialSettings material = parse_material_parameters(prm);
  const double density = s.material.density;
  s.material = material.material;
  s.material.density = density;
  s.normal_model = material.normal_model;
  s.normal_stiffness = material.normal_stiffness;

  s.control = prm.get("Shear cell/Control") == "fixed pressure" ? ShearControl::fixed_pressure
                                                                 : ShearControl::fixed_solid_fraction;
  s.solid_fraction = prm.get_double("Shear cell/Solid fraction");
  if (s.shape != ParticleShape::sphere && s.solid_fraction > dem::max_rigid_packing_fraction)
    fail("Shear cell/Solid fraction", prm.get("Shear cell/Solid fraction"),
         "exceeds " + std::to_string(dem::max_rigid_packing_fraction) + ", the densest packing of non-spherical shapes");
  s.pressure = prm.get_double("Shear cell/Pressure");
  s.shear_rate = prm.get_double("Shear cell/Shear rate");
  const std::vector<double> aspect = prm.get_list_of_doubles("Shear cell/Box aspect");
  if (aspect.size() != 3) fail("Shear cell/Box aspect", prm.get("Shear cell/Box aspect"), "must hold three ratios");
  s.box_aspect = {aspect[0], aspect[1], aspect[2]};
  s.servo_gain = prm.get_double("Shear cell/Servo gain");
  s.packing_start = prm.get("Shear cell/Initial orientations") == "nematic" ? dem::RigidPackingStart::nematic
                                                                           : dem::RigidPackingStart::isotropic;

  s.time_step_factor = prm.get_double("Run/Time step factor");
  s.time_step = prm.get_double("Run/Time step");
  s.neighbor_skin = prm.get_double("Run/Neighbor skin");
  s.max_steps = std::uint64_t(prm.get_integer("Run/Max steps"));
  s.max_strain = prm.get_double("Run/Max strain");
  s.min_steady_strain = prm.get_double("Run/Min steady strain");
  s.target_relative_error = prm.get_double("Run/Target relative error");
  s.sample_strain = prm.get_double("Run/Sample strain");
  s.seed = std::uint64_t(prm.get_integer("Run/Seed"));
  s.threads = int(prm.get_integer("Run/Threads"));
  s.checkpoint_interval_steps = std::uint64_t(prm.get_integer("Run/Checkpoint interval steps"));
  s.checkpoint_interval_minutes = prm.get_double("Run/Checkpoint interval minutes");
  s.snapshot_interval_strain = prm.get_double("Output/Snapshot interval");
  s.snapshot_interval_steps = std::uint64_t(prm.get_integer("Output/Snapshot interval steps"));
  s.snapshot_contacts = prm.get_bool("Output/Snapshot contacts");
  s.microstructure = parse_microstructure_parameters(prm);

  // The periodic box must exceed twice the pair range 2 d_max + skin in every direction, so that
  // each pair has one nearest image.
  // d_max: the largest diameter, of the bounding sphere for non-spherical shapes (each body the
  // shape scaled by its diameter over d).
  double d_max = s.diameter;
  if (s.shape == ParticleShape::spherocylinder)
    d_max = 2.0 * dem::SpherocylinderBody::from_equivalent_diameter(s.diameter, s.aspect_ratio).bounding_radius();
  if (s.shape == ParticleShape::cylinder)
    d_max = 2.0 * dem::CylinderBody::from_equivalent_diameter(s.diameter, s.aspect_ratio).bounding_radius();
  if (s.shape == ParticleShape::glued_spheres)
    d_max = 2.0 * glued_sphere_rod(s).bounding_radius();
  if (s.shape == ParticleShape::superquadric)
    d_max = 2.0 * superquadric_body(s).bounding_radius();
  d_max *= 1.0 + s.size_spread;
  const double volume = double(s.number) * std::numbers::pi / 6.0 * std::pow(s.diameter, 3) *
                        (1.0 + s.size_spread * s.size_spread) / s.solid_fraction;
  const double scale = std::cbrt(volume / (s.box_aspect.x * s.box_aspect.y * s.box_aspect.z));
  const double shortest = scale * std::min({s.box_aspect.x, s.box_aspect.y, s.box_aspect.z});
  const double needed = 2.0 * (d_max + s.neighbor_skin * s.diameter);
  if (shortest <= needed) {
    const double min_number = double(s.number) * std::pow(needed / shortest, 3);
    std::ostringstream why;
    why << "is too small: the shortest box side would be " << shortest / s.diameter << " diameters, and it must exceed "
        << needed / s.diameter << " (twice the pair range); use at least " << std::ceil(min_number) + 1 << " particles";
    fail("Particles/Number", prm.get("Particles/Number"), why.str());
  }
  if (s.min_steady_strain > s.max_strain)
    fail("Run/Min steady strain", prm.get("Run/Min steady strain"), "must not exceed Run/Max strain");
  return s;
}

}  // namespace bagnold::app
