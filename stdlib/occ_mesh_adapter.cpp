// What stops meshing a model with OpenCASCADE entities before it starts: both kernels'
// entities at once. Otherwise the OpenCASCADE kernel's entities join the mesh through
// geo::Kernel in the pipeline itself (mesh::syncKernelEntities, then the kernel curve,
// surface and volume meshers of mesh/), as the built-in model's do.
#include <fmt/format.h>

#include "stdlib/model_binding.h"

namespace geovm::stdlib {

void checkOccMeshable(const Session& s) {
  if (s.occ.empty()) return;
  if (!s.model.curves().empty() || !s.model.points().empty())
    throw ScriptError("meshing a model with entities of both kernels is not implemented yet");
}

}  // namespace geovm::stdlib
