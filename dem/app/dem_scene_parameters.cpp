#include "dem_scene_parameters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "bagnold/dem/walls/stl_reader.h"
#include "material_parameters.h"
#include "particle_shape_parameters.h"

namespace bagnold::app {

using cli::Pattern;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

[[noreturn]] void fail(const cli::ParameterHandler& prm, const std::string& key, const std::string& why) {
  throw cli::ParameterError("Parameter \"" + key + "\" = \"" + prm.get(key) + "\" " + why);
}

std::vector<double> reals(const cli::ParameterHandler& prm, const std::string& key, std::size_t n) {
  const std::vector<double> v = prm.get_list_of_doubles(key);
  if (v.size() != n) fail(prm, key, "must hold " + std::to_string(n) + " numbers");
  return v;
}

dem::Vec3 vec(const std::vector<double>& v, std::size_t k) { return {v[k], v[k + 1], v[k + 2]}; }

// One wall of Parts/Walls: "plane px py pz nx ny nz", "rectangle c a b", "cylinder base axis radius
// length [inside|outside]", "cone base axis a0 r0 a1 r1 [inside|outside]", "stl FILE [scale]".
dem::Wall parse_wall(const cli::ParameterHandler& prm, const std::string& key, const std::string& text,
                     const std::filesystem::path& folder, double reach) {
  std::istringstream in(text);
  std::string kind;
  in >> kind;
  const auto numbers = [&](std::size_t n) {
    std::vector<double> v(n);
    for (double& x : v)
      if (!(in >> x)) fail(prm, key, "has a '" + kind + "' wall that needs " + std::to_string(n) + " numbers: " + text);
    return v;
  };
  const auto side = [&] {
    std::string s;
    if (!(in >> s) || s == "inside") return dem::ConeWall::Side::inside;
    if (s == "outside") return dem::ConeWall::Side::outside;
    fail(prm, key, "has a wall side '" + s + "' (inside or outside): " + text);
  };
  const auto unit = [&](const dem::Vec3& v) {
    if (!(norm(v) > 0.0)) fail(prm, key, "has a zero direction in: " + text);
    return (1.0 / norm(v)) * v;
  };
  if (kind == "plane") {
    const auto v = numbers(6);
    return {dem::PlaneWall{vec(v, 0), unit(vec(v, 3))}};
  }
  if (kind == "rectangle") {
    const auto v = numbers(9);
    if (std::abs(dot(vec(v, 3), vec(v, 6))) > 1e-12 * norm(vec(v, 3)) * norm(vec(v, 6)))
      fail(prm, key, "has a rectangle whose half-edges are not orthogonal: " + text);
    return {dem::RectangleWall{vec(v, 0), vec(v, 3), vec(v, 6)}};
  }
  if (kind == "cylinder") {
    const auto v = numbers(8);
    return {dem::cylinder_wall(vec(v, 0), unit(vec(v, 3)), v[6], v[7], side())};
  }
  if (kind == "cone") {
    const auto v = numbers(10);
    if (v[6] < 0 || v[8] < 0 || (v[5] == v[7] && v[6] == v[8]))
      fail(prm, key, "has a cone with a negative radius or an empty meridian: " + text);
    return {dem::ConeWall{vec(v, 0), unit(vec(v, 3)), v[5], v[6], v[7], v[8], side()}};
  }
  if (kind == "stl") {
    std::string file;
    double scale = 1.0;
    if (!(in >> file)) fail(prm, key, "has an 'stl' wall without a file name");
    if (std::string word; in >> word) {  // the optional scale
      std::istringstream number(word);
      if (!(number >> scale) || !number.eof() || !(scale > 0.0) || !std::isfinite(scale))
        fail(prm, key, "has an 'stl' wall whose scale '" + word + "' is not a positive number");
    }
    const std::filesystem::path path = std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : folder / file;
    try {
      return {dem::MeshWall(dem::read_stl(path.string(), scale), reach)};
    } catch (const dem::StlError& e) {
      fail(prm, key, std::string("names an unreadable mesh: ") + e.what());
    }
  }
  fail(prm, key, "has a wall '" + kind + "' (plane, rectangle, cylinder, cone or stl)");
}

// `reach`: the largest particle radius (the bounding radius of rigid bodies).
std::vector<dem::Wall> parse_walls(const cli::ParameterHandler& prm, const std::string& key,
                                   const std::filesystem::path& folder, double reach) {
  std::vector<dem::Wall> walls;
  std::istringstream in(prm.get(key));
  std::string item;
  while (std::getline(in, item, ';'))
    if (item.find_first_not_of(" \t") != std::string::npos) walls.push_back(parse_wall(prm, key, item, folder, reach));
  return walls;
}

ParticleShapeSettings particle_shape(const cli::ParameterHandler& prm) {
  return parse_particle_shape_parameters(prm, prm.get_double("Particles/Equivalent diameter"));
}

// The largest particle diameter of the sizes: of the bounding sphere for rigid bodies.
double largest_diameter(const cli::ParameterHandler& prm, const dem::SizeDistribution& sizes) {
  const double d = dem::diameter_range(sizes).max;
  const ParticleShapeSettings shape = particle_shape(prm);
  if (shape.shape == ParticleShape::sphere) return d;
  return with_body_shape(shape, d, [](const auto& body) { return 2.0 * body.bounding_radius(); });
}

dem::SizeDistribution parse_sizes(const cli::ParameterHandler& prm) {
  const double d = prm.get_double("Particles/Equivalent diameter"), rho = prm.get_double("Particles/Density");
  const std::string kind = prm.get("Insertion/Size distribution");
  if (kind == "uniform") {
    const double s = prm.get_double("Insertion/Diameter spread");
    return dem::UniformDiameters{d * (1 - s), d * (1 + s)};
  }
  if (kind == "log-normal") {
    const double sigma = prm.get_double("Insertion/Log-normal sigma");
    return dem::LogNormalDiameters{d, sigma, d * std::exp(-3 * sigma), d * std::exp(3 * sigma)};
  }
  const std::vector<double> ds = prm.get_list_of_doubles("Insertion/Mix diameters");
  std::vector<double> rhos = prm.get_list_of_doubles("Insertion/Mix densities");
  const std::vector<double> phi = prm.get_list_of_doubles("Insertion/Mix volume fractions");
  if (ds.empty()) fail(prm, "Insertion/Mix diameters", "must list the kinds' diameters (in d) for a mix");
  if (rhos.empty()) rhos.assign(ds.size(), rho);
  if (rhos.size() != ds.size()) fail(prm, "Insertion/Mix densities", "must hold one density per mix diameter");
  // Rigid bodies of several sizes are one shape scaled (RigidBodyStore::scale), of one density.
  if (particle_shape(prm).shape != ParticleShape::sphere &&
      std::any_of(rhos.begin(), rhos.end(), [&](double r) { return r != rhos.front(); }))
    fail(prm, "Insertion/Mix densities", "must be one density for non-spherical shapes (a mix of sizes only)");
  if (phi.size() != ds.size()) fail(prm, "Insertion/Mix volume fractions", "must hold one fraction per mix diameter");
  double total = 0;
  for (double f : phi) total += f;
  if (std::abs(total - 1.0) > 1e-9) fail(prm, "Insertion/Mix volume fractions", "must sum to 1");
  dem::DiscreteMix mix;
  for (std::size_t k = 0; k < ds.size(); ++k) mix.kinds.push_back({ds[k] * d, rhos[k], std::uint32_t(k)});
  mix.volume_fractions = phi;
  return mix;
}

}  // namespace

