// Deprecated option names Gmsh 4.8 still accepts (Gmsh renamed "CharacteristicLength"
// options to "MeshSize" and "...Points" to "...Nodes"), mapped to the current names.
// Options::find falls back to this table (see options.h).
#include <string_view>

#include "stdlib/options.h"

namespace geovm::stdlib {

std::string_view currentOptionName(std::string_view name) {
  static constexpr std::pair<std::string_view, std::string_view> kAliases[] = {
      {"Mesh.CharacteristicLengthFactor", "Mesh.MeshSizeFactor"},
      {"Mesh.CharacteristicLengthMin", "Mesh.MeshSizeMin"},
      {"Mesh.CharacteristicLengthMax", "Mesh.MeshSizeMax"},
      {"Mesh.CharacteristicLengthFromPoints", "Mesh.MeshSizeFromPoints"},
      {"Mesh.CharacteristicLengthFromCurvature", "Mesh.MeshSizeFromCurvature"},
      {"Mesh.CharacteristicLengthExtendFromBoundary", "Mesh.MeshSizeExtendFromBoundary"},
      {"Mesh.CharacteristicLengthFromParametricPoints", "Mesh.MeshSizeFromParametricPoints"},
      {"Mesh.MinimumCirclePoints", "Mesh.MinimumCircleNodes"},
      {"Mesh.MinimumCurvePoints", "Mesh.MinimumCurveNodes"},
  };
  for (const auto& [old, now] : kAliases)
    if (name == old) return now;
  return {};
}

}  // namespace geovm::stdlib
