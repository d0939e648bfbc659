// Time averages of coarse-grained samples node by node: the means, the mass-weighted velocity,
// the kinetic stress about the window's local velocity, and blocking errors of the (linearised)
// series.
#include "bagnold/homogenization/coarse_grained_average.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "bagnold/homogenization/time_series_statistics.h"

namespace bagnold::homogenization {
namespace {

// 400 samples of two nodes: density 1 + 0.1 u, momentum (2 + u', 0, 0) rho-independent noise, a
// kinetic flux and a contact stress that fluctuate; node 1 holds twice node 0's values.
std::vector<CoarseGrainedSample> samples(bool about_mean_flow) {
  std::mt19937_64 generator(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<CoarseGrainedSample> out(400);
  for (CoarseGrainedSample& s : out) {
    const double rho = 1.0 + 0.1 * normal(generator), p = 2.0 + normal(generator), c = 5.0 + normal(generator);
    for (double scale : {1.0, 2.0}) {
      s.density.push_back(scale * rho);
      s.momentum_density.push_back({scale * p, 0.0, 0.0});
      s.momentum_flux.push_back(scale * p * p / rho * Eigen::Matrix3d::Identity());
      s.contact_stress.push_back(scale * c * Eigen::Matrix3d::Ones());
    }
    s.about_mean_flow = about_mean_flow;
  }
  return out;
}

TEST(CoarseGrainedAverage, MeansAndBlockingErrorsNodeByNode) {
  const std::vector<CoarseGrainedSample> window = samples(false);
  const CoarseGrainingGrid grid{.axes = {{.axis = 1, .lower = 0, .upper = 2, .points = 2}}, .extent = 1};
  const CoarseGrainedAverage a = average_coarse_grained(window, grid);
  EXPECT_EQ(a.samples, 400u);
  std::vector<double> rho, p, linearised, flux, contact;
  double mean_rho = 0.0, mean_p = 0.0, mean_flux = 0.0;
  for (const CoarseGrainedSample& s : window) {
    mean_rho += s.density[0] / 400.0;
    mean_p += s.momentum_density[0].x() / 400.0;
    mean_flux += s.momentum_flux[0](0, 0) / 400.0;
  }
  const double V = mean_p / mean_rho;
  for (const CoarseGrainedSample& s : window) {
    rho.push_back(s.density[0]);
    p.push_back(s.momentum_density[0].x());
    linearised.push_back(s.momentum_density[0].x() - V * s.density[0]);
    flux.push_back(s.momentum_flux[0](0, 0) - 2.0 * s.momentum_density[0].x() * V + s.density[0] * V * V);
    contact.push_back(s.contact_stress[0](1, 2));
  }
  for (std::size_t node : {0, 1}) {
    const double scale = node == 0 ? 1.0 : 2.0;
    SCOPED_TRACE(node);
    EXPECT_NEAR(a.mean.density[node], scale * mean_rho, 1e-13);
    EXPECT_NEAR(a.mean.velocity[node].x(), V, 1e-13);  // mass-weighted, the same on both nodes
    EXPECT_NEAR(a.mean.kinetic_stress[node](0, 0), scale * (mean_flux - mean_rho * V * V), 1e-12);
    EXPECT_EQ(a.mean.kinetic_stress[node](0, 1), 0.0);
    EXPECT_NEAR(a.standard_error.density[node], scale * block_average(rho).standard_error, 1e-13);
    EXPECT_NEAR(a.standard_error.momentum_density[node].x(), scale * block_average(p).standard_error, 1e-13);
    EXPECT_NEAR(a.standard_error.velocity[node].x(), block_average(linearised).standard_error / mean_rho, 1e-13);
    EXPECT_NEAR(a.standard_error.kinetic_stress[node](0, 0), scale * block_average(flux).standard_error, 1e-12);
    EXPECT_NEAR(a.standard_error.contact_stress[node](1, 2), scale * block_average(contact).standard_error, 1e-13);
  }
  EXPECT_EQ(a.mean.position[1], Eigen::Vector3d(0, 1.5, 0));
  EXPECT_GT(a.effective_samples, 100.0);  // independent samples: about 400
}

TEST(CoarseGrainedAverage, AboutAMeanFlowTheKineticStressIsTheMeanFlux) {
  const std::vector<CoarseGrainedSample> window = samples(true);
  const CoarseGrainedAverage a = average_coarse_grained(window, {.axes = {{.axis = 1, .points = 2}}});
  double mean_flux = 0.0;
  for (const CoarseGrainedSample& s : window) mean_flux += s.momentum_flux[1](2, 2) / 400.0;
  EXPECT_NEAR(a.mean.kinetic_stress[1](2, 2), mean_flux, 1e-12);
}

TEST(CoarseGrainedAverage, TotalStressErrorCarriesTheCovarianceOfItsParts) {
  // Kinetic and contact stress that fluctuate against each other (sigma^c_xx = 7 - sigma^k_xx):
  // each part has an error, their sum none; and parts that fluctuate together (the yy
  // components, sigma^c_yy = sigma^k_yy) give the sum twice the error of either, not sqrt 2 times.
  std::vector<CoarseGrainedSample> window = samples(true);
  for (CoarseGrainedSample& s : window) {
    s.contact_stress[0](0, 0) = 7.0 - s.momentum_flux[0](0, 0);
    s.contact_stress[0](1, 1) = s.momentum_flux[0](1, 1);
  }
  const CoarseGrainedAverage a = average_coarse_grained(window, {.axes = {{.axis = 1, .points = 2}}});
  const Eigen::Matrix3d& kinetic = a.standard_error.kinetic_stress[0];
  EXPECT_GT(kinetic(0, 0), 0.0);
  EXPECT_NEAR(a.standard_error.contact_stress[0](0, 0), kinetic(0, 0), 1e-13);
  EXPECT_LT(a.stress_standard_error[0](0, 0), 1e-13);
  EXPECT_NEAR(a.stress_standard_error[0](1, 1), 2.0 * kinetic(1, 1), 1e-12);
}

TEST(CoarseGrainedAverage, RejectsAnEmptyWindowAndMixedGrids) {
  EXPECT_THROW(average_coarse_grained({}, {}), std::invalid_argument);
  std::vector<CoarseGrainedSample> window = samples(false);
  window[7].density.pop_back();
  EXPECT_THROW(average_coarse_grained(window, {.axes = {{.axis = 1, .points = 2}}}), std::invalid_argument);
}

}  // namespace
}  // namespace bagnold::homogenization