void declare_scene_parameters(cli::ParameterHandler& prm) {
  prm.enter_subsection("Hopper");
  prm.declare_entry("Geometry", "slot", Pattern::selection({"slot", "cylinder"}),
                    "slot: a quasi-2D silo, periodic across its Depth, with a slot orifice along the whole depth "
                    "(2D Beverloo, W ~ (D - k d)^(3/2)); cylinder: a cylindrical silo of diameter Width with a round "
                    "orifice (3D Beverloo, W ~ (D - k d)^(5/2)).");
  prm.declare_entry("Width", "20", Pattern::real(2, 1000), "Silo width W (slot) or diameter (cylinder), in diameters d.");
  prm.declare_entry("Depth", "4", Pattern::real(2.5, 1000),
                    "Period across the slot (z), in d; must exceed twice the pair range (d_max + skin). Ignored by "
                    "the cylinder.");
  prm.declare_entry("Height", "40", Pattern::real(8, 10000),
                    "Height of the silo walls above the orifice (the lid), in d; the pouring band is its top 6 d.");
  prm.declare_entry("Orifice width", "6", Pattern::real(0.5, 1000, false, false),
                    "Orifice width D (slot) or diameter (cylinder), in d; must be below Width.");
  prm.declare_entry("Hopper half-angle", "90", Pattern::real(0, 90, true, false),
                    "Angle of the bottom to the vertical: 90 is a flat-bottomed silo, smaller a wedge (slot) or "
                    "conical (cylinder) hopper from the orifice's edge up to the side wall.",
                    "deg");
  prm.declare_entry("Wall friction", "0.5", Pattern::real(0, inf), "Coulomb friction of the silo walls and bottom.");
  prm.declare_entry("Fill height", "30", Pattern::real(1, 10000),
                    "Height of the fill above the orifice, in d: the poured number is the silo's volume up to it at "
                    "solid fraction 0.6. Must leave the 6 d pouring band free (Fill height <= Height - 6).");
  prm.declare_entry("Gravity", "9.81", Pattern::real(0, inf, true), "Magnitude g of gravity (along -y).", "m/s^2");
  prm.declare_entry("Refill", "true", Pattern::boolean(),
                    "Pour again at the top what leaves through the orifice, so that the fill height and the flow "
                    "stay steady (false: the silo empties).");
  prm.declare_entry("Fill rate", "0", Pattern::real(0, inf),
                    "Spheres poured per second during the fill; 0 pours as fast as the band has room.", "1/s");
  prm.leave_subsection();

  prm.enter_subsection("Insertion");
  prm.declare_entry("Size distribution", "uniform", Pattern::selection({"uniform", "log-normal", "mix"}),
                    "Diameters (equivalent, for non-spherical shapes: the bodies are the shape scaled) of the poured "
                    "particles: uniform in d (1 +- spread); log-normal of median d and "
                    "Log-normal sigma, truncated at 3 sigma; or a mix of kinds (Mix ...) given by volume fraction.");
  prm.declare_entry("Diameter spread", "0.1", Pattern::real(0, 0.5, false, true),
                    "Half-width of the uniform distribution relative to d (some spread prevents crystallisation).");
  prm.declare_entry("Log-normal sigma", "0.1", Pattern::real(0, 1), "Standard deviation of ln(diameter).");
  prm.declare_entry("Mix diameters", "", Pattern::list_of_reals(0.01, 100),
                    "Diameters of the mix's kinds, in d (kind k is particle type k).");
  prm.declare_entry("Mix densities", "", Pattern::list_of_reals(1e-3, 1e6),
                    "Densities of the mix's kinds; empty: all Particles/Density.", "kg/m^3");
  prm.declare_entry("Mix volume fractions", "", Pattern::list_of_reals(0, 1),
                    "Volume fractions of the mix's kinds, summing to 1.");
  prm.leave_subsection();

  prm.enter_subsection("Discharge");
  prm.declare_entry("Fill time", "200", Pattern::real(0, inf, true),
                    "Longest pouring, in sqrt(d/g) (d the largest diameter); a fill not done by then stops there.");
  prm.declare_entry("Settle time", "50", Pattern::real(0, inf),
                    "Longest settling after the fill, in sqrt(d/g): it ends when the mean speed is below 0.01 "
                    "sqrt(g d).");
  prm.declare_entry("Discharge time", "100", Pattern::real(0, inf, true),
                    "Duration of the discharge after the gate opens, in sqrt(d/g).");
  prm.declare_entry("Sample interval", "0.5", Pattern::real(0, inf, true),
                    "Interval of the discharge time series, in sqrt(d/g); the steady window needs >= 100 samples.");
  prm.leave_subsection();

  prm.enter_subsection("Parts");
  prm.declare_entry("Box", "0.04, 0.06, 0.04", Pattern::list_of_reals(0, inf),
                    "Lengths of the periodic box Lx, Ly, Lz (Scene/Preset = none).", "m");
  prm.declare_entry("Gravity vector", "0, -9.81, 0", Pattern::list_of_reals(-inf, inf), "Acceleration of gravity.",
                    "m/s^2");
  prm.declare_entry("Walls", "", Pattern::anything(),
                    "Walls separated by ';', lengths in m: 'plane px py pz nx ny nz' (a half-space, n into the "
                    "particles), 'rectangle cx cy cz ax ay az bx by bz' (half-edges a, b), 'cylinder bx by bz ux uy "
                    "uz R length [inside|outside]', 'cone bx by bz ux uy uz a0 r0 a1 r1 [inside|outside]' (axial "
                    "coordinate and radius of both ends), 'stl FILE [scale]' (a triangle mesh, path relative to "
                    "the parameter file).");
  prm.declare_entry("Gate walls", "", Pattern::anything(),
                    "Walls, as in Walls, that are removed when the discharge starts (a gate under an orifice).");
  prm.declare_entry("Wall friction", "0.5", Pattern::real(0, inf), "Coulomb friction of every wall.");
  prm.declare_entry("Insertion region", "0.005, 0.04, 0.005, 0.035, 0.055, 0.035", Pattern::list_of_reals(-inf, inf),
                    "Corners x0, y0, z0, x1, y1, z1 of the box the spheres are poured into.", "m");
  prm.declare_entry("Insertion count", "500", Pattern::integer(1, 100000000), "Spheres poured.");
  prm.declare_entry("Insertion rate", "0", Pattern::real(0, inf), "Spheres per second; 0: as fast as they fit.",
                    "1/s");
  prm.declare_entry("Outflow regions", "", Pattern::anything(),
                    "Boxes 'x0 y0 z0 x1 y1 z1' separated by ';' (m): a sphere whose centre enters one is removed and "
                    "counted as discharged.");
  prm.declare_entry("Refill", "false", Pattern::boolean(), "Pour again what leaves through the outflow regions.");
  prm.leave_subsection();
}

