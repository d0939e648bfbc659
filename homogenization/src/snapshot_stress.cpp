#include "bagnold/homogenization/snapshot_stress.h"

namespace bagnold::homogenization {

Eigen::Matrix3d SnapshotStress::symmetric() const {
  const Eigen::Matrix3d s = total();
  return 0.5 * (s + s.transpose());
}

double SnapshotStress::antisymmetric_norm() const {
  const Eigen::Matrix3d s = total();
  return (0.5 * (s - s.transpose())).norm();
}

Eigen::Matrix3d kinetic_stress(std::span<const ParticleSample> particles, double volume, const SimpleShearFlow& flow) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (const ParticleSample& p : particles) {
    const Eigen::Vector3d v = to_eigen(p.velocity - flow.velocity(p.position));
    s += p.mass * v * v.transpose();
  }
  return s / volume;
}

Eigen::Matrix3d interaction_stress(std::span<const ContactSample> contacts, double volume, InteractionKind kind) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (const ContactSample& c : contacts)
    if (c.kind == kind) {
      const Vec3 l = kind == InteractionKind::contact ? c.branch_j - c.branch_i : c.branch;
      s += to_eigen(c.force) * to_eigen(l).transpose();
    }
  return s / volume;
}

SnapshotStress snapshot_stress(std::span<const ParticleSample> particles, std::span<const ContactSample> contacts,
                               double volume, const SimpleShearFlow& flow) {
  return {kinetic_stress(particles, volume, flow), interaction_stress(contacts, volume, InteractionKind::contact),
          interaction_stress(contacts, volume, InteractionKind::bond),
          interaction_stress(contacts, volume, InteractionKind::cohesion)};
}

namespace {
double total_mass(std::span<const ParticleSample> particles) {
  double m = 0.0;
  for (const ParticleSample& p : particles) m += p.mass;
  return m;
}
}  // namespace

double translational_temperature(std::span<const ParticleSample> particles, const SimpleShearFlow& flow) {
  double twice_kinetic = 0.0;
  for (const ParticleSample& p : particles) twice_kinetic += p.mass * dem::norm2(p.velocity - flow.velocity(p.position));
  return twice_kinetic / (3.0 * total_mass(particles));
}

double rotational_temperature(std::span<const ParticleSample> particles, const SimpleShearFlow& flow) {
  double twice_kinetic = 0.0;
  for (const ParticleSample& p : particles) {
    // w . I w for I = I_a u u^T + I_t (1 - u u^T): split w into its axial and transverse parts.
    const Vec3 w = p.angular_velocity - flow.spin();
    const double axial = dem::dot(w, p.axis);
    twice_kinetic += p.axial_inertia * axial * axial + p.transverse_inertia * (dem::norm2(w) - axial * axial);
  }
  return twice_kinetic / (3.0 * total_mass(particles));
}

}  // namespace bagnold::homogenization
