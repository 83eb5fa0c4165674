// The option database read into the modules' settings (see option_settings.h).
#include "stdlib/option_settings.h"
#include "stdlib/post_binding.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "mesh/element_types.h"
#include "mesh/mesh_ops.h"
#include "stdlib/command_args.h"
#include "stdlib/session.h"

namespace geovm::stdlib {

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

void applySurfaceEvaluation(Session& s) {
  const geo::GeoSettings g = geoSettings(s);
  s.model.setSurfaceEvaluation(g.oldRuledSurface, g.exactExtrusion);
}

void scalePoint(const Session& s, std::vector<double>& xyzlc) {
  const double f = s.options.number("Geometry.ScalingFactor");
  for (double& x : xyzlc) x *= f;
}

namespace {

// The size options the 2D and 3D meshers share.
template <class Settings>
void readSizeOptions(const Options& o, Settings& m) {
  m.sizeFactor = o.number("Mesh.MeshSizeFactor");
  m.sizeMin = o.number("Mesh.MeshSizeMin");
  m.sizeMax = o.number("Mesh.MeshSizeMax");
  m.extendFromBoundary = o.number("Mesh.MeshSizeExtendFromBoundary") != 0;
}

}  // namespace

mesh::CurveMeshSettings curveMeshSettings(const Session& s) {
  const Options& o = s.options;
  mesh::CurveMeshSettings m;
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
  m.anisoMax = o.number("Mesh.AnisoMax");
  m.smoothRatio = o.number("Mesh.SmoothRatio");
  // Structured meshes.
  m.transfiniteTri = o.number("Mesh.TransfiniteTri") != 0;
  // Recombination.
  m.recombineAll = o.number("Mesh.RecombineAll") != 0;
  m.recombinationAlgorithm = int(o.number("Mesh.RecombinationAlgorithm"));
  m.recombineOptimizeTopology = int(o.number("Mesh.RecombineOptimizeTopology"));
  // Compound surfaces.
  m.compoundClassify = o.number("Mesh.CompoundClassify") != 0;
  m.compoundSizeFactor = o.number("Mesh.CompoundMeshSizeFactor");
  return m;
}

mesh::VolumeMeshSettings volumeMeshSettings(const Session& s) {
  const Options& o = s.options;
  mesh::VolumeMeshSettings m;
  m.algorithm = int(o.number("Mesh.Algorithm3D"));
  readSizeOptions(o, m);
  m.shortestBoundaryEdge = o.number("Mesh.MeshSizeExtendFromBoundary") == 2;
  m.optimize = int(o.number("Mesh.Optimize"));
  m.optimizeThreshold = o.number("Mesh.OptimizeThreshold");
  const double nt = o.number("Mesh.MaxNumThreads3D") > 0 ? o.number("Mesh.MaxNumThreads3D")
                                                         : o.number("General.NumThreads");
  m.threads = int(std::clamp(nt, 1.0, 64.0));
  return m;
}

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
  w.preserveNumberingMsh2 = o.number("Mesh.PreserveNumberingMsh2") != 0;
  w.modelName = s.modelName;
  w.partOldStyleMsh2 = o.number("Mesh.PartitionOldStyleMsh2") != 0;
  w.partSplitFiles = o.number("Mesh.PartitionSplitMeshFiles") != 0;
  w.posElementary = o.number("Print.PostElementary") != 0;
  w.posElement = o.number("Print.PostElement") != 0;
  w.posSICN = o.number("Print.PostSICN") != 0;
  w.posSIGE = o.number("Print.PostSIGE") != 0;
  w.posGamma = o.number("Print.PostGamma") != 0;
  w.posDisto = o.number("Print.PostDisto") != 0;
  w.x3dSurfaces = int(o.number("Print.X3dSurfaces"));
  w.x3dEdges = int(o.number("Print.X3dEdges"));
  w.x3dVertices = int(o.number("Print.X3dVertices"));
  return w;
}

