// Recombination of a surface's triangles into quadrangles (`Recombine Surface`,
// Mesh.RecombineAll, Mesh.RecombinationAlgorithm; see surface_parts.h).
#include <fmt/format.h>

#include "common/source_loc.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {

void recombineSurface(SurfaceMeshContext&, const geo::Surface& s) {
  throw ScriptError(
      fmt::format("2D meshing of recombined (quadrangle) surfaces is not implemented yet (surface {})", s.tag));
}

}  // namespace geovm::mesh
