#include "bagnold/homogenization/coarse_grained_average.h"

#include <algorithm>
#include <stdexcept>

#include "bagnold/homogenization/time_series_statistics.h"

namespace bagnold::homogenization {

CoarseGrainedAverage average_coarse_grained(std::span<const CoarseGrainedSample> window,
                                            const CoarseGrainingGrid& grid) {
  if (window.empty()) throw std::invalid_argument("average_coarse_grained: empty window");
  const std::size_t nodes = window.front().density.size(), n = window.size();
  for (const CoarseGrainedSample& s : window)
    if (s.density.size() != nodes) throw std::invalid_argument("average_coarse_grained: samples of different grids");
  const bool about_mean_flow = window.front().about_mean_flow;

  CoarseGrainedAverage a;
  a.samples = n;
  CoarseGrainedFields& m = a.mean;
  CoarseGrainedFields& e = a.standard_error;
  for (CoarseGrainedFields* f : {&m, &e}) {
    for (std::size_t k = 0; k < nodes; ++k) f->position.push_back(grid.node_position(k));
    f->density.assign(nodes, 0.0);
    f->momentum_density.assign(nodes, Eigen::Vector3d::Zero());
    f->velocity.assign(nodes, Eigen::Vector3d::Zero());
    f->kinetic_stress.assign(nodes, Eigen::Matrix3d::Zero());
    f->contact_stress.assign(nodes, Eigen::Matrix3d::Zero());
  }
  a.stress_standard_error.assign(nodes, Eigen::Matrix3d::Zero());
  std::vector<double> series(n);
  // Blocking error of the series x(t) for t in the window.
  const auto error = [&](auto&& x) {
    for (std::size_t t = 0; t < n; ++t) series[t] = x(window[t]);
    return block_average(series);
  };
  double densest = -1.0;
  for (std::size_t k = 0; k < nodes; ++k) {
    Eigen::Matrix3d flux = Eigen::Matrix3d::Zero();
    for (const CoarseGrainedSample& s : window) {
      m.density[k] += s.density[k] / double(n);
      m.momentum_density[k] += s.momentum_density[k] / double(n);
      flux += s.momentum_flux[k] / double(n);
      m.contact_stress[k] += s.contact_stress[k] / double(n);
    }
    const double rho = m.density[k];
    const Eigen::Vector3d V = rho > 0.0 ? Eigen::Vector3d(m.momentum_density[k] / rho) : Eigen::Vector3d::Zero();
    m.velocity[k] = V;
    m.kinetic_stress[k] = about_mean_flow ? flux : Eigen::Matrix3d(flux - rho * V * V.transpose());
    const BlockAverage density = error([&](const CoarseGrainedSample& s) { return s.density[k]; });
    e.density[k] = density.standard_error;
    if (rho > densest) {
      densest = rho;
      a.effective_samples = double(n) / (2.0 * density.correlation_time_samples);
    }
    for (int i = 0; i < 3; ++i) {
      e.momentum_density[k](i) = error([&](const CoarseGrainedSample& s) { return s.momentum_density[k](i); }).standard_error;
      if (rho > 0.0)
        e.velocity[k](i) =
            error([&](const CoarseGrainedSample& s) { return s.momentum_density[k](i) - V(i) * s.density[k]; })
                .standard_error / rho;
      for (int j = 0; j < 3; ++j) {
        e.contact_stress[k](i, j) =
            error([&](const CoarseGrainedSample& s) { return s.contact_stress[k](i, j); }).standard_error;
        const auto kinetic = [&](const CoarseGrainedSample& s) {
          const Eigen::Vector3d& p = s.momentum_density[k];
          double x = s.momentum_flux[k](i, j);
          if (!about_mean_flow) x += -p(i) * V(j) - V(i) * p(j) + s.density[k] * V(i) * V(j);
          return x;
        };
        e.kinetic_stress[k](i, j) = error(kinetic).standard_error;
        a.stress_standard_error[k](i, j) =
            error([&](const CoarseGrainedSample& s) { return kinetic(s) + s.contact_stress[k](i, j); }).standard_error;
      }
    }
  }
  return a;
}

}  // namespace bagnold::homogenization
