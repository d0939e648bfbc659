#include "dem_chute_output.h"

#include <filesystem>

#include "coarse_grained_output.h"
#include "durable_file.h"
#include "dem_run_facts.h"
#include "hdf5_file.h"

namespace bagnold::app {

namespace {

void write_vectors(Hdf5File& f, const std::string& path, const std::vector<Eigen::Vector3d>& v, const std::string& unit) {
  std::vector<double> flat;
  for (const Eigen::Vector3d& x : v) flat.insert(flat.end(), {x.x(), x.y(), x.z()});
  f.write_matrix(path, flat.data(), v.size(), 3, unit);
}

void write_tensors(Hdf5File& f, const std::string& path, const std::vector<Eigen::Matrix3d>& t) {
  std::vector<double> flat;
  for (const Eigen::Matrix3d& s : t)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) flat.push_back(s(i, j));
  f.write_matrix(path, flat.data(), t.size(), 9, "Pa");
  f.attribute(path, "convention",
              "compressive positive; row-major sigma_ij per node; x down the slope, y normal to the base, z across");
}

}  // namespace

void write_dem_chute_results(const std::string& path, const DemChuteSettings& s, const DemChuteResult& r,
                             const Provenance& prov) {
  write_hdf5_durably(path, [&](Hdf5File& f) {
    f.write("/profile/height", r.height, "m");
    f.attribute("/profile/height", "definition", "height above the base surface (mean top of the base spheres)");
    f.write("/profile/solid_fraction", r.solid_fraction, "1");
    f.write("/profile/velocity_x", r.velocity_x, "m/s");
    f.write("/profile/solid_fraction_stderr", r.solid_fraction_stderr, "1");
    f.write("/profile/velocity_x_stderr", r.velocity_x_stderr, "m/s");
    write_vectors(f, "/profile/velocity", r.velocity, "m/s");
    write_tensors(f, "/profile/kinetic_stress", r.kinetic_stress);
    write_tensors(f, "/profile/contact_stress", r.contact_stress);
    std::vector<Eigen::Matrix3d> total(r.kinetic_stress.size());
    for (std::size_t k = 0; k < total.size(); ++k) total[k] = r.kinetic_stress[k] + r.contact_stress[k];
    write_tensors(f, "/profile/stress", total);
    f.attribute("/profile", "definition",
                "coarse-grained fields (/fields, kernel and kernel_width there), time-averaged over the averaging "
                "window, heights shifted to the base surface; velocity = averaged momentum density / averaged "
                "density; *_stderr by blocking");
    write_coarse_grained_fields(f, r.fields, r.coarse_graining);
    f.write("/profile/binned/height", r.bin_height, "m");
    f.write("/profile/binned/velocity_x", r.bin_velocity_x, "m/s");
    f.write("/profile/binned/particles", r.bin_particles, "1");
    if (!r.bin_order_parameter.empty()) {
      f.write("/profile/binned/order_parameter", r.bin_order_parameter, "1");
      f.attribute("/profile/binned/order_parameter", "definition",
                  "largest eigenvalue S of the bin's order tensor Q = <3/2 u u - 1/2 I> of the body axes u, averaged "
                  "over the window: 0 isotropic, 1 aligned (a few bodies per bin give S ~ N^-1/2)");
    }
    f.write("/timeseries/time", r.time, "s");
    f.write("/timeseries/kinetic_energy", r.kinetic_energy, "J");
    f.attribute("/timeseries/kinetic_energy", "definition", "translational kinetic energy per flowing sphere");
    f.write("/timeseries/mean_velocity_x", r.mean_velocity_x, "m/s");

    f.write("/summary/inclination", s.inclination, "rad");
    f.write("/summary/depth", s.depth * s.diameter, "m");
    f.attribute("/summary/depth", "definition", "nominal depth: the layer's height at solid fraction 0.6");
    f.write("/summary/diameter", s.diameter, "m");
    f.write("/summary/density", s.material.density, "kg/m^3");
    f.write("/summary/gravity", s.gravity, "m/s^2");
    f.write("/summary/friction", s.material.friction, "1");
    f.write("/summary/restitution", s.material.restitution, "1");
    f.write("/summary/kernel_width", s.kernel_width * s.diameter, "m");
    f.write("/summary/flowing_particles", double(r.flowing), "1");
    f.write("/summary/base_particles", double(r.base), "1");
    f.write("/summary/period_x", s.length * s.diameter, "m");
    f.write("/summary/period_z", s.width * s.diameter, "m");
    f.write("/summary/lid_height", r.lid_height, "m");
    f.write("/summary/box_height", r.box_height, "m");
    f.write("/summary/mean_velocity", r.mean_velocity, "m/s");
    f.write("/summary/kinetic_energy_relative_change", r.kinetic_energy_relative_change, "1");
    f.attribute("/summary/kinetic_energy_relative_change", "definition",
                "(second half - first half) / mean of the kinetic energy over the averaging window; near 0 when steady");
    f.write("/summary/basal_normal_stress", r.basal_normal_stress, "Pa");
    f.attribute("/summary/basal_normal_stress", "definition",
                "the y force of the base's contacts (its fixed spheres' and the plane's under them, all of a flat "
                "base's) on the flowing particles over the base's area, mean over the averaging window's samples "
                "(steady: their weight per area, m g cos(theta) / A, plus the lid's push where grains reach the "
                "lid, which is left out: it bounds the top, and what it pushes down the base carries); the profile's "
                "sigma_yy is below it near the base, where the kernel spreads these forces about the base spheres' "
                "centres");
    f.write("/summary/basal_normal_stress_stderr", r.basal_normal_stress_stderr, "Pa");
    f.attribute("/summary/basal_normal_stress_stderr", "definition", "blocking standard error of basal_normal_stress");
    f.write("/summary/samples", double(r.samples), "1");
    write_dem_run_facts(f, r);

    write_provenance(f, "bagnold dem", prov);
    f.attribute("/", "scene", "chute");
    f.attribute("/", "shape", r.shape.empty() ? std::string("sphere") : r.shape);
  });
  const std::filesystem::path results(path);
  write_coarse_grained_xdmf((results.parent_path() / "fields.xmf").string(), results.filename().string(),
                            r.coarse_graining.grid);
}

}  // namespace bagnold::app
