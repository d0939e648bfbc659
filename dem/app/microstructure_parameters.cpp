#include "microstructure_parameters.h"

namespace bagnold::app {

using cli::Pattern;

void declare_microstructure_parameters(cli::ParameterHandler& prm) {
  prm.declare_entry("Radial distribution range", "1.5", Pattern::real(1.1, 100),
                    "Outer radius of g(r) (/distributions/radial), in equivalent diameters; capped at half the "
                    "shortest box side. g is measured on every 10th sample, by a cell search whose cost grows like "
                    "the cube of the range.");
  prm.enter_subsection("Coarse graining");
  prm.declare_entry("Grid", "y", Pattern::selection({"none", "x", "y", "z", "x y", "x z", "y z", "x y z"}),
                    "Directions the coarse-grained fields (/fields in results.h5, DIR/fields.xmf for ParaView) vary "
                    "along, averaged over the others: y (the gradient) shows whether the shear is homogeneous; none "
                    "switches them off.");
  prm.declare_entry("Kernel", "gaussian", Pattern::selection({"gaussian", "lucy"}),
                    "Coarse-graining kernel along each grid direction: the Gaussian of standard deviation w cut at "
                    "3w, or Lucy's quartic of standard deviation w (cutoff 3.24 w).");
  prm.declare_entry("Kernel width", "1", Pattern::real(0, 100, true),
                    "Width w of the kernel, in equivalent diameters.");
  prm.declare_entry("Node spacing", "0.5", Pattern::real(0, 10, true),
                    "Distance between grid nodes in kernel widths, rounded to whole cells per box side (nodes hold "
                    "the average of the field over their cell).");
  prm.leave_subsection();
}

MicrostructureSettings parse_microstructure_parameters(const cli::ParameterHandler& prm) {
  MicrostructureSettings m;
  m.radial_range = prm.get_double("Output/Radial distribution range");
  CoarseGrainingSettings& cg = m.coarse_graining;
  const std::string grid = prm.get("Output/Coarse graining/Grid");
  cg.axes.clear();
  for (int axis = 0; axis < 3; ++axis)
    if (grid.find("xyz"[axis]) != std::string::npos) cg.axes.push_back(axis);
  cg.kernel = prm.get("Output/Coarse graining/Kernel") == "lucy" ? homogenization::KernelShape::lucy
                                                                   : homogenization::KernelShape::gaussian;
  cg.kernel_width = prm.get_double("Output/Coarse graining/Kernel width");
  cg.node_spacing = prm.get_double("Output/Coarse graining/Node spacing");
  return m;
}

}  // namespace bagnold::app
