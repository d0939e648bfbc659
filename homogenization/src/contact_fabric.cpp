#include "bagnold/homogenization/contact_fabric.h"

#include <algorithm>
#include <array>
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

ContactHarmonics& ContactHarmonics::operator+=(const ContactHarmonics& o) {
  count += o.count;
  normal_force += o.normal_force;
  normal_branch += o.normal_branch;
  contact_moment += o.contact_moment;
  normal_force_moment += o.normal_force_moment;
  tangential_force_moment += o.tangential_force_moment;
  normal_branch_moment += o.normal_branch_moment;
  tangential_branch_moment += o.tangential_branch_moment;
  return *this;
}

ContactHarmonics contact_harmonics(std::span<const ContactSample> contacts) {
  ContactHarmonics h;
  for (const ContactSample& sample : contacts) {
    const std::optional<PlaneContact> c = in_flow_plane(sample);
    if (!c) continue;
    const Complex e = std::polar(1.0, 2.0 * c->angle);
    h.contact_moment += e;
    h.normal_force_moment += c->normal_force * e;
    h.tangential_force_moment += c->tangential_force * e;
    h.normal_branch_moment += c->normal_branch * e;
    h.tangential_branch_moment += c->tangential_branch * e;
    h.count += 1;
    h.normal_force += c->normal_force;
    h.normal_branch += c->normal_branch;
  }
  return h;
}

std::array<Complex, 5> anisotropy_amplitudes(const ContactHarmonics& h) {
  if (h.count == 0) return {};
  const Complex i{0.0, 1.0};
  const Complex a_c = 2.0 * h.contact_moment / h.count;
  // Contacts that carry no force (a dashpot that just let go) say nothing about force anisotropy.
  const auto per = [](Complex moment, double weight) { return weight == 0.0 ? Complex{} : moment / weight; };
  const Complex a_n = h.normal_force == 0.0 ? Complex{} : 2.0 * per(h.normal_force_moment, h.normal_force) - a_c;
  const Complex a_ln = h.normal_branch == 0.0 ? Complex{} : 2.0 * per(h.normal_branch_moment, h.normal_branch) - a_c;
  return {a_c, a_n, 2.0 * i * per(h.tangential_force_moment, h.normal_force), a_ln,
          2.0 * i * per(h.tangential_branch_moment, h.normal_branch)};
}

ContactAnisotropies contact_anisotropies(const ContactHarmonics& h) {
  const std::array<Complex, 5> a = anisotropy_amplitudes(h);
  return {from_amplitude(a[0]), from_amplitude(a[1]), from_amplitude(a[2]), from_amplitude(a[3]), from_amplitude(a[4])};
}

ContactAnisotropies contact_anisotropies(std::span<const ContactSample> contacts) {
  return contact_anisotropies(contact_harmonics(contacts));
}

PolarSums& PolarSums::operator+=(const PolarSums& o) {
  const auto add = [](std::vector<double>& a, const std::vector<double>& b) {
    for (std::size_t k = 0; k < a.size(); ++k) a[k] += b[k];
  };
  add(contacts, o.contacts);
  add(normal_force, o.normal_force);
  add(tangential_force, o.tangential_force);
  add(normal_branch, o.normal_branch);
  add(tangential_branch, o.tangential_branch);
  return *this;
}

PolarSums polar_sums(std::span<const ContactSample> contacts, std::size_t bins) {
  constexpr double pi = std::numbers::pi;
  const double width = pi / double(bins);
  PolarSums s;
  for (auto* v : {&s.contacts, &s.normal_force, &s.tangential_force, &s.normal_branch, &s.tangential_branch})
    v->assign(bins, 0.0);
  for (const ContactSample& sample : contacts) {
    const std::optional<PlaneContact> c = in_flow_plane(sample);
    if (!c) continue;
    // A normal and its opposite are one direction: fold theta into [0, pi).
    const double theta = c->angle - pi * std::floor(c->angle / pi);
    const std::size_t k = std::min(std::size_t(theta / width), bins - 1);
    s.contacts[k] += 1;
    s.normal_force[k] += c->normal_force;
    s.tangential_force[k] += c->tangential_force;
    s.normal_branch[k] += c->normal_branch;
    s.tangential_branch[k] += c->tangential_branch;
  }
  return s;
}

PolarDistributions polar_distributions(const PolarSums& s) {
  const std::size_t bins = s.contacts.size();
  const double width = std::numbers::pi / double(bins);
  double count = 0;
  for (const double n : s.contacts) count += n;
  PolarDistributions d;
  for (std::size_t k = 0; k < bins; ++k) {
    const double n = s.contacts[k];
    const auto mean = [n](double sum) { return n > 0 ? sum / n : 0.0; };
    d.angle.push_back((double(k) + 0.5) * width);
    d.contact_density.push_back(count > 0 ? n / (count * width) : 0.0);
    d.mean_normal_force.push_back(mean(s.normal_force[k]));
    d.mean_tangential_force.push_back(mean(s.tangential_force[k]));
    d.mean_normal_branch.push_back(mean(s.normal_branch[k]));
    d.mean_tangential_branch.push_back(mean(s.tangential_branch[k]));
  }
  return d;
}

PolarDistributions polar_distributions(std::span<const ContactSample> contacts, std::size_t bins) {
  return polar_distributions(polar_sums(contacts, bins));
}

}  // namespace bagnold::homogenization
