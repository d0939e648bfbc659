/**
 * @file
 * @brief The VTU and PVD files of a converged flow, shared by the scenes: velocity and pressure as degree-2
 *        patches, and the rheology fields (strain rate, I, mu, the viscosity the solver uses and its numerical
 *        part, the validity and ill-posedness flags) as cell data, and the owning process (`subdomain`).
 */
#pragma once

#include <string>
#include <vector>

#include "bagnold/continuum/nonlinear_stokes.h"

namespace bagnold::continuum {

/// Writes the flow through write_vtu_files (vtu_output.h) over the mesh's communicator: DIRECTORY/NAME.vtu (one
/// process) or per-process pieces indexed by NAME.pvtu, and NAME.pvd, each through a temporary file and a
/// rename so that a reader never sees half a file. Collective; returns the paths on every process.
template <int dim>
std::vector<std::string> write_flow_files(const NonlinearStokesSolver<dim>& solver, const RheologyFields& fields,
                                          const std::string& directory, const std::string& name);

}  // namespace bagnold::continuum