mesh::partition::Settings partitionSettings(const Session& s) {
  const Options& o = s.options;
  auto i = [&](const char* name) { return toInt(o.number(name), name); };
  mesh::partition::Settings p;
  p.numPartitions = i("Mesh.NbPartitions");
  p.metisAlgorithm = i("Mesh.MetisAlgorithm");
  p.metisEdgeMatching = i("Mesh.MetisEdgeMatching");
  p.metisRefinement = i("Mesh.MetisRefinementAlgorithm");
  p.metisObjective = i("Mesh.MetisObjective");
  p.metisMinConn = i("Mesh.MetisMinConn");
  p.metisMaxLoadImbalance = i("Mesh.MetisMaxLoadImbalance");
  p.lineWeight = i("Mesh.PartitionLineWeight");
  p.triWeight = i("Mesh.PartitionTriWeight");
  p.quadWeight = i("Mesh.PartitionQuadWeight");
  p.tetWeight = i("Mesh.PartitionTetWeight");
  p.pyramidWeight = i("Mesh.PartitionPyramidWeight");
  p.prismWeight = i("Mesh.PartitionPrismWeight");
  p.hexWeight = i("Mesh.PartitionHexWeight");
  p.createTopology = i("Mesh.PartitionCreateTopology") != 0;
  p.createPhysicals = i("Mesh.PartitionCreatePhysicals") != 0;
  p.createGhostCells = i("Mesh.PartitionCreateGhostCells") != 0;
  p.oldStyleMsh2 = i("Mesh.PartitionOldStyleMsh2") != 0;
  return p;
}

mesh::OrderSettings orderSettings(const Session& s, int order) {
  mesh::OrderSettings o;
  o.order = order;
  o.incomplete = s.options.number("Mesh.SecondOrderIncomplete") != 0;
  o.linear = s.options.number("Mesh.SecondOrderLinear") != 0;
  return o;
}

mesh::MeshModelSettings meshModelSettings(const Session& s) {
  const Options& o = s.options;
  mesh::MeshModelSettings m;
  m.curves = curveMeshSettings(s);
  m.surfaces = surfaceMeshSettings(s);
  m.volumes = volumeMeshSettings(s);
  m.fields = &s.fields;
  m.views = viewSamplers(s);
  m.backgroundField = s.backgroundField;
  m.boundaryLayerFields = s.boundaryLayerFields;
  m.boundaryLayerFanElements = int(o.number("Mesh.BoundaryLayerFanElements"));
  m.subdivisionAlgorithm = int(o.number("Mesh.SubdivisionAlgorithm"));
  m.order = orderSettings(s, int(o.number("Mesh.ElementOrder")));
  m.renumber = o.number("Mesh.Renumber") != 0;
  m.saveAll = o.number("Mesh.SaveAll") != 0;
  m.firstNodeTag = mesh::Tag(std::max(1.0, o.number("Mesh.FirstNodeTag")));
  m.firstElementTag = mesh::Tag(std::max(1.0, o.number("Mesh.FirstElementTag")));
  return m;
}

Numbering numbering(const Session& s) {
  return {s.options.number("Mesh.SaveAll") != 0,
          mesh::Tag(std::max(1.0, s.options.number("Mesh.FirstNodeTag"))),
          mesh::Tag(std::max(1.0, s.options.number("Mesh.FirstElementTag")))};
}

void renumberAfterChange(Session& s) {
  const Numbering n = numbering(s);
  if (s.options.number("Mesh.Renumber") != 0)
    mesh::renumberMesh(s.mesh, n.saveAll, n.firstNode, n.firstElement);
}

void publishMeshCounts(Session& s) {
  using mesh::Family;
  std::map<Family, double> counts;
  for (const mesh::MeshEntity& e : s.mesh.entities())
    for (const mesh::ElementBlock& b : e.blocks)
      counts[mesh::elementType(b.type).family] += double(b.size());
  s.options.setNumber("Mesh.NbNodes", double(s.mesh.numNodes()));
  s.options.setNumber("Mesh.NbTriangles", counts[Family::Triangle]);
  s.options.setNumber("Mesh.NbQuadrangles", counts[Family::Quadrangle]);
  s.options.setNumber("Mesh.NbTetrahedra", counts[Family::Tetrahedron]);
  s.options.setNumber("Mesh.NbHexahedra", counts[Family::Hexahedron]);
  s.options.setNumber("Mesh.NbPrisms", counts[Family::Prism]);
  s.options.setNumber("Mesh.NbPyramids", counts[Family::Pyramid]);
}

}  // namespace geovm::stdlib
