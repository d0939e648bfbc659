#include "bagnold/homogenization/microstructure_summary.h"

#include <algorithm>
#include <complex>
#include <limits>
#include <stdexcept>

#include "bagnold/homogenization/flow_plane_angle.h"
#include "bagnold/homogenization/projected_area.h"
#include "bagnold/homogenization/time_series_statistics.h"

namespace bagnold::homogenization {

MicrostructureSnapshot measure_microstructure(std::span<const ParticleSample> particles,
                                              std::span<const ContactSample> contacts,
                                              std::size_t rattler_threshold) {
  std::vector<ParticleSample> oriented;
  for (const ParticleSample& p : particles)
    if (p.shape != ShapeKind::sphere) oriented.push_back(p);
  MicrostructureSnapshot s;
  s.oriented_particles = oriented.size();
  if (!oriented.empty()) {
    s.order = orientation_order(oriented);
    s.effective_projected_area = effective_projected_area(oriented);
  } else {
    s.effective_projected_area = 1.0;
  }
  s.coordination = coordination(particles.size(), contacts, rattler_threshold);
  for (const ContactSample& c : contacts) s.contacts += c.kind == InteractionKind::contact ? 1.0 : 0.0;
  s.contact_fabric = contact_normal_fabric(contacts);
  s.branch_fabric = branch_fabric(contacts);
  s.harmonics = contact_harmonics(contacts);
  s.anisotropies = contact_anisotropies(s.harmonics);
  return s;
}

namespace {
template <class Observable>
std::vector<double> values_of(std::span<const MicrostructureSnapshot> series, Observable observable) {
  std::vector<double> values;
  for (const MicrostructureSnapshot& s : series) values.push_back(observable(s));
  return values;
}

// Block average of one observable over the window.
template <class Observable>
SteadyMean steady_mean(std::span<const MicrostructureSnapshot> window, Observable observable) {
  const BlockAverage b = block_average(values_of(window, observable));
  return {b.mean, b.standard_error, double(b.samples) / (2.0 * b.correlation_time_samples)};
}

SteadyMean steady_mean_of(const std::vector<double>& values, double mean) {
  const BlockAverage b = block_average(values);
  return {mean, b.standard_error, double(b.samples) / (2.0 * b.correlation_time_samples)};
}

// The contact-weighted mean of a per-snapshot fabric, sum_s N_s F_s / sum_s N_s, with the blocking
// error of the ratio estimator: the linearised series N_s (F_s - F) / <N> fluctuates as F does.
template <class TensorOf>
SteadyTensor pooled_fabric(std::span<const MicrostructureSnapshot> window, TensorOf tensor_of) {
  SteadyTensor t;
  double contacts = 0.0;
  // Deviations from the first snapshot's fabric are summed, so a constant fabric stays exact.
  const Eigen::Matrix3d reference = tensor_of(window.front());
  Eigen::Matrix3d deviation = Eigen::Matrix3d::Zero();
  for (const MicrostructureSnapshot& s : window) {
    deviation += s.contacts * (tensor_of(s) - reference);
    contacts += s.contacts;
  }
  if (contacts == 0.0) return t;
  t.mean = reference + deviation / contacts;
  const double mean_contacts = contacts / double(window.size());
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      t.standard_error(a, b) =
          block_average(values_of(window, [&](const auto& s) {
            return s.contacts * (tensor_of(s)(a, b) - t.mean(a, b)) / mean_contacts;
          })).standard_error;
  return t;
}

// The anisotropies of the pooled ContactHarmonics. Each amplitude Z_k is a ratio of mean sums;
// its fluctuation per snapshot is the directional derivative u_s = dZ_k/dH . (H_s - <H>) (taken
// by a difference quotient: Z is smooth and homogeneous of degree 0 in H), and those of the
// magnitude |Z| and of the direction arg(Z)/2 are Re(u_s conj Z)/|Z| and Im(u_s conj Z)/(2|Z|^2).
std::array<SteadyAnisotropy, 5> pooled_anisotropies(std::span<const MicrostructureSnapshot> window) {
  using Complex = std::complex<double>;
  ContactHarmonics mean;
  for (const MicrostructureSnapshot& s : window) mean += s.harmonics;
  const double n = double(window.size());
  const auto scaled = [](ContactHarmonics h, double t) {
    h.count *= t, h.normal_force *= t, h.normal_branch *= t;
    h.contact_moment *= t, h.normal_force_moment *= t, h.tangential_force_moment *= t;
    h.normal_branch_moment *= t, h.tangential_branch_moment *= t;
    return h;
  };
  mean = scaled(mean, 1.0 / n);
  const std::array<Complex, 5> z = anisotropy_amplitudes(mean);
  constexpr double step = 1e-6;
  std::array<std::vector<double>, 5> magnitude, direction;
  for (const MicrostructureSnapshot& s : window) {
    ContactHarmonics shifted = scaled(mean, 1.0 - step);
    shifted += scaled(s.harmonics, step);  // <H> + step (H_s - <H>)
    const std::array<Complex, 5> zs = anisotropy_amplitudes(shifted);
    for (std::size_t k = 0; k < 5; ++k) {
      const Complex u = (zs[k] - z[k]) / step;
      const double a = std::abs(z[k]);
      magnitude[k].push_back(a > 0.0 ? std::real(u * std::conj(z[k])) / a : std::abs(u));
      direction[k].push_back(a > 0.0 ? std::imag(u * std::conj(z[k])) / (2.0 * a * a) : 0.0);
    }
  }
  std::array<SteadyAnisotropy, 5> result;
  for (std::size_t k = 0; k < 5; ++k) {
    const PlaneAnisotropy p{std::abs(z[k]), fold_half_turn(0.5 * std::arg(z[k]))};
    result[k] = {steady_mean_of(magnitude[k], p.magnitude), steady_mean_of(direction[k], p.direction)};
  }
  return result;
}
}  // namespace

SteadyStateDetection detect_microstructure_steady_state(std::span<const MicrostructureSnapshot> series) {
  const SteadyStateDetection order =
      detect_steady_state(values_of(series, [](const auto& s) { return s.order.order_parameter; }));
  const SteadyStateDetection contacts =
      detect_steady_state(values_of(series, [](const auto& s) { return s.coordination.mean_contacts; }));
  return {std::max(order.first_steady_sample, contacts.first_steady_sample), order.steady && contacts.steady};
}

MicrostructureSummary summarize_microstructure(std::span<const MicrostructureSnapshot> series,
                                               const SteadyStateDetection& steady_state) {
  if (steady_state.first_steady_sample >= series.size())
    throw std::invalid_argument("summarize_microstructure: no snapshots in the window");
  MicrostructureSummary m;
  m.first_steady_snapshot = steady_state.first_steady_sample;
  m.snapshots = series.size();
  m.steady = steady_state.steady;
  const std::span<const MicrostructureSnapshot> window = series.subspan(m.first_steady_snapshot);

  m.order_parameter = steady_mean(window, [](const auto& s) { return s.order.order_parameter; });
  m.director_angle = steady_mean(window, [](const auto& s) { return s.order.director_angle; });
  m.effective_projected_area = steady_mean(window, [](const auto& s) { return s.effective_projected_area; });
  m.coordination_number = steady_mean(window, [](const auto& s) { return s.coordination.mean_contacts; });
  m.rattler_fraction = steady_mean(window, [](const auto& s) { return s.coordination.rattler_fraction; });
  m.network_coordination_number =
      steady_mean(window, [](const auto& s) { return s.coordination.network_mean_contacts; });
  if (window.front().oriented_particles > 0) {
    Eigen::Matrix3d order_tensor = Eigen::Matrix3d::Zero();
    for (const MicrostructureSnapshot& s : window) order_tensor += s.order.order_tensor / double(window.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(order_tensor);
    m.director = eigen.eigenvectors().col(2);
  } else {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    m.order_parameter = m.director_angle = {nan, nan, nan};
    m.director = Eigen::Vector3d::Constant(nan);
  }
  m.contact_fabric = pooled_fabric(window, [](const auto& s) { return s.contact_fabric; });
  m.branch_fabric = pooled_fabric(window, [](const auto& s) { return s.branch_fabric; });
  m.anisotropies = pooled_anisotropies(window);
  return m;
}

}  // namespace bagnold::homogenization
