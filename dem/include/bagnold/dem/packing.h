#pragma once
// Random sphere packings at a prescribed solid fraction, reproducible from a seed.
//
// Random sequential addition places non-overlapping spheres up to nu = 0.30 (well below its jamming
// limit of about 0.38, so insertion stays fast). Denser packings are then reached by compression:
// the box and all positions are scaled down in steps of at most 0.02 in nu, and after each step the
// overlaps this creates are relaxed by damped dynamics of frictionless soft spheres. Monodisperse
// frictionless spheres jam near nu = 0.64, which bounds what this can reach; 0.62 is the supported
// maximum (the relaxation slows down as jamming approaches).
#include <cstdint>

#include "bagnold/dem/lees_edwards_box.h"
#include "bagnold/dem/particles.h"

namespace bagnold::dem {

struct PackingRequest {
  std::size_t number = 1000;      // spheres
  double diameter = 1e-3;         // mean diameter, m
  double size_spread = 0.0;       // diameters uniform in d (1 +- spread), spread in [0, 0.5)
  double density = 2500;          // kg/m^3
  double solid_fraction = 0.3;    // in (0, 0.62]
  Vec3 box_aspect{1, 1, 1};       // L_x : L_y : L_z
  std::uint64_t seed = 1;
  int threads = 1;
  double overlap_tolerance = 2e-3;  // largest overlap left after relaxation, in diameters
};

inline constexpr double max_packing_fraction = 0.62;

struct Packing {
  ParticleStore particles;
  Vec3 box_lengths;
  double max_overlap_ratio;  // largest remaining overlap / diameter
};

// Throws std::invalid_argument for a request outside the supported range and std::runtime_error
// when the relaxation does not reach the overlap tolerance.
Packing generate_packing(const PackingRequest& request);

}  // namespace bagnold::dem
