#include "bagnold/homogenization/microstructure_summary.h"

#include <algorithm>
#include <stdexcept>

#include "bagnold/homogenization/projected_area.h"
#include "bagnold/homogenization/time_series_statistics.h"

namespace bagnold::homogenization {

MicrostructureSnapshot measure_microstructure(std::span<const ParticleSample> particles,
                                              std::span<const ContactSample> contacts,
                                              std::size_t rattler_threshold) {
  return {orientation_order(particles), effective_projected_area(particles),
          coordination(particles.size(), contacts, rattler_threshold), contact_normal_fabric(contacts),
          branch_fabric(contacts), contact_anisotropies(contacts)};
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

template <class TensorOf>
SteadyTensor steady_tensor(std::span<const MicrostructureSnapshot> window, TensorOf tensor_of) {
  SteadyTensor t;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const SteadyMean m = steady_mean(window, [&](const MicrostructureSnapshot& s) { return tensor_of(s)(a, b); });
      t.mean(a, b) = m.mean;
      t.standard_error(a, b) = m.standard_error;
    }
  return t;
}
}  // namespace

MicrostructureSummary summarize_microstructure(std::span<const MicrostructureSnapshot> series) {
  if (series.empty()) throw std::invalid_argument("summarize_microstructure: no snapshots");
  MicrostructureSummary m;
  const SteadyStateDetection order =
      detect_steady_state(values_of(series, [](const auto& s) { return s.order.order_parameter; }));
  const SteadyStateDetection contacts =
      detect_steady_state(values_of(series, [](const auto& s) { return s.coordination.mean_contacts; }));
  m.first_steady_snapshot = std::max(order.first_steady_sample, contacts.first_steady_sample);
  m.snapshots = series.size();
  m.steady = order.steady && contacts.steady;
  const std::span<const MicrostructureSnapshot> window = series.subspan(m.first_steady_snapshot);

  m.order_parameter = steady_mean(window, [](const auto& s) { return s.order.order_parameter; });
  m.director_angle = steady_mean(window, [](const auto& s) { return s.order.director_angle; });
  m.effective_projected_area = steady_mean(window, [](const auto& s) { return s.effective_projected_area; });
  m.coordination_number = steady_mean(window, [](const auto& s) { return s.coordination.mean_contacts; });
  m.rattler_fraction = steady_mean(window, [](const auto& s) { return s.coordination.rattler_fraction; });
  m.network_coordination_number =
      steady_mean(window, [](const auto& s) { return s.coordination.network_mean_contacts; });
  const SteadyTensor order_tensor = steady_tensor(window, [](const auto& s) { return s.order.order_tensor; });
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(order_tensor.mean);
  m.director = eigen.eigenvectors().col(2);
  m.contact_fabric = steady_tensor(window, [](const auto& s) { return s.contact_fabric; });
  m.branch_fabric = steady_tensor(window, [](const auto& s) { return s.branch_fabric; });
  for (std::size_t k = 0; k < anisotropy_kinds.size(); ++k) {
    const auto kind = anisotropy_kinds[k];
    m.anisotropies[k] = {steady_mean(window, [kind](const auto& s) { return (s.anisotropies.*kind).magnitude; }),
                         steady_mean(window, [kind](const auto& s) { return (s.anisotropies.*kind).direction; })};
  }
  return m;
}

}  // namespace bagnold::homogenization
