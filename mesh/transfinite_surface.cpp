// Transfinite (structured) meshing of surfaces: `Transfinite Surface {…} = {corners}
// Left|Right|Alternate…` (see surface_parts.h).
#include <fmt/format.h>

#include "common/source_loc.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {

size_t meshTransfiniteSurface(SurfaceMeshContext&, const geo::Surface& s) {
  throw ScriptError(
      fmt::format("2D meshing of transfinite surfaces is not implemented yet (surface {})", s.tag));
}

}  // namespace geovm::mesh
