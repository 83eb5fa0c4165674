// The meshing pipeline (see mesh_model.h).
#include "mesh/mesh_model.h"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "common/stopwatch.h"
#include "geometry/kernel_view.h"
#include "mesh/boundary_layer/boundary_layer_extrude.h"
#include "mesh/boundary_layer/boundary_layer_field.h"
#include "mesh/homology/homology.h"
#include "mesh/mesh_ops.h"
#include "mesh/surface_curvature.h"

namespace geovm::mesh {
namespace {

// One meshing run: the kernel (the view over both kernels when the model has another
// kernel's entities) and the attributes, the mesh and the settings, and the size fields
// compiled against them at each step.
struct Pipeline {
  geo::Kernel& kernel;
  // The built-in kernel alone (its boundary-layer end nodes and checks).
  const geo::Kernel& builtin;
  const geo::MeshAttributes& attrs;
  Mesh& mesh;
  const MeshModelSettings& s;
  Log& log;

  bool hasField(int tag) const { return s.fields && s.fields->count(tag); }

  // Gmsh's model size (the diagonal of the box of every entity, both kernels' ones).
  double wholeModelSize() const { return geo::modelSize(kernel); }

  // The background field compiled against the kernel and the mesh as they are now
  // (nullptr when there is none; a warning when its tag names no field, as Gmsh ignores
  // it then). `warn`: false when compiled a second time in one run (for 2D, after 1D).
  std::shared_ptr<const FieldSet> backgroundFieldSet(bool warn) const {
    if (s.backgroundField <= 0 || !s.fields) return nullptr;
    FieldContext ctx{kernel, attrs,  mesh, wholeModelSize(), log, s.curves.sizeFactor,
                     warn,   s.views};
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

  // The background field's value at a point, outside any entity (empty: no field), for
  // boundary layers `Using View[-5]`.
  std::function<double(double, double, double)> backgroundSize() const {
    auto set = backgroundFieldSet(false);
    if (!set) return {};
    const int bg = s.backgroundField;
    return [set, bg](double x, double y, double z) { return set->value(bg, x, y, z, {}); };
  }

  // Gmsh's BGM_MeshMetric on surfaces when the background field is anisotropic: the
  // field's metric intersected with I / lc^2 (lc the model size within Mesh.MeshSizeMin
  // and Max), divided by the squared size factor; empty for an isotropic field.
  std::function<void(int, double, double, double, double[6])> surfaceMetric() const {
    auto set = backgroundFieldSet(false);
    const int bg = s.backgroundField;
    if (!set || set->isotropic(bg)) return {};
    const double lc = std::min(std::max(wholeModelSize(), s.surfaces.sizeMin), s.surfaces.sizeMax);
    const double f = s.surfaces.sizeFactor;
    return [set, bg, lc, f](int tag, double x, double y, double z, double m[6]) {
      double a[6], b[6] = {1 / (lc * lc), 1 / (lc * lc), 1 / (lc * lc), 0, 0, 0};
      set->metric(bg, x, y, z, a, FieldEntity{2, tag});
      intersectMetrics(a, b, m);
      for (int i = 0; i < 6; ++i) m[i] /= f * f;
    };
  }

  void checkImplemented(int dim) const;
  CurveMeshSettings curveSettings() const;
  void meshCurvesStep();
  void meshSurfacesStep();
  void meshVolumesStep();
  void finish(int dim);
};

// What stops meshing before it starts: 3D boundary layers. (The built-in kernel's
// entities only: an OpenCASCADE boundary layer is not checked, as before the view.)
void Pipeline::checkImplemented(int dim) const {
  // A BoundaryLayer field acts in 2D; layered extrusions of its surfaces are meshed as
  // usual, other volumes would need it in 3D.
  if (dim >= 3 && !s.boundaryLayerFields.empty())
    for (int tag : builtin.entityTags(3))
      if (const geo::ExtrusionInfo* x = builtin.extrusion(3, tag); !x || !x->layers.enabled)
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
    // As Gmsh's meshGEdge: with BAMG (Mesh.Algorithm 7) curves follow the metric.
    if (s.surfaces.algorithm == 7 && !set->isotropic(bg))
      cs.metric = [set, bg](int curve, double x, double y, double z, double m[6]) {
        set->metric(bg, x, y, z, m, FieldEntity{1, curve});
      };
  }
  // 2D boundary layers put their heights on the curves at their end points (PointsList).
  std::vector<BoundaryLayerSpec> layers;
  for (int t : s.boundaryLayerFields)
    if (hasField(t)) layers.push_back(readBoundaryLayer(*s.fields, t, s.boundaryLayerFanElements));
  if (!layers.empty())
    cs.endNodes = [this, layers](int curve) {  // the built-in kernel's curves, as before the view
      return builtin.hasEntity(1, curve) ? layerEndNodes(builtin, layers, curve, log)
                                         : CurveEndNodes{};
    };
  return cs;
}

void Pipeline::meshCurvesStep() {
  log.info("Meshing 1D...");
  const Stopwatch clock;
  CurveMeshSettings cs = curveSettings();
  for (MeshEntity& e : mesh.entities())
    if (!e.discrete) e.clearMesh();  // a merged mesh keeps its nodes and elements
  // As Gmsh, curvature sizes curves by the surfaces around them too.
  if (cs.sizeFromCurvature > 0) cs.surfaceCurvature = boundedSurfacesCurvature(kernel);
  meshCurves(kernel, attrs, mesh, cs, log);
  log.infof("Done meshing 1D ({})", clock.note());
}

void Pipeline::meshSurfacesStep() {
  SurfaceMeshSettings ss = s.surfaces;
  ss.field = entitySizeField(2, ss.extendFromBoundary);
  ss.metric = surfaceMetric();
  ss.views = s.views;
  ss.backgroundSize = backgroundSize();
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
  vs.views = s.views;
  vs.backgroundSize = backgroundSize();
  // Built-in volumes on the other kernel's surfaces too (Gmsh's Volume{..} on imported
  // CAD faces), through the view.
  meshVolumes(kernel, attrs, mesh, vs, log);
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
  std::optional<geo::KernelView> both;
  if (settings.otherKernel) both.emplace(k, *settings.otherKernel);
  Pipeline p{both ? static_cast<geo::Kernel&>(*both) : k, k, tables.mesh, mesh, settings, log};
  p.checkImplemented(dim);
  k.beforeMeshing();  // as Gmsh synchronises its model before meshing
  syncEntities(p.kernel, tables, mesh);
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
