// The VTU/PVD output of a flow; see flow_output.h.
#include "bagnold/continuum/flow_output.h"

#include <deal.II/base/mpi.h>
#include <deal.II/lac/vector.h>
#include <deal.II/numerics/data_out.h>

#include "bagnold/continuum/vtu_output.h"

namespace bagnold::continuum {

using namespace dealii;

template <int dim>
std::vector<std::string> write_flow_files(const NonlinearStokesSolver<dim>& solver, const RheologyFields& fields,
                                          const std::string& directory, const std::string& name) {
  DataOut<dim> data_out;
  data_out.attach_dof_handler(solver.dof_handler());
  std::vector<std::string> names(dim, "velocity");
  names.emplace_back("pressure");
  std::vector<DataComponentInterpretation::DataComponentInterpretation> interpretation(
      dim, DataComponentInterpretation::component_is_part_of_vector);
  interpretation.push_back(DataComponentInterpretation::component_is_scalar);
  data_out.add_data_vector(solver.solution(), names, DataOut<dim>::type_dof_data, interpretation);
  data_out.add_data_vector(fields.strain_rate, "strain_rate", DataOut<dim>::type_cell_data);
  data_out.add_data_vector(fields.inertial_number, "inertial_number", DataOut<dim>::type_cell_data);
  data_out.add_data_vector(fields.friction, "mu", DataOut<dim>::type_cell_data);
  data_out.add_data_vector(fields.viscosity, "viscosity", DataOut<dim>::type_cell_data);
  data_out.add_data_vector(fields.numerical_viscosity, "numerical_viscosity", DataOut<dim>::type_cell_data);
  data_out.add_data_vector(fields.outside_validity, "outside_validity", DataOut<dim>::type_cell_data);
  data_out.add_data_vector(fields.ill_posed, "ill_posed", DataOut<dim>::type_cell_data);
  // The owning process of each cell; every process writes its own cells (vtu_output.h), so the output is
  // the same under mpirun as on one process. A serial Triangulation has MPI_COMM_SELF: rank 0.
  const MPI_Comm communicator = solver.dof_handler().get_triangulation().get_communicator();
  Vector<float> subdomain(solver.dof_handler().get_triangulation().n_active_cells());
  subdomain = static_cast<float>(Utilities::MPI::this_mpi_process(communicator));
  data_out.add_data_vector(subdomain, "subdomain", DataOut<dim>::type_cell_data);
  data_out.build_patches(2);
  return write_vtu_files(data_out, directory, name, communicator);
}

template std::vector<std::string> write_flow_files(const NonlinearStokesSolver<2>&, const RheologyFields&,
                                                   const std::string&, const std::string&);
template std::vector<std::string> write_flow_files(const NonlinearStokesSolver<3>&, const RheologyFields&,
                                                   const std::string&, const std::string&);

}  // namespace bagnold::continuum
