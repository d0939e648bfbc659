#include "shear_cell_output.h"

#include <filesystem>

#include "bagnold/version.h"
#include "coarse_grained_output.h"
#include "durable_file.h"
#include "hdf5_file.h"
#include "homogenization_output.h"
#include "narrow_phase_failure_output.h"

namespace bagnold::app {

namespace {

void describe(Hdf5File& f, const std::string& path, const std::string& definition) {
  f.attribute(path, "definition", definition);
}

void write_estimate(Hdf5File& f, const std::string& name, const Estimate& e, const std::string& unit) {
  f.write("/summary/" + name, e.mean, unit);
  f.write("/summary/" + name + "_stderr", e.standard_error, unit);
  f.attribute("/summary/" + name, "effective_samples", e.effective_samples);
}

// The homogenization library's summaries and distributions (homogenization_output.h), and what the
// shear cell adds to them.
void write_microstructure(Hdf5File& f, const ShearCellMicrostructure& m) {
  write_microstructure_summary(f, m.summary);
  write_steady_mean(f, "rotational_temperature", m.rotational_temperature, "m^2/s^2",
                    "sum (w - W).I(w - W) / (3 sum m) about the mean spin W = -shear_rate/2 e_z, per unit mass as "
                    "granular_temperature");
  write_steady_mean(f, "contact_radial_distribution", m.contact_radial_distribution, "1",
                    "g of the centres on the shell [d, 1.05 d) just outside contact (NaN for non-spherical bodies)");
  f.write("/summary/shear_banded", m.velocity_profile.shear_banded ? 1.0 : 0.0, "1");
  describe(f, "/summary/shear_banded",
           "1 if the window-averaged v_x(y) leaves its fitted line by more than 10% of the velocity difference "
           "across the cell (/distributions/velocity_profile)");
  write_contact_distributions(f, m.contacts, &m.contacts_stderr);
  f.attribute("/distributions/contacts/contact_density", "pooled",
              "the contacts of every sample of the averaging window together");
  write_velocity_profile(f, m.velocity_profile);
  write_radial_distribution(f, m.radial_distribution, &m.radial_distribution_stderr);
  if (!m.flow_plane_angle.density.empty())
    write_orientation_distributions(f, m.flow_plane_angle, m.flow_polar_angle, &m.flow_plane_angle_stderr,
                                    &m.flow_polar_angle_stderr);
  if (!m.fields.mean.density.empty()) write_coarse_grained_fields(f, m.fields, m.coarse_graining);
}

void write_tensor(Hdf5File& f, const std::string& path, const Tensor3& t) {
  f.write_matrix(path, &t.a[0][0], 3, 3, "Pa");
  f.attribute(path, "convention", "compressive positive; rows i, columns j of sigma_ij; x flow, y gradient, z vorticity");
}

}  // namespace

void write_provenance(Hdf5File& f, const std::string& program, const Provenance& prov) {
  f.attribute("/", "program", program);
  f.attribute("/", "version", bagnold::version);
  f.attribute("/", "git_hash", bagnold::git_hash);
  f.attribute("/", "parameters", prov.parameters);
  f.attribute("/", "command_line", prov.command_line);
  f.attribute("/", "host", prov.host);
  f.attribute("/", "start_time", prov.start_time);
  f.attribute("/", "end_time", prov.end_time);
  f.attribute("/", "threads", double(prov.threads));
  f.attribute("/", "seed", std::to_string(prov.seed));
}

void write_shear_cell_results(const std::string& path, const ShearCellResult& r, const Provenance& prov) {
  write_hdf5_durably(path, [&](Hdf5File& f) {
    write_estimate(f, "pressure", r.pressure, "Pa");
    write_estimate(f, "shear_stress", r.shear_stress, "Pa");
    write_estimate(f, "normalized_pressure", r.normalized_pressure, "1");
    write_estimate(f, "normalized_shear_stress", r.normalized_shear_stress, "1");
    write_estimate(f, "friction_coefficient", r.friction_coefficient, "1");
    write_estimate(f, "granular_temperature", r.granular_temperature, "m^2/s^2");
    f.attribute("/summary/granular_temperature", "definition",
                "translational temperature sum m |v - u(y)|^2 / (3 sum m) about the mean shear flow u");
    write_estimate(f, "solid_fraction", r.solid_fraction, "1");
    write_estimate(f, "inertial_number", r.inertial_number, "1");
    write_estimate(f, "normal_stress_yy", r.normal_stress_yy, "Pa");
    write_estimate(f, "friction_coefficient_yy", r.friction_coefficient_yy, "1");
    write_estimate(f, "inertial_number_yy", r.inertial_number_yy, "1");
    write_microstructure(f, r.microstructure);
    write_tensor(f, "/summary/stress", r.stress);
    write_tensor(f, "/summary/stress_kinetic", r.stress_kinetic);
    write_tensor(f, "/summary/stress_collisional", r.stress_collisional);
    write_tensor(f, "/summary/stress_stderr", r.stress_stderr);
    write_tensor(f, "/summary/stress_kinetic_stderr", r.stress_kinetic_stderr);
    write_tensor(f, "/summary/stress_collisional_stderr", r.stress_collisional_stderr);
    describe(f, "/summary/stress_stderr",
             "blocking standard error of each component of the total stress, blocked as one series (so it carries "
             "the covariance of the kinetic and collisional parts)");
    f.write("/summary/shear_rate", r.shear_rate, "1/s");
    f.write("/summary/strain", r.strain, "1");
    f.write("/summary/steady_from_strain", r.steady_from_strain, "1");
    describe(f, "/summary/steady_from_strain",
             "strain of the first averaged sample: every steady mean averages from there (/summary/averaging_window)");
    f.write("/summary/correlation_strain", r.correlation_strain, "1");
    f.write("/summary/converged", r.converged ? 1.0 : 0.0, "1");
    f.write("/summary/steps", double(r.steps), "1");
    f.write("/summary/neighbor_builds", double(r.neighbor_builds), "1");
    f.write("/summary/wall_time", r.wall_time, "s");
    f.write("/summary/particle_steps_per_second", r.particle_steps_per_second, "1/s");
    f.write("/summary/shear_cpu_time", r.shear_cpu_time, "s");
    describe(f, "/summary/shear_cpu_time",
             "CPU time (user + system, all threads) of the shear phase of this session, packing excluded");
    f.write("/summary/particle_steps_per_cpu_second", r.particle_steps_per_cpu_second, "1/s");
    f.write("/summary/time_step", r.time_step, "s");
    f.write("/summary/contact_time", r.contact_time, "s");
    f.write("/summary/rayleigh_time", r.rayleigh_time, "s");
    f.write("/summary/impact_speed_scale", r.impact_speed_scale, "m/s");
    f.write("/summary/max_overlap", r.max_overlap, "diameters");
    f.write("/summary/max_approach_speed", r.max_approach_speed, "m/s");
    f.write("/diagnostics/unresolved_contacts", std::vector<std::uint64_t>{r.unresolved_contacts});
    f.attribute("/diagnostics/unresolved_contacts", "definition",
                "contacts of the sampling steps whose narrow phase did not converge, applied with no force");
    if (r.first_unresolved) write_narrow_phase_failure(f, "/diagnostics/narrow_phase_failure", *r.first_unresolved);
    const double box[3] = {r.box_lengths.x, r.box_lengths.y, r.box_lengths.z};
    f.write_matrix("/summary/box_lengths", box, 3, 1, "m");
    if (r.normal_stiffness > 0) f.write("/summary/normal_stiffness", r.normal_stiffness, "N/m");
    f.attribute("/summary", "stop_reason", r.stop_reason);
    f.attribute("/summary", "contact_law", r.contact_law);
    f.attribute("/summary", "normalization",
                "normalized_* = value / (rho d^2 shear_rate^2); shear_stress = -sigma_xy; pressure = tr(sigma)/3");

    const ShearCellTimeSeries& s = r.series;
    f.write("/timeseries/strain", s.strain, "1");
    f.write("/timeseries/pressure", s.pressure, "Pa");
    f.write("/timeseries/shear_stress", s.shear_stress, "Pa");
    f.write("/timeseries/pressure_kinetic", s.pressure_kinetic, "Pa");
    f.write("/timeseries/shear_stress_kinetic", s.shear_stress_kinetic, "Pa");
    f.write("/timeseries/granular_temperature", s.granular_temperature, "m^2/s^2");
    f.write("/timeseries/rotational_temperature", s.rotational_temperature, "m^2/s^2");
    f.write("/timeseries/coordination_number", s.coordination_number, "1");
    f.write("/timeseries/rattler_fraction", s.rattler_fraction, "1");
    f.write("/timeseries/solid_fraction", s.solid_fraction, "1");
    f.write("/timeseries/box_height", s.box_height, "m");
    f.write("/timeseries/max_overlap", s.max_overlap, "diameters");
    if (!s.order_parameter.empty()) {
      f.write("/timeseries/order_parameter", s.order_parameter, "1");
      f.write("/timeseries/director_angle", s.director_angle, "rad");
      f.write("/timeseries/a_eff", s.a_eff, "1");
    }

    write_provenance(f, "bagnold shear-cell", prov);
  });
}

}  // namespace bagnold::app
