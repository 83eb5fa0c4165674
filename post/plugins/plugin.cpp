// The plugin table and option values (see plugin.h). Option names and defaults are
// Gmsh 4.8.4's (its Plugin/*.cpp option tables).
#include "post/plugins/plugin.h"

#include <fmt/format.h>

#include "common/source_loc.h"
#include "post/plugins/numerical.h"

namespace geovm::post {

namespace {

constexpr NumberOption kAnalyseMeshQualityNum[] = {
    {"JacobianDeterminant", 0.}, {"IGEMeasure", 0.},          {"ICNMeasure", 0.},
    {"HidingThreshold", 99.},    {"ThresholdGreater", 1.},    {"CreateView", 0.},
    {"Recompute", 0.},           {"DimensionOfElements", -1.}};
constexpr NumberOption kAnnotateNum[] = {{"X", 50.},     {"Y", 30.},        {"Z", 0.},
                                         {"ThreeD", 0.}, {"FontSize", 14.}, {"View", -1.}};
constexpr StringOption kAnnotateStr[] = {
    {"Text", "My Text"}, {"Font", "Helvetica"}, {"Align", "Left"}};
constexpr NumberOption kCutPlaneNum[] = {
    {"A", 1.},          {"B", 0.},           {"C", 0.},    {"D", -0.01}, {"ExtractVolume", 0.},
    {"RecurLevel", 4.}, {"TargetError", 0.}, {"View", -1.}};
constexpr NumberOption kCutSphereNum[] = {
    {"Xc", 0.},         {"Yc", 0.},          {"Zc", 0.},   {"R", 0.25}, {"ExtractVolume", 0.},
    {"RecurLevel", 4.}, {"TargetError", 0.}, {"View", -1.}};
constexpr NumberOption kIsosurfaceNum[] = {
    {"Value", 0.}, {"ExtractVolume", 0.},  {"RecurLevel", 4.}, {"TargetError", 0.},
    {"View", -1.}, {"OtherTimeStep", -1.}, {"OtherView", -1.}};

constexpr StringOption kExpressionStr[] = {
    {"Expression0", ""}, {"Expression1", ""}, {"Expression2", ""},
    {"Expression3", ""}, {"Expression4", ""}, {"Expression5", ""},
    {"Expression6", ""}, {"Expression7", ""}, {"Expression8", ""}};
constexpr NumberOption kMathEvalNum[] = {{"TimeStep", -1.},          {"View", -1.},
                                         {"OtherTimeStep", -1.},     {"OtherView", -1.},
                                         {"ForceInterpolation", 0.}, {"PhysicalRegion", -1.}};
constexpr NumberOption kModifyComponentsNum[] = {{"TimeStep", -1.},
                                                 {"View", -1.},
                                                 {"OtherTimeStep", -1.},
                                                 {"OtherView", -1.},
                                                 {"ForceInterpolation", 0.}};
constexpr NumberOption kNewViewNum[] = {
    {"NumComp", 1.}, {"Value", 0.}, {"ViewTag", -1.}, {"PhysicalGroup", -1.}};
constexpr StringOption kNewViewStr[] = {{"Type", "NodeData"}};
constexpr NumberOption kIntegrateNum[] = {
    {"View", -1.}, {"OverTime", -1.}, {"Dimension", -1.}, {"Visible", 1.}};
constexpr NumberOption kCutGridNum[] = {
    {"X0", 0.},   {"Y0", 0.},          {"Z0", 0.},          {"X1", 1.},
    {"Y1", 0.},   {"Z1", 0.},          {"X2", 0.},          {"Y2", 1.},
    {"Z2", 0.},   {"NumPointsU", 20.}, {"NumPointsV", 20.}, {"ConnectPoints", 1.},
    {"View", -1.}};
constexpr NumberOption kCutBoxNum[] = {
    {"X0", 0.},          {"Y0", 0.},          {"Z0", 0.},          {"X1", 1.},
    {"Y1", 0.},          {"Z1", 0.},          {"X2", 0.},          {"Y2", 1.},
    {"Z2", 0.},          {"X3", 0.},          {"Y3", 0.},          {"Z3", 1.},
    {"NumPointsU", 20.}, {"NumPointsV", 20.}, {"NumPointsW", 20.}, {"ConnectPoints", 1.},
    {"Boundary", 1.},    {"View", -1.}};
constexpr NumberOption kCutParametricNum[] = {
    {"MinU", 0.},         {"MaxU", 2 * 3.1416}, {"NumPointsU", 180.},  {"MinV", 0.},
    {"MaxV", 2 * 3.1416}, {"NumPointsV", 180.}, {"ConnectPoints", 0.}, {"View", -1.}};
constexpr StringOption kCutParametricStr[] = {
    {"X", "2 * Cos(u) * Sin(v)"}, {"Y", "4 * Sin(u) * Sin(v)"}, {"Z", "0.1 + 0.5 * Cos(v)"}};
constexpr NumberOption kExtractElementsNum[] = {{"MinVal", 0.},     {"MaxVal", 0.},
                                                {"TimeStep", 0.},   {"Visible", 1.},
                                                {"Dimension", -1.}, {"View", -1.}};
constexpr NumberOption kMeshSubEntitiesNum[] = {{"InputDimension", 1.},
                                                {"InputPhysicalGroup", 1.},
                                                {"OuputDimension", 0.},
                                                {"OuputPhysicalGroup", 2000.}};
constexpr NumberOption kMeshVolumeNum[] = {{"PhysicalGroup", -1.}, {"Dimension", 3.}};
constexpr NumberOption kTriangulateNum[] = {{"Algorithm", 1.}, {"View", -1.}};
constexpr NumberOption kInvisibleNum[] = {{"DeleteElements", 1.}, {"ReverseElements", 0.}};
constexpr NumberOption kProbeNum[] = {{"X", 0.}, {"Y", 0.}, {"Z", 0.}, {"View", -1.}};
constexpr NumberOption kMinMaxNum[] = {
    {"View", -1.}, {"OverTime", 0.}, {"Argument", 0.}, {"Visible", 1.}};
constexpr NumberOption kSimplePartitionNum[] = {
    {"NumSlicesX", 4.}, {"NumSlicesY", 1.}, {"NumSlicesZ", 1.}, {"CreateTopology", 1.}};
constexpr StringOption kSimplePartitionStr[] = {
    {"MappingX", "t"}, {"MappingY", "t"}, {"MappingZ", "t"}};
constexpr NumberOption kSkinNum[] = {{"Visible", 1.}, {"FromMesh", 0.}, {"View", -1.}};
constexpr NumberOption kTransformNum[] = {{"A11", 1.},
                                          {"A12", 0.},
                                          {"A13", 0.},
                                          {"A21", 0.},
                                          {"A22", 1.},
                                          {"A23", 0.},
                                          {"A31", 0.},
                                          {"A32", 0.},
                                          {"A33", 1.},
                                          {"Tx", 0.},
                                          {"Ty", 0.},
                                          {"Tz", 0.},
                                          {"SwapOrientation", 0.},
                                          {"View", -1.}};
constexpr NumberOption kWarpNum[] = {
    {"Factor", 1.}, {"TimeStep", 0.}, {"SmoothingAngle", 180.}, {"View", -1.}, {"OtherView", -1.}};

// Default first expressions (the other eight are empty).
struct ExpressionDefault {
  const char* plugin;
  const char* expression0;
};
constexpr ExpressionDefault kExpression0[] = {{"MathEval", "Sqrt(v0^2+v1^2+v2^2)"},
                                              {"ModifyComponents", "v0 * Sin(x)"}};

// In alphabetical order (the order of the error naming them).
const PluginSpec kPlugins[] = {
    {"AnalyseMeshQuality", kAnalyseMeshQualityNum, {}, runAnalyseMeshQuality},
    {"Annotate", kAnnotateNum, kAnnotateStr, runAnnotate},
    {"Crack", kCrackNum, {}, runCrack},
    {"Curl", kViewOnlyNum, {}, runCurl},
    {"CutBox", kCutBoxNum, {}, runCutBox},
    {"CutGrid", kCutGridNum, {}, runCutGrid},
    {"CutParametric", kCutParametricNum, kCutParametricStr, runCutParametric},
    {"CutPlane", kCutPlaneNum, {}, runCutPlane},
    {"CutSphere", kCutSphereNum, {}, runCutSphere},
    {"Distance", kDistanceNum, {}, runDistance},
    {"Divergence", kViewOnlyNum, {}, runDivergence},
    {"Eigenvalues", kViewOnlyNum, {}, runEigenvalues},
    {"Eigenvectors", kEigenvectorsNum, {}, runEigenvectors},
    {"ExtractEdges", kExtractEdgesNum, {}, runExtractEdges},
    {"ExtractElements", kExtractElementsNum, {}, runExtractElements},
    {"GaussPoints", kGaussPointsNum, {}, runGaussPoints},
    {"Gradient", kViewOnlyNum, {}, runGradient},
    {"HarmonicToTime", kHarmonicToTimeNum, {}, runHarmonicToTime},
    {"Integrate", kIntegrateNum, {}, runIntegrate},
    {"Invisible", kInvisibleNum, {}, runInvisible},
    {"Isosurface", kIsosurfaceNum, {}, runIsosurface},
    {"Lambda2", kLambda2Num, {}, runLambda2},
    {"LongitudeLatitude", kViewOnlyNum, {}, runLongitudeLatitude},
    {"MathEval", kMathEvalNum, kExpressionStr, runMathEval},
    {"MeshSubEntities", kMeshSubEntitiesNum, {}, runMeshSubEntities},
    {"MeshVolume", kMeshVolumeNum, {}, runMeshVolume},
    {"MinMax", kMinMaxNum, {}, runMinMax},
    {"ModifyComponents", kModifyComponentsNum, kExpressionStr, runModifyComponents},
    {"ModulusPhase", kModulusPhaseNum, {}, runModulusPhase},
    {"NewView", kNewViewNum, kNewViewStr, runNewView},
    {"Particles", kParticlesNum, {}, runParticles},
    {"Probe", kProbeNum, {}, runProbe},
    {"Scal2Tens", kScal2TensNum, kNameNewViewStr, runScal2Tens},
    {"Scal2Vec", kScal2VecNum, kNameNewViewStr, runScal2Vec},
    {"SimplePartition", kSimplePartitionNum, kSimplePartitionStr, runSimplePartition},
    {"Skin", kSkinNum, {}, runSkin},
    {"Smooth", kViewOnlyNum, {}, runSmooth},
    {"SphericalRaise", kSphericalRaiseNum, {}, runSphericalRaise},
    {"StreamLines", kStreamLinesNum, {}, runStreamLines},
    {"Tetrahedralize", kViewOnlyNum, {}, runTetrahedralize},
    {"Transform", kTransformNum, {}, runTransform},
    {"Triangulate", kTriangulateNum, {}, runTriangulate},
    {"Warp", kWarpNum, {}, runWarp},
};

const PluginSpec& findSpec(const std::string& name) {
  for (const PluginSpec& p : kPlugins)
    if (name == p.name) return p;
  std::string known;
  for (const PluginSpec& p : kPlugins)
    known += fmt::format("{}{}", known.empty() ? "" : ", ", p.name);
  throw ScriptError(fmt::format("Unknown plugin '{}' (geovm has {})", name, known));
}

template <class Options>
std::string optionNames(const Options& opts) {
  std::string s;
  for (const auto& o : opts) s += fmt::format("{}{}", s.empty() ? "" : ", ", o.name);
  return s.empty() ? "none" : s;
}

}  // namespace

double PluginValues::number(std::string_view name) const {
  for (size_t i = 0; i < spec->numbers.size(); ++i)
    if (name == spec->numbers[i].name) return num[i];
  throw ScriptError(fmt::format("Plugin({}): no number option '{}'", spec->name, name));
}

int PluginValues::integer(std::string_view name) const {
  const double x = number(name);
  if (!(x > -2147483649.0 && x < 2147483648.0))  // NaN too
    throw ScriptError(fmt::format("Plugin({}): option {} = {:g} is not an integer of the int range",
                                  spec->name, name, x));
  return int(x);
}

const std::string& PluginValues::string(std::string_view name) const {
  for (size_t i = 0; i < spec->strings.size(); ++i)
    if (name == spec->strings[i].name) return str[i];
  throw ScriptError(fmt::format("Plugin({}): no string option '{}'", spec->name, name));
}

PluginValues& PluginState::values(const std::string& plugin) {
  const PluginSpec& spec = findSpec(plugin);
  auto [it, added] = values_.try_emplace(plugin);
  if (added) {
    it->second.spec = &spec;
    for (const NumberOption& o : spec.numbers) it->second.num.push_back(o.def);
    for (const StringOption& o : spec.strings) it->second.str.push_back(o.def);
    for (const ExpressionDefault& e : kExpression0)
      if (plugin == e.plugin) it->second.str[0] = e.expression0;
  }
  return it->second;
}

void PluginState::set(const std::string& plugin, const std::string& option, double num) {
  PluginValues& v = values(plugin);
  for (size_t i = 0; i < v.spec->numbers.size(); ++i)
    if (option == v.spec->numbers[i].name) {
      v.num[i] = num;
      return;
    }
  throw ScriptError(fmt::format("Unknown number option '{}' of Plugin({}) (its number options: {})",
                                option, plugin, optionNames(v.spec->numbers)));
}

void PluginState::set(const std::string& plugin, const std::string& option,
                      const std::string& str) {
  PluginValues& v = values(plugin);
  for (size_t i = 0; i < v.spec->strings.size(); ++i)
    if (option == v.spec->strings[i].name) {
      v.str[i] = str;
      return;
    }
  throw ScriptError(fmt::format("Unknown string option '{}' of Plugin({}) (its string options: {})",
                                option, plugin, optionNames(v.spec->strings)));
}

double PluginState::number(const std::string& plugin, const std::string& option) {
  return values(plugin).number(option);
}

void PluginState::run(const std::string& plugin, PluginHost& host) {
  PluginValues& v = values(plugin);
  host.info(fmt::format("Running Plugin({})...", plugin));
  try {
    v.spec->run(v, host);
  } catch (const DataError& e) {
    throw ScriptError(fmt::format("Plugin({}): {}", plugin, e.what()));
  }
  host.info(fmt::format("Done running Plugin({})", plugin));
}

int PluginState::GlibcRand::next() {
  if (i < 0) {  // seed 1, as a program that never calls srand
    r[0] = 1;
    for (int k = 1; k < 31; ++k) {
      long long x = (16807LL * int(r[k - 1])) % 2147483647LL;
      r[k] = unsigned(x < 0 ? x + 2147483647LL : x);
    }
    for (int k = 31; k < 34; ++k) r[k] = r[k - 31];
    i = 0;
    for (int k = 0; k < 310; ++k) next();
  }
  // the ring holds the last 34 words: r[i] is word n-34, so n-31 is r[(i+3)%34] and
  // n-3 is r[(i+31)%34]
  unsigned v = r[(i + 3) % 34] + r[(i + 31) % 34];
  r[i] = v;
  i = (i + 1) % 34;
  return int(v >> 1);
}

int pluginView(PluginHost& host, int index) {
  if (index < 0) index = host.numViews() - 1;
  if (index < 0 || index >= host.numViews()) {
    host.error(fmt::format("View[{}] does not exist", index));
    return -1;
  }
  return index;
}

std::shared_ptr<const ListData> shownListData(PluginHost& host, int index, bool visible) {
  ModelData* m = host.view(index).model();
  if (!m || !visible) return host.listData(index);
  return m->toList(host.mesh(),
                   [&](const mesh::MeshEntity& e) { return host.entityVisible(e.dim, e.tag); });
}

}  // namespace geovm::post
