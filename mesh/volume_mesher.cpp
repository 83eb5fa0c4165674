// The 3D meshing driver (see volume_mesher.h): volumes in tag order, read through
// geo::Kernel, each by the mesher of its kind (layered extrusion, transfinite, Delaunay).
#include "mesh/volume_mesher.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "common/source_loc.h"
#include "mesh/boundary_layer/boundary_layer_extrude.h"
#include "mesh/structured/transfinite_volume.h"
#include "mesh/structured/volume_extrude.h"
#include "mesh/surface_parts.h"
#include "mesh/tet/tet_mesher.h"
#include "mesh/tet/tetgen_child.h"

namespace geovm::mesh {
namespace {

// Warns once per run (`warned`) that a volume's algorithm other than Delaunay (1) or
// HXT (10) is meshed with Delaunay.
void warnAlgorithm(const geo::VolumeAttributes& a, const VolumeMeshSettings& settings, bool& warned,
                   Log& log) {
  const int algorithm = a.meshAlgorithm > 0 ? a.meshAlgorithm : settings.algorithm;
  if (algorithm == 1 || algorithm == 10 || warned) return;
  log.warningf("3D mesh algorithm {} is not implemented yet: using Delaunay (1) instead",
               algorithm);
  warned = true;
}

}  // namespace

void meshVolumes(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                 const VolumeMeshSettings& givenSettings, Log& log) {
  // One TetGen helper process for all the volumes (started at the first).
  TetgenRunner tetgen;
  VolumeMeshSettings settings = givenSettings;
  if (!settings.tetgen) settings.tetgen = &tetgen;
  const auto start = std::chrono::steady_clock::now();
  Tag nextNode = mesh.maxNodeTag() + 1, nextElement = mesh.maxElementTag() + 1;
  const auto normals = boundaryLayerNormalsIfAny(k, mesh, settings.views, settings.backgroundSize);
  bool warnedAlgorithm = false;
  const std::vector<int> volumes = k.entityTags(3);
  for (size_t i = 0; i < volumes.size(); ++i) {
    const int tag = volumes[i];
    const std::string progress = progressPrefix(i, volumes.size());
    const geo::ExtrusionInfo* x = k.extrusion(3, tag);
    if (x && x->layers.enabled && x->mode == geo::ExtrusionInfo::Extruded) {
      const size_t n = meshExtrudedVolume(k, mesh, tag, nextNode, nextElement, normals.get());
      log.infof("{}Meshing volume {} (extruded): {} elements", progress, tag, n);
      continue;
    }
    const geo::VolumeAttributes& a = attrs.volume(tag);
    if (a.transfinite) {
      for (const std::vector<int>& shell : k.volumeShells(tag))
        for (int f : shell)
          if (!k.hasEntity(2, std::abs(f)))
            throw ScriptError(fmt::format(
                "Volume {}: the transfinite algorithm on surfaces of a merged mesh (surface {}) "
                "is not implemented yet",
                tag, std::abs(f)));
      const size_t n = meshTransfiniteVolume(k, attrs, mesh, tag, nextNode, nextElement);
      log.infof("{}Meshing volume {} (Transfinite): {} elements", progress, tag, n);
      continue;
    }
    warnAlgorithm(a, settings, warnedAlgorithm, log);
    const size_t n = meshUnstructuredVolume(volumeBoundary(k, attrs, tag), mesh, settings, nextNode,
                                            nextElement, log);
    log.infof("{}Meshing volume {} (Delaunay): {} elements", progress, tag, n);
  }
  if (size_t n = subdivideExtrudedVolumes(k, mesh, normals.get(), nextElement, log))
    log.infof("Subdivided extruded volumes: {} tetrahedra", n);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  log.info(meshReport(mesh, 3, seconds, settings.threads));
}

}  // namespace geovm::mesh
