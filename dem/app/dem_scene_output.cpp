#include "dem_scene_output.h"

#include <filesystem>

#include "dem_run_facts.h"
#include "hdf5_file.h"
#include "bagnold/homogenization/segregation_index.h"

namespace bagnold::app {

namespace {

// /timeseries/wall_force and wall_torque, [sample][wall][x, y, z], and each wall's reference point
// at t = 0 and its velocity under /walls (nothing for a scene without walls).
void write_wall_loads(Hdf5File& f, const std::vector<dem::Wall>& walls, const std::vector<std::vector<dem::Vec3>>& force,
                      const std::vector<std::vector<dem::Vec3>>& torque) {
  if (walls.empty()) return;
  const auto flat = [&](const std::vector<std::vector<dem::Vec3>>& series) {
    std::vector<double> v;
    for (const auto& sample : series)
      for (const dem::Vec3& x : sample) v.insert(v.end(), {x.x, x.y, x.z});
    return v;
  };
  const std::vector<double> fv = flat(force), tv = flat(torque);
  f.write_array("/timeseries/wall_force", fv.data(), {force.size(), walls.size(), 3}, "N");
  f.attribute("/timeseries/wall_force", "definition",
              "[sample, w, :]: force (x, y, z) the particles exert on wall w of Parts/Walls (the gate's not) at "
              "the sample's last force evaluation");
  f.write_array("/timeseries/wall_torque", tv.data(), {torque.size(), walls.size(), 3}, "N m");
  f.attribute("/timeseries/wall_torque", "definition",
              "as wall_force: the torque about the wall's reference point p0 + v t (/walls/reference_point p0, "
              "/walls/reference_velocity v: the pivot of its motion; the origin for a wall at rest)");
  std::vector<double> p0, v;
  for (const dem::Wall& w : walls) {
    p0.insert(p0.end(), {w.motion.pivot.x, w.motion.pivot.y, w.motion.pivot.z});
    v.insert(v.end(), {w.motion.velocity.x, w.motion.velocity.y, w.motion.velocity.z});
  }
  f.write_matrix("/walls/reference_point", p0.data(), walls.size(), 3, "m");
  f.write_matrix("/walls/reference_velocity", v.data(), walls.size(), 3, "m/s");
}

}  // namespace

void write_dem_scene_results(const std::string& path, const DemScene& scene, const DemSceneResult& r,
                             const Provenance& prov) {
  const std::string tmp = path + ".tmp";
  {
    Hdf5File f(tmp);
    f.write("/timeseries/time", r.time, "s");
    f.attribute("/timeseries/time", "definition", "time since the gate opened (end of each sample interval)");
    f.write("/timeseries/discharged_mass", r.discharged_mass, "kg");
    f.attribute("/timeseries/discharged_mass", "definition", "mass removed through the outflow regions since the gate opened");
    f.write("/timeseries/particles", r.particles, "1");
    f.write("/timeseries/rate", r.rate, "kg/s");
    f.attribute("/timeseries/rate", "definition", "mass discharged in the sample interval divided by the interval");
    std::vector<double> by_type;
    for (const auto& column : r.discharged_mass_by_type) by_type.insert(by_type.end(), column.begin(), column.end());
    f.write_matrix("/timeseries/discharged_mass_by_type", by_type.data(), r.discharged_mass_by_type.size(),
                   r.time.size(), "kg");
    f.attribute("/timeseries/discharged_mass_by_type", "definition", "row k: cumulative discharged mass of particle type k");
    write_wall_loads(f, scene.walls, r.wall_force, r.wall_torque);
    double inserted = 0.0;
    for (double m : r.inserted_mass_by_type) inserted += m;
    if (r.inserted_mass_by_type.size() >= 2 && r.inserted_mass_by_type[1] > 0.0 && !r.time.empty()) {
      // Species 1 (the second kind of the mix) in bins of 5 sample intervals.
      std::vector<homogenization::StreamParticle> stream;
      for (const auto& d : r.departures) stream.push_back({d.time, d.mass, d.type});
      const double interval = r.time.front();
      const homogenization::SegregationSeries s = homogenization::segregation_index(
          stream, 1, r.inserted_mass_by_type[1] / inserted, 0.0, r.time.back(), 5.0 * interval);
      f.write("/segregation/time", s.time, "s");
      f.write("/segregation/index", s.index, "1");
      f.attribute("/segregation/index", "definition",
                  "S = c / c0 - 1: c the mass fraction of particle type 1 among the particles discharged in the "
                  "bin, c0 its mass fraction in all inserted; 0 for the feed's composition");
      f.write("/segregation/index_stderr", s.standard_error, "1");
      f.write("/segregation/departures", s.departures, "1");
    }

    f.write("/summary/discharge_rate", r.discharge_rate, "kg/s");
    f.attribute("/summary/discharge_rate", "definition",
                "mean mass flow rate over the steady window (MSER-5 start, end of run or 40% of the fill left)");
    f.write("/summary/discharge_rate_stderr", r.discharge_rate_stderr, "kg/s");
    f.attribute("/summary/discharge_rate_stderr", "definition", "blocking standard error of the mean rate");
    f.write("/summary/steady", r.steady ? 1.0 : 0.0, "1");
    f.write("/summary/window_start", r.window_start, "s");
    f.write("/summary/window_end", r.window_end, "s");
    f.write("/summary/inserted_mass", r.inserted_mass, "kg");
    f.write("/summary/mass_in_scene", r.mass_in_scene, "kg");
    f.write("/summary/removed_mass", r.removed_mass, "kg");
    f.attribute("/summary/removed_mass", "definition", "all mass removed by the outflow regions, fill included");
    f.write("/summary/fill_mass", r.fill_mass, "kg");
    f.write("/summary/fill_solid_volume", r.fill_solid_volume, "m^3");
    f.attribute("/summary/fill_solid_volume", "definition",
                "solid volume of the particles in the scene when the gate opened, from each one's own size (rigid "
                "bodies: the shape's volume times the body's scale cubed); fill_mass / density where all have one density");
    f.write("/summary/bulk_density", r.bulk_density, "kg/m^3");
    f.attribute("/summary/bulk_density", "definition",
                "mass of the fill's centres in a slab of the silo (2 d above the bottom to 3 d under the fill height) "
                "over its volume, when the gate opened; 0 when the fill is too shallow for the slab");
    f.write("/summary/filled_particles", double(r.filled_particles), "1");
    f.write("/summary/inserted_particles", double(r.inserted), "1");
    f.write("/summary/removed_particles", double(r.removed), "1");
    f.write("/summary/inserted_mass_by_type", r.inserted_mass_by_type, "kg");
    f.write("/summary/fill_end_time", r.fill_end_time, "s");
    f.write("/summary/settle_end_time", r.settle_end_time, "s");
    f.write("/summary/max_diameter", r.max_diameter, "m");
    f.write("/summary/gravity", norm(scene.gravity), "m/s^2");
    f.write("/summary/wall_friction", scene.wall_friction, "1");
    f.write("/summary/refill", scene.refill ? 1.0 : 0.0, "1");
    write_dem_run_facts(f, r);
    write_provenance(f, "bagnold dem", prov);
    f.attribute("/", "scene", scene.name);
    f.close();
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace bagnold::app
