// Test helper: the tags of a DimTag list, for comparing with the lists gmsh prints.
#pragma once
#include <vector>

#include "geometry/types.h"

inline std::vector<int> tagsOf(const std::vector<geovm::geo::DimTag>& v) {
  std::vector<int> out;
  for (const geovm::geo::DimTag& d : v) out.push_back(d.tag);
  return out;
}
