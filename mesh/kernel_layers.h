// Layered extrusions (`Extrude {..} {..; Layers{..}; Recombine;}`) of another kernel's
// entities (the OpenCASCADE one, whose Kernel::extrusion gives the records): its curves
// and surfaces are meshed by meshKernelCurves / meshKernelSurfaces first, then those made
// by a layered extrusion are meshed again here, structured as Gmsh extrudes them (the
// lateral curves by layers, the tops as copies of their sources, the lateral surfaces by
// mesh/structured/extrude_surface.cpp); the volumes by meshKernelVolumes. The common
// drivers (meshCurves, meshSurfaces) do the same for the built-in kernel: once the other
// kernel's meshers are folded into them, this file goes.
#pragma once
#include "common/log.h"
#include "geometry/entity_tables.h"
#include "geometry/kernel.h"
#include "mesh/mesh_data.h"
#include "mesh/surface_mesher.h"

namespace geovm::mesh {

// Whether some curve, surface or volume of k was made by a layered extrusion.
bool hasLayeredExtrusions(const geo::Kernel& k);

// Re-meshes the curves of k made by a layered extrusion (after meshKernelCurves): a
// lateral curve gets one node per layer boundary, its source point moved by the
// extrusion; a top curve the nodes of its source's mesh moved by the whole extrusion.
void meshKernelLayeredCurves(const geo::Kernel& k, Mesh& mesh);

// Re-meshes the surfaces of k made by a layered extrusion (after meshKernelSurfaces), in
// passes: a top surface waits for its source.
void meshKernelLayeredSurfaces(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                               const SurfaceMeshSettings& settings, Log& log);

}  // namespace geovm::mesh
