// Unstructured tetrahedral meshing of one volume of the built-in kernel (Mesh.Algorithm3D
// Delaunay): TetGen as a library builds the boundary-conforming initial mesh and our
// Delaunay refinement kernel (mesh/delaunay3d) the interior (tet_mesher.cpp), from a piecewise
// linear complex made of the volume's boundary and embedded meshes (tet_plc.cpp): the surface
// meshes are kept unchanged (no Steiner point on them), cavities of inner shells are found
// topologically, quadrangles of the boundary get pyramids as Gmsh does, and interior
// nodes follow the mesh size (sizes from the boundary mesh, the background field, the
// min/max/factor options).
#pragma once
#include <functional>
#include <vector>

#include "common/log.h"
#include "geometry/entity_tables.h"
#include "geometry/kernel.h"
#include "mesh/mesh_data.h"
#include "mesh/volume_mesher.h"

namespace geovm::mesh {

// The complex TetGen meshes for one volume: points (the boundary nodes first, tag > 0,
// then the apexes of the pyramids added over quadrangles, tag 0), triangles (3 local
// indices each) with a flag telling shell faces (that bound the volume) from embedded
// ones, embedded segments (2 each), quadrangles of the shells (4 each) and the size
// wanted at each point.
struct VolumePLC {
  int volume = 0;
  std::vector<Tag> tags;
  std::vector<double> xyz;
  std::vector<double> size;
  std::vector<int> triangles;
  std::vector<char> shellTriangle;  // one per triangle: 1 on a shell, 0 embedded
  std::vector<int> segments;
  std::vector<int> quads;
  size_t numPoints() const { return tags.size(); }
  size_t numTriangles() const { return shellTriangle.size(); }
};

// What bounds one volume of any kernel and what is embedded in it: the signed surfaces
// of its shells, the embedded entities and the prescribed size of a point (0: none).
struct VolumeBoundary {
  int volume = 0;
  std::vector<int> surfaces;
  std::vector<geo::DimTag> embedded;
  std::function<double(int point)> pointSize;
};

// The complex of a volume: its shells' meshes and the meshes of the surfaces, curves and
// points embedded in it, with the sizes at the points (boundary edge lengths when
// Mesh.MeshSizeExtendFromBoundary, the field, clamped and scaled as the options say).
// Throws ScriptError when a bounding surface has no mesh.
VolumePLC volumePLC(const Mesh& mesh, const VolumeBoundary& vb, const VolumeMeshSettings& settings);
// The boundary of volume `volume` of any kernel, read through geo::Kernel: its shells'
// surfaces, the kernel's internal entities and those `attrs` embeds in it, and the
// kernel's point sizes (0 for a point it does not have).
VolumeBoundary volumeBoundary(const geo::Kernel& k, const geo::MeshAttributes& attrs, int volume);

// The size at a point of volume `volume` from the given boundary size (<= 0: none), the
// background field and the options (the manual's order: smallest source, clamped, times
// the factor; boundary sizes already carry the factor).
double volumeSize(const VolumeMeshSettings& settings, int volume, const double* p,
                  double boundarySize);

// The points of a triangulated complex (3 point indices per triangle, 2 per segment) that
// lie inside curved surfaces: every edge at the point is a fold between exactly two
// triangles more than 1e-4 rad apart, and no segment ends there. Points on plane faces,
// on creases between plane faces or on curves are not: TetGen's input may move the
// others off their surface (tet_mesher.cpp, runTetgen) without making flat tetrahedra.
std::vector<char> curvedSurfacePoints(const std::vector<double>& xyz,
                                      const std::vector<int>& triangles,
                                      const std::vector<int>& segments);

// What optimizeTets did, and the gamma of the result.
struct OptimizeStats {
  size_t flips = 0, relocations = 0;
  double worst = 0, mean = 0;
};

// Improves the tetrahedra `tets` (4 point indices each, positively oriented) whose gamma
// is below `threshold` by flips and by moving the points from `numFixed` on; the faces
// `constrainedFaces` (3 indices each) and edges `constrainedEdges` (2 each) stay.
OptimizeStats optimizeTets(std::vector<double>& xyz, std::vector<int>& tets, size_t numFixed,
                           const std::vector<int>& constrainedFaces,
                           const std::vector<int>& constrainedEdges, double threshold);

// Meshes a volume into tetrahedra (and pyramids over boundary quadrangles); returns the
// number of elements made. The node/element tag counters advance. Throws ScriptError
// when TetGen fails on the volume's boundary.
size_t meshUnstructuredVolume(const VolumeBoundary& vb, Mesh& mesh,
                              const VolumeMeshSettings& settings, Tag& nextNode, Tag& nextElement,
                              Log& log);

}  // namespace geovm::mesh
