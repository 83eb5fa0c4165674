// The meshing pipeline (see mesh_model.h).
#include "mesh/mesh_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <memory>

#include "common/stopwatch.h"
#include "mesh/boundary_layer/boundary_layer_extrude.h"
#include "mesh/boundary_layer/boundary_layer_field.h"
#include "mesh/homology/homology.h"
#include "mesh/mesh_ops.h"
#include "mesh/surface_curvature.h"

namespace geovm::mesh {
namespace {

// One meshing run: the kernel and its attributes, the mesh and the settings, and the
// size fields compiled against them at each step.
struct Pipeline {
  geo::Kernel& kernel;
  const geo::MeshAttributes& attrs;
  Mesh& mesh;
  const MeshModelSettings& s;
  Log& log;

  bool hasField(int tag) const { return s.fields && s.fields->count(tag); }

  // Gmsh's model size (the diagonal of the box of every entity): both kernels' entities
  // (the built-in model alone is empty in an OpenCASCADE script, which made it 1).
  double wholeModelSize() const {
    if (!s.otherKernel) return geo::modelSize(kernel);
    geo::BoundingBox box = kernel.modelBox();
    box.add(s.otherKernel->modelBox());
    return geo::modelSize(box);
  }

  // The background field compiled against the kernel and the mesh as they are now
  // (nullptr when there is none; a warning when its tag names no field, as Gmsh ignores
  // it then). `warn`: false when compiled a second time in one run (for 2D, after 1D).
  std::shared_ptr<const FieldSet> backgroundFieldSet(bool warn) const {
    if (s.backgroundField <= 0 || !s.fields) return nullptr;
    FieldContext ctx{kernel, attrs,  mesh, wholeModelSize(), log, s.curves.sizeFactor,
                     warn,   s.views};
    ctx.otherKernel = s.otherKernel;
    std::vector<int> roots{s.backgroundField};
    auto set = std::make_shared<FieldSet>(FieldSet::compile(*s.fields, ctx, &roots));
    if (!set->has(s.backgroundField)) return nullptr;
    return set;
  }

  // The size callback of the 2D and 3D meshers on entities of dimension `dim`: the model
  // size and the background field (the point sizes reach them through the boundary,
  // Mesh.MeshSizeExtendFromBoundary); with neither the field nor the boundary extension,
  // the model size alone; empty when the boundary alone gives the sizes.
  std::function<double(int, double, double, double)> entitySizeField(
      int dim, bool extendFromBoundary) const {
    auto set = backgroundFieldSet(false);  // compiled for 1D already
    if (!set && extendFromBoundary) return {};
    const int bg = s.backgroundField;
    const double lc = wholeModelSize();
    return [set, bg, lc, dim](int tag, double x, double y, double z) {
      return set ? std::min(lc, set->value(bg, x, y, z, FieldEntity{dim, tag})) : lc;
    };
  }