HopperSettings parse_hopper_parameters(const cli::ParameterHandler& prm) {
  HopperSettings s;
  s.geometry = prm.get("Hopper/Geometry") == "slot" ? HopperSettings::Geometry::slot : HopperSettings::Geometry::cylinder;
  s.width = prm.get_double("Hopper/Width");
  s.depth = prm.get_double("Hopper/Depth");
  s.height = prm.get_double("Hopper/Height");
  s.orifice = prm.get_double("Hopper/Orifice width");
  s.half_angle = prm.get_double("Hopper/Hopper half-angle");
  s.wall_friction = prm.get_double("Hopper/Wall friction");
  s.fill_height = prm.get_double("Hopper/Fill height");
  s.gravity = prm.get_double("Hopper/Gravity");
  s.refill = prm.get_bool("Hopper/Refill");
  s.fill_rate = prm.get_double("Hopper/Fill rate");
  s.diameter = prm.get_double("Particles/Equivalent diameter");
  s.density = prm.get_double("Particles/Density");
  s.sizes = parse_sizes(prm);
  s.seed = std::uint64_t(prm.get_integer("Run/Seed"));
  if (s.orifice >= s.width) fail(prm, "Hopper/Orifice width", "must be below Hopper/Width");
  if (s.fill_height > s.height - 6) fail(prm, "Hopper/Fill height", "must be at most Hopper/Height - 6 (the pouring band)");
  const double d_max = largest_diameter(prm, s.sizes) / s.diameter;
  const double needed = 2.0 * (d_max + prm.get_double("Run/Neighbor skin") * d_max);
  if (s.geometry == HopperSettings::Geometry::slot && s.depth <= needed)
    fail(prm, "Hopper/Depth", "must exceed " + std::to_string(needed) + " d (twice the pair range d_max + skin)");
  if (s.orifice <= d_max) fail(prm, "Hopper/Orifice width", "must exceed the largest diameter");
  return s;
}

