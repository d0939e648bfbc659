#pragma once
// `bagnold advise` for particle shape: whether rotation matters, how much faster than the
// translational contact the stiffest contact mode of the shape is (the time step of thin disks and
// long rods), and which shape model a scene needs (glued spheres converge to spherocylinders).
#include "scene_advice.h"

namespace bagnold::app {

// Effective masses of a body's stiffest contact modes, over its mass m: a force F at the point r
// (from the centre of mass) along the unit vector f accelerates that point by
// F [1/m + (r x f)^T I^-1 (r x f)], the inverse of the mode's effective mass. The largest lever arms
// of the shape give the lightest (fastest) mode.
struct ContactModeMasses {
  double normal_lever = 0.0;  // largest |r x n| of a normal force, over the equivalent diameter
  double normal = 1.0;        // lightest effective mass of a normal contact, over m
  double tangential = 1.0;    // lightest effective mass of a tangential (friction) force, over m
};

ContactModeMasses contact_mode_masses(const ShearCellSettings& settings);

// Appends the shape's groups and advice (called by advise_shear_cell).
void add_shape_advice(const ShearCellSettings& settings, SceneAdvice& advice);

}  // namespace bagnold::app