  void checkImplemented(int dim) const;
  CurveMeshSettings curveSettings() const;
  void meshCurvesStep();
  void meshSurfacesStep();
  void meshVolumesStep();
  void finish(int dim);
};

// What stops meshing before it starts: 3D boundary layers.
void Pipeline::checkImplemented(int dim) const {
  // A BoundaryLayer field acts in 2D; layered extrusions of its surfaces are meshed as
  // usual, other volumes would need it in 3D.
  if (dim >= 3 && !s.boundaryLayerFields.empty())
    for (int tag : kernel.entityTags(3))
      if (const geo::ExtrusionInfo* x = kernel.extrusion(3, tag); !x || !x->layers.enabled)
        throw ScriptError(fmt::format(
            "3D boundary layers (BoundaryLayer Field = {}, volume {}) are not implemented yet",
            s.boundaryLayerFields.front(), tag));
}

// The 1D settings: the options, the background field and the boundary layers' end nodes.
CurveMeshSettings Pipeline::curveSettings() const {
  CurveMeshSettings cs = s.curves;
  // The background field (the model size, points and curvature are combined with it by
  // the 1D mesher's CurveSizeModel).
  if (auto set = backgroundFieldSet(true)) {
    const int bg = s.backgroundField;
    cs.field = [set, bg](int curve, double x, double y, double z) {
      return set->value(bg, x, y, z, FieldEntity{1, curve});
    };
  }
  // 2D boundary layers put their heights on the curves at their end points (PointsList).
  std::vector<BoundaryLayerSpec> layers;
  for (int t : s.boundaryLayerFields)
    if (hasField(t)) layers.push_back(readBoundaryLayer(*s.fields, t, s.boundaryLayerFanElements));
  if (!layers.empty())
    cs.endNodes = [this, layers](int curve) { return layerEndNodes(kernel, layers, curve, log); };
  return cs;
}

void Pipeline::meshCurvesStep() {
  log.info("Meshing 1D...");
  const Stopwatch clock;
  CurveMeshSettings cs = curveSettings();
  for (MeshEntity& e : mesh.entities())
    if (!e.discrete) e.clearMesh();  // a merged mesh keeps its nodes and elements
  // Each kernel's points and curves in turn (the OpenCASCADE one's tags after the
  // built-in model's), by the same driver; as Gmsh, curvature sizes curves by the
  // surfaces around them too.
  if (cs.sizeFromCurvature > 0) cs.surfaceCurvature = boundedSurfacesCurvature(kernel);
  meshCurves(kernel, attrs, mesh, cs, log);
  if (s.otherKernel) {
    cs.endNodes = nullptr;  // the layers' curves are the first kernel's
    if (cs.sizeFromCurvature > 0) cs.surfaceCurvature = boundedSurfacesCurvature(*s.otherKernel);
    meshCurves(*s.otherKernel, attrs, mesh, cs, log);
  }
  log.infof("Done meshing 1D ({})", clock.note());
}

void Pipeline::meshSurfacesStep() {
  SurfaceMeshSettings ss = s.surfaces;
  ss.field = entitySizeField(2, ss.extendFromBoundary);
  // Curves through boundary-layer points moved by their layers are meshed again there.
  ss.remeshCurves = [this, cs = curveSettings()](const std::vector<int>& curves, Tag& node,
                                                 Tag& element) {
    remeshStraightCurves(kernel, attrs, mesh, cs, curves, node, element);
  };
  ss.sizeFromCurvature = s.curves.sizeFromCurvature;
  // 2D boundary layers: a tag naming no field is ignored, as Gmsh.
  for (int t : s.boundaryLayerFields)
    if (hasField(t))
      ss.boundaryLayers.push_back(readBoundaryLayer(*s.fields, t, s.boundaryLayerFanElements));
  log.info("Meshing 2D...");
  const Stopwatch clock;
  if (s.otherKernel)
    meshSurfaces(*s.otherKernel, attrs, mesh, ss, log, SurfaceParams::CurveImages);
  else
    meshSurfaces(kernel, attrs, mesh, ss, log);
  // Boundary layers: as Gmsh, their points stay where meshing placed them.
  for (const auto& [tag, x] : movedBoundaryLayerPoints(kernel, mesh))
    kernel.setPointPosition(tag, x);
  log.infof("Done meshing 2D ({})", clock.note());
}

void Pipeline::meshVolumesStep() {
  log.info("Meshing 3D...");
  const Stopwatch clock;
  VolumeMeshSettings vs = s.volumes;
  vs.field = entitySizeField(3, vs.extendFromBoundary);  // as in 2D
  // Built-in volumes are meshed on the other kernel's surfaces too (Gmsh's Volume{..} on
  // imported CAD faces); each pass ends with its report line.
  const bool builtinVolumes = !kernel.entityTags(3).empty();
  if (s.otherKernel && (!builtinVolumes || !s.otherKernel->entityTags(3).empty()))
    meshKernelVolumes(*s.otherKernel, attrs, mesh, vs, log);
  if (!s.otherKernel || builtinVolumes) meshVolumes(kernel, attrs, mesh, vs, log);
  log.infof("Done meshing 3D ({})", clock.note());
}

// After meshing up to `dim`: Mesh.SubdivisionAlgorithm (dim >= 2), Mesh.ElementOrder,
// Mesh.Renumber (nodes and elements numbered continuously, what is saved first) and the
// homology requests (their chains become physical groups), as Gmsh runs them.
void Pipeline::finish(int dim) {
  if (dim >= 2 && s.subdivisionAlgorithm != 0)
    subdivideMesh(&kernel, &attrs, mesh, s.subdivisionAlgorithm, s.order.linear, log);
  if (dim >= 1 && s.order.order > 1) setOrder(&kernel, &attrs, mesh, s.order, log);
  if (s.renumber) renumberMesh(mesh, s.saveAll, s.firstNodeTag, s.firstElementTag);
  if (dim >= 1) homology::computeHomology(mesh, attrs.homologyRequests(), log);
}

}  // namespace

void meshModel(geo::Kernel& k, const geo::EntityTables& tables, Mesh& mesh,
               const MeshModelSettings& settings, int dim, int& meshedDim, Log& log) {
  Pipeline p{k, tables.mesh, mesh, settings, log};
  p.checkImplemented(dim);
  k.beforeMeshing();  // as Gmsh synchronises its model before meshing
  syncEntities(k, tables, mesh);
  if (settings.otherKernel) syncKernelEntities(*settings.otherKernel, tables, mesh);
  meshedDim = 0;
  if (dim >= 1) p.meshCurvesStep(), meshedDim = 1;
  if (dim >= 2) p.meshSurfacesStep(), meshedDim = 2;
  if (dim >= 3) p.meshVolumesStep(), meshedDim = 3;
  p.finish(dim);
}

void subdivideMesh(const geo::Kernel* k, const geo::MeshAttributes* attrs, Mesh& mesh,
                   int algorithm, bool linear, Log& log) {
  if (algorithm == 2 || algorithm == 3)
    throw ScriptError(
        fmt::format("Mesh.SubdivisionAlgorithm = {} ({}) is not implemented (0 and 1 are)",
                    algorithm, algorithm == 2 ? "all hexahedra" : "barycentric"));
  log.info("Refining mesh...");
  refineMesh(k, attrs, mesh, algorithm == 1, linear, log);
}

}  // namespace geovm::mesh