DemScene parse_scene_parts(const cli::ParameterHandler& prm, const std::filesystem::path& folder) {
  DemScene sc;
  sc.name = "none";
  sc.box = vec(reals(prm, "Parts/Box", 3), 0);
  if (!(sc.box.x > 0 && sc.box.y > 0 && sc.box.z > 0)) fail(prm, "Parts/Box", "must be three positive lengths");
  sc.gravity = vec(reals(prm, "Parts/Gravity vector", 3), 0);
  if (!(norm(sc.gravity) > 0)) fail(prm, "Parts/Gravity vector", "must not vanish (the time unit is sqrt(d/g))");
  dem::InsertionRequest pour;
  const std::vector<double> region = reals(prm, "Parts/Insertion region", 6);
  pour.region = {vec(region, 0), vec(region, 3)};
  pour.sizes = parse_sizes(prm);
  pour.density = prm.get_double("Particles/Density");
  pour.count = std::size_t(prm.get_integer("Parts/Insertion count"));
  pour.rate = prm.get_double("Parts/Insertion rate");
  pour.seed = std::uint64_t(prm.get_integer("Run/Seed"));
  const dem::Vec3 size = pour.region.size();
  const double d_max = largest_diameter(prm, pour.sizes);
  if (!(size.x > d_max && size.y > d_max && size.z > d_max))
    fail(prm, "Parts/Insertion region", "must be wider than the largest diameter (of the bounding sphere for "
                                        "non-spherical shapes) in every direction");
  sc.insertions.push_back(pour);
  const double reach = 0.5 * d_max;
  sc.walls = parse_walls(prm, "Parts/Walls", folder, reach);
  sc.gate = parse_walls(prm, "Parts/Gate walls", folder, reach);
  sc.wall_friction = prm.get_double("Parts/Wall friction");
  sc.refill = prm.get_bool("Parts/Refill");
  std::istringstream in(prm.get("Parts/Outflow regions"));
  std::string item;
  while (std::getline(in, item, ';')) {
    std::istringstream box(item);
    std::vector<double> v(6);
    std::size_t n = 0;
    while (n < 6 && box >> v[n]) ++n;
    if (n == 0) continue;
    if (n != 6) fail(prm, "Parts/Outflow regions", "has a region without six numbers: '" + item + "'");
    sc.outflows.push_back({vec(v, 0), vec(v, 3)});
  }
  return sc;
}

DemSceneRun parse_scene_run(const cli::ParameterHandler& prm) {
  DemSceneRun r;
  const MaterialSettings material = parse_material_parameters(prm);
  r.material = material.material;
  r.material.density = prm.get_double("Particles/Density");
  r.normal_model = material.normal_model;
  r.normal_stiffness = material.normal_stiffness;
  r.time_step_factor = prm.get_double("Run/Time step factor");
  r.time_step = prm.get_double("Run/Time step");
  r.neighbor_skin = prm.get_double("Run/Neighbor skin");
  r.threads = int(prm.get_integer("Run/Threads"));
  r.fill_time = prm.get_double("Discharge/Fill time");
  r.settle_time = prm.get_double("Discharge/Settle time");
  r.discharge_time = prm.get_double("Discharge/Discharge time");
  r.sample_interval = prm.get_double("Discharge/Sample interval");
  r.shape = particle_shape(prm);
  return r;
}

}  // namespace bagnold::app
