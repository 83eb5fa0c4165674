// Meshes of surfaces made by `Extrude … { …; Layers{…}; [Recombine;] }`: layers of
// quadrangles (or triangles) swept from the source curve's mesh, and top surfaces that
// copy their source's mesh (see surface_parts.h).
#include <fmt/format.h>

#include "common/source_loc.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {

size_t meshExtrudedSurface(SurfaceMeshContext&, const geo::Surface& s) {
  throw ScriptError(
      fmt::format("2D meshing of extruded (layered) surfaces is not implemented yet (surface {})", s.tag));
}

}  // namespace geovm::mesh
