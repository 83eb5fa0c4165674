// Meshes of Gmsh's "topological" boundary layers: `Extrude { Curve|Surface{...};
// Layers{...}; [Recombine;] [Using Index[i];] [ScaleLastLayer;] }` with no translation
// or rotation. The geometry module makes the entities in place (flag boundaryLayer);
// here, as Gmsh when meshing 2D:
// - the sources (the curves or surfaces whose mesh the top entities copy) are meshed
//   first; each element gives its unit normal (lines: tangent x z; triangles and
//   quadrangles: the normal of their first three nodes; reversed for a reversed
//   source) to each of its nodes, and each node's normal is the normalised mean, one
//   field per `Using Index` (0 or 1), shared by all sources with that index;
// - `Using View[-3]` snaps the normals' components to -1, 0 or 1 (Gmsh's "box");
// - ScaleLastLayer: the last layer's height at a node is scaled by the mean, over the
//   source elements around it, of their mean edge length (1 for elements of sources
//   without ScaleLastLayer), for every extrusion of that index;
// - the boundary-layer points move to their source point's extruded position, the
//   boundary-layer curves are meshed by extrusion along the normals (lateral curves:
//   one node per layer boundary; top curves: the source's nodes moved to the top);
// - the other surfaces are meshed as usual, then the boundary-layer surfaces by
//   extrusion (extrude_surface.cpp) and, in 3D, the volumes (volume_extrude.cpp), both
//   through LayerPlacement (extrude_common.h) built on these normals.
// A source node's layers are found by its position in the normal field, so that the
// normals of all entities built on it agree.
#pragma once
#include <functional>
#include <memory>
#include <set>
#include <vector>

#include "common/log.h"
#include "geometry/kernel.h"
#include "mesh/fields/field.h"
#include "mesh/mesh_data.h"
#include "mesh/structured/extrude_common.h"

namespace geovm::mesh {

// The smoothed normals (and last-layer scales) at the source nodes, per layer index.
class BoundaryLayerNormals {
 public:
  explicit BoundaryLayerNormals(double tolerance);
  static constexpr int kIndices = 2;  // Using Index[0] and Index[1], as Gmsh
  // Adds a contribution at x: running means of the normals and of the scales.
  void add(int index, const geo::Vec3& x, const geo::Vec3& n);
  void addScale(int index, const geo::Vec3& x, double s);
  void normalize();
  // Multiplies each normal by the first of the functions that gives a value at its
  // point (`Using View[i]` with a scalar view: the normals scaled by the view).
  void scaleBy(const std::vector<std::function<bool(const geo::Vec3&, double&)>>& f);
  // `Using View[-3]`: every normal component becomes -1, 0 or 1 (beyond +-0.1), as Gmsh
  // does to build "boxes" (all the normals of both indices).
  void snapToAxes();
  // The unit normal at x (zero where no source element touches x).
  geo::Vec3 normal(int index, const geo::Vec3& x) const;
  // The last layer's scale at x (1 where none was recorded).
  double scale(int index, const geo::Vec3& x) const;
  // Whether an extrusion of this index asked for ScaleLastLayer.
  bool scaled(int index) const { return valid(index) && fields_[index].scaleLast; }
  void setScaled(int index) { fields_[check(index)].scaleLast = true; }

 private:
  struct Field {
    explicit Field(double tol) : pos(tol) {}
    PointLocator pos;  // position -> 1 + index in the arrays
    std::vector<geo::Vec3> x, n;
    std::vector<int> count;
    std::vector<double> s;
    std::vector<int> scaleCount;
    bool scaleLast = false;
  };
  static bool valid(int index) { return index >= 0 && index < kIndices; }
  static int check(int index);
  size_t slot(Field& f, const geo::Vec3& x);
  std::vector<Field> fields_;
};

// Whether the model has boundary-layer extrusions (entities flagged boundaryLayer).
bool hasBoundaryLayers(const geo::Kernel& k);

// The surfaces to mesh before the boundary-layer curves: the source surfaces of the
// boundary layers and the surfaces their meshes copy (empty for 2D boundary layers).
std::set<int> boundaryLayerSourceSurfaces(const geo::Kernel& k);

// The background field's value at a point (empty: no background field).
using BackgroundSize = std::function<double(double x, double y, double z)>;

// Computes the normal field from the meshes of the sources: the source surfaces when
// there are any (3D boundary layers), else the source curves. `Using View[i]` (i >= 0,
// one of `views`), as Gmsh: a view with vectors gives the directions at the nodes (not
// normalized), a scalar view scales the unit normals by its value there; View[-3] snaps
// the unit normals to the axes and View[-5] scales them by the background field's value
// (`field`; unscaled when there is none). Throws ScriptError for other negative views, a
// missing view, and a layer index other than 0 or 1.
BoundaryLayerNormals boundaryLayerNormals(const geo::Kernel& k, const Mesh& mesh,
                                          const ViewSamplers& views = {},
                                          const BackgroundSize& field = {});
// The same when the model has boundary layers, else null (the 3D step: volumes).
std::unique_ptr<BoundaryLayerNormals> boundaryLayerNormalsIfAny(const geo::Kernel& k,
                                                                const Mesh& mesh,
                                                                const ViewSamplers& views = {},
                                                                const BackgroundSize& field = {});

// Meshes again the given curves on their moved end points (SurfaceMeshSettings::
// remeshCurves); node and element counters advance.
using CurveRemesher =
    std::function<void(const std::vector<int>& curves, Tag& nextNode, Tag& nextElement)>;

// Moves the boundary-layer points' nodes to their extruded position, remeshes the other
// curves through them with `remesh` (as Gmsh remeshes its non-source curves on the moved
// points; without it, such a curve is an error) and meshes every boundary-layer curve by
// extrusion along the normals (node and element counters advance).
void meshBoundaryLayerCurves(const geo::Kernel& k, Mesh& mesh, const BoundaryLayerNormals& normals,
                             const CurveRemesher& remesh, Tag& nextNode, Tag& nextElement,
                             Log& log);

// The boundary-layer points of kernel k and the positions their mesh moved them to (the
// pipeline moves the kernel's points there after meshing, as Gmsh does).
std::vector<std::pair<int, geo::Vec3>> movedBoundaryLayerPoints(const geo::Kernel& k,
                                                                const Mesh& mesh);

// Meshes the surfaces of `tags` not meshed yet, extruding boundary layers along
// `normals` (the 2D driver's passes, surface_mesher.cpp).
using SurfaceSetMesher =
    std::function<void(const std::set<int>& tags, const BoundaryLayerNormals* normals)>;

// The 2D step of a model with boundary layers, in Gmsh's order: the source surfaces,
// the normal field, the boundary-layer points and curves, the other surfaces, then the
// boundary-layer surfaces.
void meshSurfacesWithBoundaryLayers(const geo::Kernel& k, Mesh& mesh,
                                    const SurfaceSetMesher& meshSet, const CurveRemesher& remesh,
                                    Tag& nextNode, Tag& nextElement, Log& log,
                                    const ViewSamplers& views = {},
                                    const BackgroundSize& field = {});

}  // namespace geovm::mesh
