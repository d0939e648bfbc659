#pragma once
// `bagnold advise`: the dimensionless groups that decide which physics a shear-cell scene needs,
// and what the scene can drop or must keep, with the reason. A scene should model no more than
// those numbers call for (e.g. stiffer grains than the rigid limit only cost time steps).
#include <string>
#include <vector>

#include "shear_cell.h"

namespace bagnold::app {

struct DimensionlessGroup {
  std::string name;     // e.g. "inertial number I"
  double value;
  std::string meaning;  // the regime the value places the scene in
};

struct SceneAdvice {
  std::vector<DimensionlessGroup> groups;
  std::vector<std::string> advice;  // one sentence each: keep / drop / change, and why
};

SceneAdvice advise_shear_cell(const ShearCellSettings& settings);

}  // namespace bagnold::app
