#pragma once
// Random packings of rigid non-spherical bodies of one shape at a prescribed solid fraction,
// isotropic in orientation (or disordered from an aligned start, RigidPackingStart below),
// reproducible from a seed.
//
// Random sequential addition places bodies at uniformly random positions and orientations (uniform
// on the rotation group, Shoemake's method), each accepted only if the exact intersection test of
// the shape (Shape::intersect) finds no overlap with any body placed so far, up to nu = 0.25 (below
// the RSA jamming fraction of rods and disks up to aspect ratio 6 or 1/4). Denser packings are
// reached by compression as for spheres (packing.h): centres and box are scaled down in steps of at
// most 0.02 in nu and the overlaps this creates are relaxed by quenched dynamics of frictionless
// soft bodies (velocities and angular momenta zeroed every few contact times). Cylinders reached 0.6
// at aspect ratio 2 (300 bodies, about 3 minutes on a loaded 2-core machine, measured before their
// relaxation skipped the deep-overlap re-check, rigid_packing.cpp, which can only have made it
// faster); the other aspect ratios are listed in studies/performance/README.md.
#include <cstdint>
#include <functional>

#include "bagnold/dem/rigid/rigid_bodies.h"

namespace bagnold::dem {

// How the packing starts: isotropic orientations (above), or nematic: random sequential addition
// with every axis along e_z (aligned rods are placed and compressed as easily as short ones), and
// at the final solid fraction 200 rounds of random spins, each turning a free body by 0.5 rad over
// 40 steps of the soft-body dynamics, with the overlaps relaxed below 2% of the smallest dimension
// every 20 rounds, then below the tolerance. The spins disorder the axes as far as the density lets
// them: at aspect ratio 6 and nu = 0.55 (300 bodies) spherocylinders end with an order parameter
// S = 0.47-0.51 in 6-16 CPU s and cylinders with S = 0.66 in 41 CPU s
// (tests/validation/test_rigid_packing_long_rods.cpp; from the isotropic start, 300 cylinders of
// that aspect ratio were stuck at nu = 0.53 after 11 minutes).
enum class RigidPackingStart { isotropic, nematic };

// Where a packing is, reported after every 20 relaxation steps (long rods near jamming take minutes).
struct RigidPackingProgress {
  double solid_fraction = 0;  // of the box now
  double target = 0;          // requested
  double overlap = 0;         // largest overlap / smallest body dimension, as last measured
  double tolerance = 0;       // what the relaxation under way brings the overlap below
  int spin_round = 0;     // nematic start: spin rounds done of spin_rounds (0 of 0 before the spins)
  int spin_rounds = 0;
};

struct RigidPackingRequest {
  std::size_t number = 1000;
  double density = 2500;         // kg/m^3
  double solid_fraction = 0.3;   // in (0, max_rigid_packing_fraction]
  Vec3 box_aspect{1, 1, 1};
  std::uint64_t seed = 1;
  int threads = 1;
  double overlap_tolerance = 2e-3;  // largest overlap left, in units of the body's smallest dimension
  RigidPackingStart start = RigidPackingStart::isotropic;
  // Each body the shape scaled by s uniform in 1 +- size_spread (RigidBodyStore::scale), in [0, 0.5);
  // 0: one size (an unsized store).
  double size_spread = 0.0;
  std::function<void(const RigidPackingProgress&)> progress;  // optional
};

inline constexpr double max_rigid_packing_fraction = 0.6;

struct RigidPacking {
  RigidBodyStore bodies;
  Vec3 box_lengths;
  double max_overlap_ratio;  // largest remaining overlap / smallest body dimension
};

// Shape: SpherocylinderBody, CylinderBody or GluedSphereRodBody (body_shape.h). Throws std::invalid_argument for a
// request outside the supported range and std::runtime_error when insertion or relaxation fails.
template <class Shape>
RigidPacking generate_rigid_packing(const Shape& shape, const RigidPackingRequest& request);

}  // namespace bagnold::dem
