#pragma once
// Writes the homogenization library's results into a run's HDF5 file, each dataset with its unit
// and a one-line definition as attributes:
//   /summary/{order_parameter, director_angle, director, A_eff, coordination_number,
//             rattler_fraction, network_coordination_number, fabric, branch_fabric, anisotropies,
//             anisotropy_directions, averaging_window}, time-averaged with *_stderr beside each mean
//   /distributions/{contacts, orientation, radial, velocity_profile}/...
//   /fields/...  coarse-grained fields, with an XDMF file beside so ParaView opens them.
// The library itself stays free of HDF5; this layer only lays out its structs.
#include <string>

#include "bagnold/homogenization/coarse_graining.h"
#include "bagnold/homogenization/contact_fabric.h"
#include "bagnold/homogenization/microstructure_summary.h"
#include "bagnold/homogenization/orientation_order.h"
#include "bagnold/homogenization/radial_distribution.h"
#include "bagnold/homogenization/velocity_profile.h"
#include "hdf5_file.h"

namespace bagnold::app {

void write_microstructure_summary(Hdf5File& file, const homogenization::MicrostructureSummary& summary);

// /summary/NAME and /summary/NAME_stderr, with the unit, the definition and the effective number
// of independent samples as attributes.
void write_steady_mean(Hdf5File& file, const std::string& name, const homogenization::SteadyMean& mean,
                       const std::string& unit, const std::string& definition);

// /distributions/contacts/{angle, contact_density, mean_normal_force, ...}
void write_contact_distributions(Hdf5File& file, const homogenization::PolarDistributions& distributions);

// /distributions/orientation/{flow_plane_angle, flow_polar_angle}/{angle, density}
void write_orientation_distributions(Hdf5File& file, const homogenization::AngleDensity& flow_plane_angle,
                                     const homogenization::AngleDensity& flow_polar_angle);

// /distributions/radial/{r, g}
void write_radial_distribution(Hdf5File& file, const homogenization::RadialDistribution& distribution);

// /distributions/velocity_profile/{y, mean_velocity_x, particle_count} and the fit as attributes.
void write_velocity_profile(Hdf5File& file, const homogenization::VelocityProfile& profile);

// /fields/{position, density, momentum_density, velocity, kinetic_stress, contact_stress}: one row
// per node, vectors as 3 columns and tensors as 9 (row-major sigma_ij).
void write_coarse_grained_fields(Hdf5File& file, const homogenization::CoarseGrainedFields& fields,
                                 const homogenization::CoarseGrainingGrid& grid);

// An XDMF 3 description of the /fields datasets in `hdf5_file_name` (as the XDMF file will find
// it, usually the bare file name) as a line or plane of nodes, a 3D mesh one node thick along the
// directions averaged over; the grid's node numbering (first axis fastest, axes in increasing
// order) is the mesh's x-fastest order.
void write_coarse_grained_xdmf(const std::string& xdmf_path, const std::string& hdf5_file_name,
                               const homogenization::CoarseGrainingGrid& grid);

}  // namespace bagnold::app
