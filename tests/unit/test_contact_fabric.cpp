// Fabric tensors and plane anisotropies: an isotropic lattice, and synthetic contact sets drawn
// from the harmonic polar distributions the anisotropies are defined by.
#include "bagnold/homogenization/contact_fabric.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

#include "../support/cubic_lattice.h"

namespace bagnold::homogenization {
namespace {

constexpr double pi = std::numbers::pi;

TEST(ContactFabric, CubicLatticeIsIsotropic) {
  const test::CubicLattice lattice = test::cubic_lattice(3, 1.0, 1.0, 1.0);
  const Eigen::Matrix3d third = Eigen::Matrix3d::Identity() / 3.0;
  EXPECT_LT((contact_normal_fabric(lattice.contacts) - third).norm(), 1e-15);
  EXPECT_LT((branch_fabric(lattice.contacts) - third).norm(), 1e-15);
  // In the x-y plane the z contacts are left out and the x and y contacts balance.
  const ContactAnisotropies a = contact_anisotropies(lattice.contacts);
  EXPECT_LT(a.contact.magnitude, 1e-15);
  EXPECT_LT(a.normal_force.magnitude, 1e-15);
  EXPECT_LT(a.tangential_force.magnitude, 1e-15);
}

TEST(ContactFabric, NoContactsGiveZeros) {
  // A dilute snapshot without contacts: zeros rather than 0/0.
  const std::vector<ContactSample> none;
  EXPECT_EQ(contact_normal_fabric(none).norm(), 0.0);
  EXPECT_EQ(contact_anisotropies(none).normal_force.magnitude, 0.0);
  EXPECT_EQ(polar_distributions(none, 4).contact_density, std::vector<double>(4, 0.0));
}

// In-plane contacts with normal angle drawn from P(theta) = (1 + a_c cos 2(theta - theta_c))/(2 pi)
// and forces and branches following the harmonic forms of contact_fabric.h exactly.
struct Harmonics {
  double a_c = 0, theta_c = 0, a_n = 0, theta_n = 0, a_t = 0, theta_t = 0, a_ln = 0, theta_ln = 0;
};

std::vector<ContactSample> harmonic_contacts(std::size_t n, const Harmonics& h, std::uint64_t seed) {
  const double mean_force = 2.0, mean_branch = 1.5;
  std::mt19937_64 generator(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<ContactSample> contacts;
  while (contacts.size() < n) {
    const double theta = 2 * pi * uniform(generator);
    if (uniform(generator) * (1 + h.a_c) > 1 + h.a_c * std::cos(2 * (theta - h.theta_c))) continue;  // rejection
    const Vec3 normal{std::cos(theta), std::sin(theta), 0.0}, tangent{-std::sin(theta), std::cos(theta), 0.0};
    const double f_n = mean_force * (1 + h.a_n * std::cos(2 * (theta - h.theta_n)));
    const double f_t = -mean_force * h.a_t * std::sin(2 * (theta - h.theta_t));
    const double l_n = mean_branch * (1 + h.a_ln * std::cos(2 * (theta - h.theta_ln)));
    ContactSample c;
    c.normal = normal;
    c.force = f_n * normal + f_t * tangent;
    c.branch = l_n * normal;
    contacts.push_back(c);
  }
  return contacts;
}

// Each anisotropy is twice a sample mean of a bounded harmonic over N contacts: its components have a
// standard error of about sqrt(2 / N) = 0.0022 for N = 4e5 (a_c = 0.4 over 20 seeds: measured
// spread 0.0018); 0.012 in magnitude and 0.012 / (2 a) in angle are 5 to 6 of them.
constexpr std::size_t n_contacts = 400000;
constexpr double amplitude_tolerance = 0.012;

TEST(ContactAnisotropies, RecoverTheContactAnisotropyAndDirection) {
  const Harmonics h{.a_c = 0.4, .theta_c = 0.6};
  const ContactAnisotropies a = contact_anisotropies(harmonic_contacts(n_contacts, h, 3));
  EXPECT_NEAR(a.contact.magnitude, h.a_c, amplitude_tolerance);
  EXPECT_NEAR(a.contact.direction, h.theta_c, amplitude_tolerance / (2 * h.a_c));
  // Uniform forces and branches: the weighted harmonic equals the unweighted one exactly.
  EXPECT_NEAR(a.normal_force.magnitude, 0.0, 1e-12);
  EXPECT_NEAR(a.normal_branch.magnitude, 0.0, 1e-12);
  EXPECT_NEAR(a.tangential_force.magnitude, 0.0, 1e-15);
}

TEST(ContactAnisotropies, RecoverForceAndBranchAnisotropiesOfIsotropicContacts) {
  const Harmonics h{.a_n = 0.3, .theta_n = -0.5, .a_t = 0.2, .theta_t = 1.0, .a_ln = 0.1, .theta_ln = 0.2};
  const ContactAnisotropies a = contact_anisotropies(harmonic_contacts(n_contacts, h, 4));
  EXPECT_NEAR(a.contact.magnitude, 0.0, amplitude_tolerance);
  EXPECT_NEAR(a.normal_force.magnitude, h.a_n, amplitude_tolerance);
  EXPECT_NEAR(a.normal_force.direction, h.theta_n, amplitude_tolerance / (2 * h.a_n));
  EXPECT_NEAR(a.tangential_force.magnitude, h.a_t, amplitude_tolerance);
  EXPECT_NEAR(a.tangential_force.direction, h.theta_t, amplitude_tolerance / (2 * h.a_t));
  EXPECT_NEAR(a.normal_branch.magnitude, h.a_ln, amplitude_tolerance);
  EXPECT_NEAR(a.normal_branch.direction, h.theta_ln, amplitude_tolerance / (2 * h.a_ln));
  EXPECT_NEAR(a.tangential_branch.magnitude, 0.0, 1e-15);  // branches along the normals
}

TEST(ContactAnisotropies, NormalForceAnisotropyOfAnisotropicContactsHasTheStatedBias) {
  // With both a_c and a_n the estimator returns the closed form of contact_fabric.h: measured
  // 0.4643 at -0.2187 rad against 0.4636 at -0.2186 (a_n itself, 0.5, lies 3 tolerances away).
  const Harmonics h{.a_c = 0.4, .theta_c = 0.3, .a_n = 0.5, .theta_n = -0.2};
  const ContactAnisotropies a = contact_anisotropies(harmonic_contacts(n_contacts, h, 5));
  const std::complex<double> c = std::polar(h.a_c, 2 * h.theta_c), n = std::polar(h.a_n, 2 * h.theta_n);
  const std::complex<double> expected = (c + n) / (1 + 0.5 * h.a_c * h.a_n * std::cos(2 * (h.theta_c - h.theta_n))) - c;
  EXPECT_NEAR(a.normal_force.magnitude, std::abs(expected), amplitude_tolerance);
  EXPECT_NEAR(a.normal_force.direction, 0.5 * std::arg(expected), amplitude_tolerance / (2 * std::abs(expected)));
}

TEST(PolarDistributions, BinsFollowTheHarmonicForms) {
  const Harmonics h{.a_c = 0.4, .theta_c = 0.6, .a_n = 0.3, .theta_n = -0.5};
  const std::size_t bins = 18;
  const PolarDistributions d = polar_distributions(harmonic_contacts(n_contacts, h, 6), bins);
  const double width = pi / bins;
  for (std::size_t k = 0; k < bins; ++k) {
    // Bin probability: the integral of 2 P over the bin (theta folded into [0, pi)).
    const double a = k * width, b = a + width;
    const double p = (width + 0.5 * h.a_c * (std::sin(2 * (b - h.theta_c)) - std::sin(2 * (a - h.theta_c)))) / pi;
    EXPECT_NEAR(d.contact_density[k] * width, p, 5 * std::sqrt(p * (1 - p) / n_contacts));
    // Noise-free forces: the bin mean lies between the harmonic's extremes over the bin, within
    // its slope 2 f a_n times the half width of the bin.
    const double centre_value = 2.0 * (1 + h.a_n * std::cos(2 * (d.angle[k] - h.theta_n)));
    EXPECT_NEAR(d.mean_normal_force[k], centre_value, 2.0 * 2 * h.a_n * 0.5 * width);
    EXPECT_NEAR(d.mean_tangential_force[k], 0.0, 1e-15);
  }
}

TEST(ContactHarmonics, SnapshotsPoolTheirContacts) {
  // Two snapshots' sums together are the sums of all their contacts: the pooled anisotropies and
  // polar distributions are those of the union, to round-off.
  Harmonics h;
  h.a_c = 0.3, h.theta_c = 0.4, h.a_n = 0.2, h.theta_n = 0.5, h.a_t = 0.1, h.theta_t = 0.6;
  const std::vector<ContactSample> first = harmonic_contacts(300, h, 3), second = harmonic_contacts(500, h, 4);
  std::vector<ContactSample> all = first;
  all.insert(all.end(), second.begin(), second.end());
  ContactHarmonics pooled = contact_harmonics(first);
  pooled += contact_harmonics(second);
  const ContactAnisotropies a = contact_anisotropies(pooled), b = contact_anisotropies(all);
  EXPECT_NEAR(a.contact.magnitude, b.contact.magnitude, 1e-14);
  EXPECT_NEAR(a.normal_force.magnitude, b.normal_force.magnitude, 1e-14);
  EXPECT_NEAR(a.tangential_force.direction, b.tangential_force.direction, 1e-13);
  PolarSums sums = polar_sums(first, 12);
  sums += polar_sums(second, 12);
  const PolarDistributions p = polar_distributions(sums), q = polar_distributions(all, 12);
  for (std::size_t k = 0; k < 12; ++k) {
    EXPECT_NEAR(p.contact_density[k], q.contact_density[k], 1e-14);
    EXPECT_NEAR(p.mean_normal_force[k], q.mean_normal_force[k], 1e-13);
  }
}

TEST(ContactHarmonics, ContactsWithoutForceGiveNoForceAnisotropy) {
  // A contact whose dashpot just let go carries no force: zero force anisotropies rather than 0/0.
  ContactSample c;
  c.normal = {1, 0, 0};
  c.branch = {1, 0, 0};
  const ContactAnisotropies a = contact_anisotropies(std::vector<ContactSample>{c});
  EXPECT_EQ(a.normal_force.magnitude, 0.0);
  EXPECT_EQ(a.tangential_force.magnitude, 0.0);
  EXPECT_NEAR(a.contact.magnitude, 2.0, 1e-15);  // a single direction: the largest a_c
}

}  // namespace
}  // namespace bagnold::homogenization
