// Spherocylinder and cylinder rods of aspect ratio 6 packed to nu = 0.55 (issue 3: the review's
// densest elongated case; from the isotropic start, 300 cylinders of this aspect ratio were stuck
// at 0.53 after 11 minutes, 2026-12-22) from the nematic start (rigid_packing.h), which places and compresses aligned rods and
// disorders them by random spins at the final fraction. Checked independently of the packer: the
// solid fraction from the box, and the largest overlap over every pair of periodic images by the
// shape's exact narrow phase, within the request's tolerance of 2e-3 of the rod diameter. The
// order parameter S (1 for the aligned start, ~N^(-1/2) for isotropic axes) must have fallen below
// 0.7 (without the spins it stays near 1). About 6-16 s of CPU for the spherocylinders and 41 s for the
// cylinders, whose relaxation skips the tracking's global re-check of deep overlaps (rigid_packing.cpp;
// with it, they took more than 15 minutes), hence the validation label.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <ctime>
#include <string>

#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/dem/rigid/body_shape.h"
#include "bagnold/dem/rigid/rigid_packing.h"
#include "bagnold/dem/shapes/cylinder_cylinder.h"

namespace bagnold::dem {
namespace {

// Largest eigenvalue of Q = <3/2 a a - 1/2 I> over the bodies' axes a.
double order_parameter(const RigidBodyStore& s) {
  Eigen::Matrix3d q = Eigen::Matrix3d::Zero();
  for (const Quaternion& o : s.orientation) {
    const Vec3 a = body_axis(o);
    const Eigen::Vector3d u(a.x, a.y, a.z);
    q += 1.5 * u * u.transpose() - 0.5 * Eigen::Matrix3d::Identity();
  }
  q /= double(s.size());
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(q).eigenvalues().maxCoeff();
}

// Largest overlap of any pair (periodic images), by the shape's exact narrow phase, over the
// smallest body dimension.
template <class Shape, class Overlap>
double largest_overlap_ratio(const Shape& shape, const RigidPacking& p, Overlap&& overlap) {
  const LeesEdwardsBox box(p.box_lengths, 0.0);
  const RigidBodyStore& s = p.bodies;
  const double reach = 2.0 * shape.bounding_radius();
  double worst = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    for (std::size_t j = i + 1; j < s.size(); ++j) {
      const Vec3 x_i = s.bodies.position[i], d = box.minimum_image(x_i, s.bodies.position[j]).dx;
      if (norm2(d) >= reach * reach) continue;
      worst = std::max(worst, overlap(shape.posed(x_i, s.orientation[i]), shape.posed(x_i - d, s.orientation[j])));
    }
  return worst / shape.smallest_dimension();
}

template <class Shape, class Overlap>
void expect_nematic_start_reaches(const Shape& shape, double nu, Overlap&& overlap) {
  RigidPackingRequest q;
  q.number = 300;
  q.solid_fraction = nu;
  q.start = RigidPackingStart::nematic;
  const std::clock_t start = std::clock();
  const RigidPacking p = generate_rigid_packing(shape, q);
  const double cpu_seconds = double(std::clock() - start) / CLOCKS_PER_SEC;
  const double volume = p.box_lengths.x * p.box_lengths.y * p.box_lengths.z;
  EXPECT_NEAR(double(q.number) * shape.volume() / volume, nu, 1e-12);
  const double worst = largest_overlap_ratio(shape, p, overlap);
  EXPECT_LE(worst, q.overlap_tolerance);
  const double S = order_parameter(p.bodies);
  EXPECT_LT(S, 0.7);
  testing::Test::RecordProperty("cpu_seconds", std::to_string(cpu_seconds));
  testing::Test::RecordProperty("largest_overlap_ratio", std::to_string(worst));
  testing::Test::RecordProperty("order_parameter", std::to_string(S));
  std::printf("%s AR 6 at nu %.2f: %.1f CPU s, largest overlap %.3g of the diameter, S = %.3f\n", Shape::name, nu,
              cpu_seconds, worst, S);
}

TEST(RigidPackingLongRods, SpherocylindersOfAspectRatio6ReachTheReviewsDensestFraction) {
  expect_nematic_start_reaches(SpherocylinderBody::from_equivalent_diameter(1e-3, 6.0), 0.55,
                               [](const shapes::Spherocylinder& i, const shapes::Spherocylinder& j) {
                                 return shapes::spherocylinder_spherocylinder_contact(i, j).overlap;
                               });
}

TEST(RigidPackingLongRods, CylindersOfAspectRatio6ReachTheReviewsDensestFraction) {
  expect_nematic_start_reaches(CylinderBody::from_equivalent_diameter(1e-3, 6.0), 0.55,
                               [](const shapes::Cylinder& i, const shapes::Cylinder& j) {
                                 return shapes::cylinder_cylinder_contact(i, j).overlap;  // the global search
                               });
}

}  // namespace
}  // namespace bagnold::dem
