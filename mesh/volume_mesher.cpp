// The 3D meshing driver (see volume_mesher.h): volumes in tag order, as Gmsh meshes its
// extruded regions first, each by the mesher of its kind.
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

namespace geovm::mesh {

void meshVolumes(const geo::Model& model, Mesh& mesh, const VolumeMeshSettings& settings,
                 Log& log) {
  const auto start = std::chrono::steady_clock::now();
  Tag nextNode = mesh.maxNodeTag() + 1, nextElement = mesh.maxElementTag() + 1;
  const auto normals = boundaryLayerNormalsIfAny(model, mesh);
  bool warnedAlgorithm = false;
  size_t index = 0;
  for (const auto& [tag, v] : model.volumes()) {
    const std::string progress = progressPrefix(index++, model.volumes().size());
    if (v.extrude && v.extrude->layers.enabled && v.extrude->mode == geo::ExtrusionInfo::Extruded) {
      const size_t n = meshExtrudedVolume(model, mesh, v, nextNode, nextElement, normals.get());
      log.infof("{}Meshing volume {} (extruded): {} elements", progress, tag, n);
      continue;
    }
    const geo::VolumeAttributes& a = model.attributes().volume(tag);
    if (a.transfinite) {
      const size_t n = meshTransfiniteVolume(model, mesh, v, nextNode, nextElement);
      log.infof("{}Meshing volume {} (Transfinite): {} elements", progress, tag, n);
      continue;
    }
    const int algorithm = a.meshAlgorithm > 0 ? a.meshAlgorithm : settings.algorithm;
    if (algorithm != 1 && algorithm != 10 && !warnedAlgorithm) {
      log.warningf("3D mesh algorithm {} is not implemented yet: using Delaunay (1) instead",
                   algorithm);
      warnedAlgorithm = true;
    }
    const size_t n = meshUnstructuredVolume(volumeBoundary(model, v), mesh, settings, nextNode,
                                            nextElement, log);
    log.infof("{}Meshing volume {} (Delaunay): {} elements", progress, tag, n);
  }
  if (size_t n = subdivideExtrudedVolumes(model, mesh, normals.get(), nextElement, log))
    log.infof("Subdivided extruded volumes: {} tetrahedra", n);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  log.info(meshReport(mesh, 3, seconds));
}

void meshKernelVolumes(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                       const VolumeMeshSettings& settings, Log& log) {
  const auto start = std::chrono::steady_clock::now();
  Tag nextNode = mesh.maxNodeTag() + 1, nextElement = mesh.maxElementTag() + 1;
  const std::vector<int> volumes = k.entityTags(3);
  bool warnedAlgorithm = false;
  for (size_t i = 0; i < volumes.size(); ++i) {
    const int tag = volumes[i];
    const geo::VolumeAttributes& a = attrs.volume(tag);
    const int algorithm = a.meshAlgorithm > 0 ? a.meshAlgorithm : settings.algorithm;
    if (algorithm != 1 && algorithm != 10 && !warnedAlgorithm) {
      log.warningf("3D mesh algorithm {} is not implemented yet: using Delaunay (1) instead",
                   algorithm);
      warnedAlgorithm = true;
    }
    if (a.transfinite)
      throw ScriptError(fmt::format("Transfinite Volume {} of the {} kernel is not implemented yet",
                                    tag, k.kernelName()));
    VolumeBoundary vb;
    vb.volume = tag;
    for (const std::vector<int>& shell : k.volumeShells(tag))
      vb.surfaces.insert(vb.surfaces.end(), shell.begin(), shell.end());
    vb.embedded = k.internalEntities(3, tag);
    for (const geo::DimTag& e : attrs.embeddedIn(3, tag))
      if (std::find(vb.embedded.begin(), vb.embedded.end(), e) == vb.embedded.end())
        vb.embedded.push_back(e);
    vb.pointSize = [&k](int p) { return k.hasEntity(0, p) ? k.pointSize(p) : 0.; };
    const size_t n = meshUnstructuredVolume(vb, mesh, settings, nextNode, nextElement, log);
    log.infof("{}Meshing volume {} (Delaunay): {} elements", progressPrefix(i, volumes.size()), tag,
              n);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  log.info(meshReport(mesh, 3, seconds));
}

}  // namespace geovm::mesh
