#pragma once
// Particles/Shape, Aspect ratio, Spheres per particle and Blockiness: declared once, for the shear
// cell and the DEM scenes (the same names in both), and their checked translation.
#include "bagnold/cli/parameter_handler.h"
#include "particle_shape.h"

namespace bagnold::app {

// Declares the four entries in the current subsection (Particles).
void declare_particle_shape_parameters(cli::ParameterHandler& prm);

// Throws cli::ParameterError naming the parameter, its value and what it must be; `diameter` is
// Particles/Equivalent diameter, which a glued rod's sphere count is checked at.
ParticleShapeSettings parse_particle_shape_parameters(const cli::ParameterHandler& prm, double diameter);

}  // namespace bagnold::app
