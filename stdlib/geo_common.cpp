// Shared helpers of the geometry and mesh natives (see geo_common.h).
#include "stdlib/geo_common.h"

#include "mesh/boundary_layer/boundary_layer_extrude.h"
#include "mesh/surface_mesher.h"
#include "mesh/volume_mesher.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "mesh/fields/field.h"

namespace geovm::stdlib {

Session& builtinKernel(vm::VM& vm, const char* command) {
  Session& s = Session::of(vm);
  if (s.occFactory)
    throw ScriptError(fmt::format("'{}' with SetFactory(\"OpenCASCADE\"): the OpenCASCADE kernel is not "
                                  "implemented yet (only the built-in kernel is)",
                                  command));
  return s;
}

geo::GeoSettings geoSettings(const Session& s) {
  const Options& o = s.options;
  geo::GeoSettings g;
  g.tolerance = o.number("Geometry.Tolerance");
  g.oldNewReg = int(o.number("Geometry.OldNewReg"));
  g.autoCoherence = int(o.number("Geometry.AutoCoherence"));
  g.extrudeReturnLateral = o.number("Geometry.ExtrudeReturnLateralEntities") != 0;
  g.extrudeSplinePoints = int(o.number("Geometry.ExtrudeSplinePoints"));
  g.copyMeshingMethod = o.number("Geometry.CopyMeshingMethod") != 0;
  g.oldRuledSurface = o.number("Geometry.OldRuledSurface") != 0;
  g.exactExtrusion = o.number("Geometry.ExactExtrusion") != 0;
  g.expertMode = o.number("General.ExpertMode") != 0;
  return g;
}

// --- Size fields.

namespace {

// Gmsh's model size (CTX lc): the diagonal of the model's bounding box (1 when empty).
double modelSize(const Session& s) {
  geo::BoundingBox box = s.model.boundingBox();
  double d = box.empty() ? 1.0 : (box.max - box.min).norm();
  return d > 0 ? d : 1.0;
}

// The background field compiled against the model and the mesh as they are now (nullptr
// when there is none; a warning when its tag names no field, as Gmsh ignores it then).
// `warn`: false when compiled a second time in one meshing run (for 2D, after 1D).
std::shared_ptr<const mesh::FieldSet> backgroundFieldSet(const Session& s, bool warn) {
  if (s.backgroundField <= 0) return nullptr;
  mesh::FieldContext ctx{s.model, s.mesh, modelSize(s), s.log, s.options.number("Mesh.MeshSizeFactor"), warn};
  std::vector<int> roots{s.backgroundField};
  auto set = std::make_shared<mesh::FieldSet>(mesh::FieldSet::compile(s.fields, ctx, &roots));
  if (!set->has(s.backgroundField)) return nullptr;
  return set;
}

// The size options the 2D and 3D meshers share.
template <class Settings>
void readSizeOptions(const Options& o, Settings& m) {
  m.sizeFactor = o.number("Mesh.MeshSizeFactor");
  m.sizeMin = o.number("Mesh.MeshSizeMin");
  m.sizeMax = o.number("Mesh.MeshSizeMax");
  m.extendFromBoundary = o.number("Mesh.MeshSizeExtendFromBoundary") != 0;
}

// The size callback of the 2D and 3D meshers on entities of dimension `dim`: the model
// size and the background field (the point sizes reach them through the boundary,
// Mesh.MeshSizeExtendFromBoundary); with neither the field nor the boundary extension,
// the model size alone; empty when the boundary alone gives the sizes.
std::function<double(int, double, double, double)> entitySizeField(const Session& s, int dim,
                                                                    bool extendFromBoundary) {
  auto set = backgroundFieldSet(s, false);  // meshModel compiled it for 1D already
  if (!set && extendFromBoundary) return {};
  const int bg = s.backgroundField;
  const double lc = modelSize(s);
  return [set, bg, lc, dim](int tag, double x, double y, double z) {
    return set ? std::min(lc, set->value(bg, x, y, z, mesh::FieldEntity{dim, tag})) : lc;
  };
}

}  // namespace

mesh::MeshSettings meshSettings(const Session& s) {
  const Options& o = s.options;
  mesh::MeshSettings m;
  m.curve.minCurveNodes = int(o.number("Mesh.MinimumCurveNodes"));
  m.curve.minCircleNodes = int(o.number("Mesh.MinimumCircleNodes"));
  m.curve.lcIntegrationPrecision = o.number("Mesh.LcIntegrationPrecision");
  m.curve.smoothRatio = o.number("Mesh.SmoothRatio");
  m.curve.flexibleTransfinite = o.number("Mesh.FlexibleTransfinite") != 0;
  m.curve.meshSizeFactor = o.number("Mesh.MeshSizeFactor");
  m.sizeFactor = o.number("Mesh.MeshSizeFactor");
  m.sizeMin = o.number("Mesh.MeshSizeMin");
  m.sizeMax = o.number("Mesh.MeshSizeMax");
  m.sizeFromPoints = o.number("Mesh.MeshSizeFromPoints") != 0;
  m.sizeFromCurvature = int(o.number("Mesh.MeshSizeFromCurvature"));
  // Size fields: the background field (the model size, points and curvature are
  // combined with it by the 1D mesher's CurveSizeModel).
  if (auto set = backgroundFieldSet(s, true)) {
    const int bg = s.backgroundField;
    m.field = [set, bg](int curve, double x, double y, double z) {
      return set->value(bg, x, y, z, mesh::FieldEntity{1, curve});
    };
  }
  m.recombineAll = o.number("Mesh.RecombineAll") != 0;
  m.recombinationAlgorithm = int(o.number("Mesh.RecombinationAlgorithm"));
  return m;
}

mesh::SurfaceMeshSettings surfaceMeshSettings(const Session& s) {
  const Options& o = s.options;
  mesh::SurfaceMeshSettings m;
  m.algorithm = int(o.number("Mesh.Algorithm"));
  readSizeOptions(o, m);
  m.smoothing = int(o.number("Mesh.Smoothing"));

  // Size fields: the model size and the background field (see entitySizeField).
  m.field = entitySizeField(s, 2, m.extendFromBoundary);

  // 2D boundary layers: a tag naming no field is ignored, as Gmsh.
  for (int t : s.boundaryLayerFields)
    if (s.fields.count(t))
      m.boundaryLayers.push_back(mesh::readBoundaryLayer(s.fields, t, int(o.number("Mesh.BoundaryLayerFanElements"))));

  // Structured meshes.
  m.transfiniteTri = o.number("Mesh.TransfiniteTri") != 0;

  // Recombination.
  m.recombineAll = o.number("Mesh.RecombineAll") != 0;
  m.recombinationAlgorithm = int(o.number("Mesh.RecombinationAlgorithm"));

  // Compound surfaces.
  m.compoundClassify = o.number("Mesh.CompoundClassify") != 0;
  m.compoundSizeFactor = o.number("Mesh.CompoundMeshSizeFactor");

  // Quality and reporting.
  return m;
}

// --- 3D settings (the tetrahedral mesher's, mesh/volume_mesher.h).

mesh::VolumeMeshSettings volumeMeshSettings(const Session& s) {
  const Options& o = s.options;
  mesh::VolumeMeshSettings m;
  m.algorithm = int(o.number("Mesh.Algorithm3D"));
  readSizeOptions(o, m);
  m.shortestBoundaryEdge = o.number("Mesh.MeshSizeExtendFromBoundary") == 2;
  m.optimize = int(o.number("Mesh.Optimize"));
  m.optimizeThreshold = o.number("Mesh.OptimizeThreshold");
  m.field = entitySizeField(s, 3, m.extendFromBoundary);  // as in 2D
  return m;
}

// --- End of the 3D settings.

mesh::WriteSettings writeSettings(const Session& s) {
  const Options& o = s.options;
  mesh::WriteSettings w;
  w.format = int(o.number("Mesh.Format"));
  w.mshVersion = o.number("Mesh.MshFileVersion");
  w.binary = o.number("Mesh.Binary") != 0;
  w.saveAll = o.number("Mesh.SaveAll") != 0;
  w.saveParametric = o.number("Mesh.SaveParametric") != 0;
  w.scalingFactor = o.number("Mesh.ScalingFactor");
  w.stlOneSolidPerSurface = o.number("Mesh.StlOneSolidPerSurface") != 0;
  w.bdfFieldFormat = int(o.number("Mesh.BdfFieldFormat"));
  w.saveGroupsOfNodes = o.number("Mesh.SaveGroupsOfNodes") != 0;
  return w;
}

int entityTag(const CommandArgs& c, const char* what) {
  if (c.tags.size() != 1) throw ScriptError(fmt::format("{} needs one tag in parentheses", what));
  const vm::Value& v = c.tags.item(0);
  if (v.isNumList() && v.numList().size() == 1) return int(std::lround(v.numList()[0]));
  return int(std::lround(vm::toNumber(v, what)));
}

std::vector<int> allTags(Session& s, int dim) {
  std::vector<int> t = s.model.tags(dim);
  if (s.occ.empty()) return t;
  s.occ.synchronize();
  std::vector<int> o = s.occ.tags(dim), out;
  std::set_union(t.begin(), t.end(), o.begin(), o.end(), std::back_inserter(out));
  return out;
}

void syncModelEntities(Session& s) {
  s.model.synchronize();
  mesh::syncEntities(s.model, s.mesh);
  syncOccEntities(s);
}

namespace {

// The entities of one selection item (kind an entity word or "Physical <word>").
void selectItem(Session& s, const Item& it, std::vector<geo::DimTag>& out, const char* what) {
  int dim = dimOfWord(it.kind);
  if (dim < 0) return;  // Layers, Recombine, ... : read by the command itself
  bool physical = it.kind.starts_with("Physical ");
  if (!physical) {
    if (it.list.all) {
      for (int t : allTags(s, dim)) out.push_back({dim, t});
      return;
    }
    for (int t : it.list.ints(what)) out.push_back({dim, t});
    return;
  }
  std::vector<int> groups;
  if (it.list.all) {
    for (const auto& [key, g] : s.model.physicals())
      if (key.first == dim) groups.push_back(key.second);
  } else {
    groups = it.list.ints(what);
  }
  for (int g : groups) {
    auto f = s.model.physicals().find({dim, g});
    if (f == s.model.physicals().end()) continue;
    for (int t : f->second.entities) out.push_back({dim, std::abs(t)});
  }
}

}  // namespace

std::vector<geo::DimTag> selection(Session& s, const ItemBlock& block, const char* what) {
  std::vector<geo::DimTag> out;
  for (const Item& it : block) {
    if (it.duplicata) {
      std::vector<geo::DimTag> src = selection(s, it.nested, what);
      std::vector<geo::DimTag> copies = s.occFactory ? s.occ.copy(src) : s.model.copy(src, geoSettings(s));
      out.insert(out.end(), copies.begin(), copies.end());
    } else if (it.result) {
      std::vector<double> v = it.result->toNumVector();
      for (size_t i = 0; i + 1 < v.size(); i += 2) out.push_back({int(v[i]), int(v[i + 1])});
    } else {
      selectItem(s, it, out, what);
    }
  }
  return out;
}

vm::Value result(const CommandArgs& c, const std::vector<geo::DimTag>& ents) {
  if (c.mode == 0) return {};
  std::vector<double> v;
  v.reserve(ents.size() * (c.mode == 2 ? 2 : 1));
  for (const geo::DimTag& e : ents) {
    if (c.mode == 2) v.push_back(e.dim);
    v.push_back(e.tag);
  }
  return vm::Value::makeNumList(std::move(v));
}

namespace {

// Gmsh puts a layer's heights on the 1D mesh of the other curves at its end points
// (PointsList), and its 2D layer then ends on those nodes. The 1D mesher does not do it
// yet (1D meshes stay as without the field), so such a curve stops 2D meshing.
void checkBoundaryLayerEnds(const Session& s) {
  for (int t : s.boundaryLayerFields) {
    if (!s.fields.count(t)) continue;
    const mesh::BoundaryLayerSpec bl = mesh::readBoundaryLayer(s.fields, t, 5);
    for (const auto& [tag, c] : s.model.curves()) {
      if (bl.isCurve(tag)) continue;
      for (int p : {c.beg, c.end})
        if (std::find(bl.points.begin(), bl.points.end(), p) != bl.points.end())
          throw ScriptError(fmt::format("Curve {}: the boundary layer heights on curves at the layer's end points "
                                        "(point {} in PointsList of Field {}) are not implemented yet",
                                        tag, p, t));
    }
  }
}

}  // namespace

void meshModel(Session& s, int dim) {
  // A BoundaryLayer field acts in 2D; layered extrusions of its surfaces are meshed as
  // usual, other volumes would need it in 3D.
  if (dim >= 3 && !s.boundaryLayerFields.empty())
    for (const auto& [tag, v] : s.model.volumes())
      if (!v.extrude || !v.extrude->layers.enabled)
        throw ScriptError(fmt::format("3D boundary layers (BoundaryLayer Field = {}, volume {}) are not implemented yet",
                                      s.boundaryLayerFields.front(), tag));
  if (dim >= 1 && !s.model.homologyRequests().empty())
    throw ScriptError(fmt::format("{} computation (requested by the script, done after meshing) is not implemented yet",
                                  s.model.homologyRequests().front().type));
  if (dim >= 2) checkBoundaryLayerEnds(s);
  syncModelEntities(s);  // as Gmsh before meshing
  s.meshedDim = 0;
  if (dim >= 1) checkOccMeshable(s, dim);
  if (dim >= 1) {
    s.log.info("Meshing 1D...");
    mesh::meshCurves(s.model, s.mesh, meshSettings(s), s.log);
    meshOccCurves(s, meshSettings(s));
    s.log.info("Done meshing 1D");
    s.meshedDim = 1;
  }
  if (dim >= 2) {
    mesh::SurfaceMeshSettings ss = surfaceMeshSettings(s);
    s.log.info("Meshing 2D...");
    mesh::meshSurfaces(s.model, s.mesh, ss, s.log);
    // Boundary layers: as Gmsh, their points stay where meshing placed them.
    for (const auto& [tag, x] : mesh::movedBoundaryLayerPoints(s.model, s.mesh)) s.model.setPointPosition(tag, x);
    s.log.info("Done meshing 2D");
    s.meshedDim = 2;
  }
  if (dim >= 3) {
    s.log.info("Meshing 3D...");
    mesh::meshVolumes(s.model, s.mesh, volumeMeshSettings(s), s.log);
    s.log.info("Done meshing 3D");
    s.meshedDim = 3;
  }
  finishMesh(s, dim);
}

void saveMesh(Session& s, const std::string& path) {
  std::string ext = path.substr(std::min(path.size(), path.rfind('.') + 1));
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == "brep" || ext == "step" || ext == "stp") {  // the CAD model, not the mesh
    if (s.occ.empty())
      throw ScriptError(fmt::format("Save \"{}\": exporting built-in kernel entities to {} is not implemented yet",
                                    path, ext == "brep" ? "BREP" : "STEP"));
    s.log.infof("Writing '{}'...", path);
    s.occ.exportShapes(path);
    s.log.infof("Done writing '{}'", path);
    return;
  }
  if (s.meshedDim < 0) syncModelEntities(s);
  s.log.infof("Writing '{}'...", path);
  mesh::writeMesh(s.mesh, path, writeSettings(s));
  s.log.infof("Done writing '{}'", path);
}

void registerMeshReaders(Session& s) {
  auto read = [](Session& s, const std::string& path) {
    s.log.infof("Reading '{}'...", path);
    mesh::readMesh(s.mesh, path);
    s.log.infof("Done reading '{}'", path);
  };
  for (const char* ext : {".msh", ".stl"}) s.readers[ext] = read;
}

}  // namespace geovm::stdlib
