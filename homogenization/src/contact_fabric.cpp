#include "bagnold/homogenization/contact_fabric.h"

#include <cmath>
#include <complex>
#include <numbers>
#include <optional>

#include "bagnold/homogenization/flow_plane_angle.h"

namespace bagnold::homogenization {

namespace {
using Complex = std::complex<double>;

Eigen::Matrix3d direction_fabric(std::span<const ContactSample> contacts, Vec3 ContactSample::*direction) {
  Eigen::Matrix3d fabric = Eigen::Matrix3d::Zero();
  std::size_t count = 0;
  for (const ContactSample& c : contacts)
    if (c.kind == InteractionKind::contact) {
      const Eigen::Vector3d u = to_eigen(c.*direction).normalized();
      fabric += u * u.transpose();
      ++count;
    }
  return count == 0 ? fabric : Eigen::Matrix3d(fabric / double(count));
}

// A contact as seen in the flow-gradient plane.
struct PlaneContact {
  double angle;  // of the projected normal, rad
  double normal_force, tangential_force, normal_branch, tangential_branch;
};

std::optional<PlaneContact> in_flow_plane(const ContactSample& c) {
  if (c.kind != InteractionKind::contact) return std::nullopt;
  const double length = std::hypot(c.normal.x, c.normal.y);
  if (length == 0.0) return std::nullopt;
  const double nx = c.normal.x / length, ny = c.normal.y / length;
  return PlaneContact{std::atan2(ny, nx), c.force.x * nx + c.force.y * ny, -c.force.x * ny + c.force.y * nx,
                      c.branch.x * nx + c.branch.y * ny, -c.branch.x * ny + c.branch.y * nx};
}

PlaneAnisotropy from_amplitude(Complex amplitude) {
  return {std::abs(amplitude), fold_half_turn(0.5 * std::arg(amplitude))};
}
}  // namespace

Eigen::Matrix3d contact_normal_fabric(std::span<const ContactSample> contacts) {
  return direction_fabric(contacts, &ContactSample::normal);
}

Eigen::Matrix3d branch_fabric(std::span<const ContactSample> contacts) {
  return direction_fabric(contacts, &ContactSample::branch);
}

ContactAnisotropies contact_anisotropies(std::span<const ContactSample> contacts) {
  // Sums of e^{2i theta} weighted by 1, f_n, f_t, l_n, l_t, and of the weights f_n and l_n.
  Complex harmonic = 0, normal_force = 0, tangential_force = 0, normal_branch = 0, tangential_branch = 0;
  double count = 0, normal_force_sum = 0, normal_branch_sum = 0;
  for (const ContactSample& sample : contacts) {
    const std::optional<PlaneContact> c = in_flow_plane(sample);
    if (!c) continue;
    const Complex e = std::polar(1.0, 2.0 * c->angle);
    harmonic += e;
    normal_force += c->normal_force * e;
    tangential_force += c->tangential_force * e;
    normal_branch += c->normal_branch * e;
    tangential_branch += c->tangential_branch * e;
    count += 1;
    normal_force_sum += c->normal_force;
    normal_branch_sum += c->normal_branch;
  }
  if (count == 0) return {};
  const Complex i{0.0, 1.0};
  const Complex a_c = 2.0 * harmonic / count;
  return {from_amplitude(a_c), from_amplitude(2.0 * normal_force / normal_force_sum - a_c),
          from_amplitude(2.0 * i * tangential_force / normal_force_sum),
          from_amplitude(2.0 * normal_branch / normal_branch_sum - a_c),
          from_amplitude(2.0 * i * tangential_branch / normal_branch_sum)};
}

PolarDistributions polar_distributions(std::span<const ContactSample> contacts, std::size_t bins) {
  constexpr double pi = std::numbers::pi;
  const double width = pi / double(bins);
  PolarDistributions d;
  d.angle.resize(bins);
  for (std::size_t k = 0; k < bins; ++k) d.angle[k] = (double(k) + 0.5) * width;
  for (auto* v : {&d.contact_density, &d.mean_normal_force, &d.mean_tangential_force, &d.mean_normal_branch,
                  &d.mean_tangential_branch})
    v->assign(bins, 0.0);
  double count = 0;
  for (const ContactSample& sample : contacts) {
    const std::optional<PlaneContact> c = in_flow_plane(sample);
    if (!c) continue;
    // A normal and its opposite are one direction: fold theta into [0, pi).
    const double theta = c->angle - pi * std::floor(c->angle / pi);
    const std::size_t k = std::min(std::size_t(theta / width), bins - 1);
    d.contact_density[k] += 1;
    d.mean_normal_force[k] += c->normal_force;
    d.mean_tangential_force[k] += c->tangential_force;
    d.mean_normal_branch[k] += c->normal_branch;
    d.mean_tangential_branch[k] += c->tangential_branch;
    count += 1;
  }
  for (std::size_t k = 0; k < bins; ++k) {
    const double in_bin = d.contact_density[k];
    if (in_bin > 0)
      for (auto* v : {&d.mean_normal_force, &d.mean_tangential_force, &d.mean_normal_branch, &d.mean_tangential_branch})
        (*v)[k] /= in_bin;
    if (count > 0) d.contact_density[k] = in_bin / (count * width);
  }
  return d;
}

}  // namespace bagnold::homogenization
