// The mesh size field types with Gmsh's option names, kinds and defaults (including the
// deprecated spellings older scripts use), and the checked setting of options.
#include <fmt/format.h>

#include <algorithm>

#include "common/source_loc.h"
#include "mesh/fields/field.h"

namespace geovm::mesh {
namespace {

using T = FieldOptionType;
constexpr double M = kNoSize;

// clang-format off
constexpr FieldOptionSpec kBox[] = {
    {"VIn", T::Number, M},       {"VOut", T::Number, M},      {"XMin", T::Number, 0},
    {"XMax", T::Number, 0},      {"YMin", T::Number, 0},      {"YMax", T::Number, 0},
    {"ZMin", T::Number, 0},      {"ZMax", T::Number, 0},      {"Thickness", T::Number, 0}};
constexpr FieldOptionSpec kBall[] = {
    {"VIn", T::Number, M},     {"VOut", T::Number, M},   {"XCenter", T::Number, 0}, {"YCenter", T::Number, 0},
    {"ZCenter", T::Number, 0}, {"Radius", T::Number, 0}, {"Thickness", T::Number, 0}};
constexpr FieldOptionSpec kCylinder[] = {
    {"VIn", T::Number, M},     {"VOut", T::Number, M},   {"XCenter", T::Number, 0},
    {"YCenter", T::Number, 0}, {"ZCenter", T::Number, 0}, {"XAxis", T::Number, 0},
    {"YAxis", T::Number, 0},   {"ZAxis", T::Number, 1},   {"Radius", T::Number, 0}};
constexpr FieldOptionSpec kFrustum[] = {
    {"X1", T::Number, 0},        {"Y1", T::Number, 0},         {"Z1", T::Number, 1},
    {"X2", T::Number, 0},        {"Y2", T::Number, 0},         {"Z2", T::Number, 0},
    {"InnerR1", T::Number, 0},   {"OuterR1", T::Number, 1},    {"InnerR2", T::Number, 0},
    {"OuterR2", T::Number, 1},   {"InnerV1", T::Number, 0.1},  {"OuterV1", T::Number, 1},
    {"InnerV2", T::Number, 0.1}, {"OuterV2", T::Number, 1},
    {"R1_inner", T::Number, 0, "", "InnerR1"}, {"R1_outer", T::Number, 0, "", "OuterR1"},
    {"R2_inner", T::Number, 0, "", "InnerR2"}, {"R2_outer", T::Number, 0, "", "OuterR2"},
    {"V1_inner", T::Number, 0, "", "InnerV1"}, {"V1_outer", T::Number, 0, "", "OuterV1"},
    {"V2_inner", T::Number, 0, "", "InnerV2"}, {"V2_outer", T::Number, 0, "", "OuterV2"}};
constexpr FieldOptionSpec kThreshold[] = {
    {"InField", T::Integer, 0},  {"DistMin", T::Number, 1},      {"DistMax", T::Number, 10},
    {"SizeMin", T::Number, 0.1}, {"SizeMax", T::Number, 1},      {"Sigmoid", T::Boolean, 0},
    {"StopAtDistMax", T::Boolean, 0},
    {"IField", T::Integer, 0, "", "InField"}, {"LcMin", T::Number, 0, "", "SizeMin"},
    {"LcMax", T::Number, 0, "", "SizeMax"}};
// Gradient, Curvature, MaxEigenHessian, Laplacian and Mean: a field and a step.
constexpr FieldOptionSpec kDifferential[] = {
    {"InField", T::Integer, 1}, {"Delta", T::Number, 0, "", nullptr, true},
    {"IField", T::Integer, 0, "", "InField"}};
constexpr FieldOptionSpec kGradient[] = {
    {"InField", T::Integer, 1}, {"Kind", T::Integer, 3}, {"Delta", T::Number, 0, "", nullptr, true},
    {"IField", T::Integer, 0, "", "InField"}};
constexpr FieldOptionSpec kMathEval[] = {{"F", T::String, 0, "F2 + Sin(z)"}};
constexpr FieldOptionSpec kMathEvalAniso[] = {
    {"M11", T::String, 0, "F2 + Sin(z)"}, {"M22", T::String, 0, "F2 + Sin(z)"},
    {"M33", T::String, 0, "F2 + Sin(z)"}, {"M12", T::String, 0, "F2 + Sin(z)"},
    {"M13", T::String, 0, "F2 + Sin(z)"}, {"M23", T::String, 0, "F2 + Sin(z)"},
    {"m11", T::String, 0, "", "M11"},     {"m22", T::String, 0, "", "M22"},
    {"m33", T::String, 0, "", "M33"},     {"m12", T::String, 0, "", "M12"},
    {"m13", T::String, 0, "", "M13"},     {"m23", T::String, 0, "", "M23"}};
constexpr FieldOptionSpec kParam[] = {
    {"InField", T::Integer, 1}, {"FX", T::String, 0, ""}, {"FY", T::String, 0, ""},
    {"FZ", T::String, 0, ""},   {"IField", T::Integer, 0, "", "InField"}};
constexpr FieldOptionSpec kFieldsList[] = {{"FieldsList", T::List}};
constexpr FieldOptionSpec kRestrict[] = {
    {"InField", T::Integer, 1},     {"PointsList", T::List},          {"CurvesList", T::List},
    {"SurfacesList", T::List},      {"VolumesList", T::List},         {"IncludeBoundary", T::Boolean, 1},
    {"IncludeEmbedded", T::Boolean, 1},
    {"IField", T::Integer, 0, "", "InField"}, {"VerticesList", T::List, 0, "", "PointsList"},
    {"EdgesList", T::List, 0, "", "CurvesList"}, {"FacesList", T::List, 0, "", "SurfacesList"},
    {"RegionsList", T::List, 0, "", "VolumesList"}};
constexpr FieldOptionSpec kConstant[] = {
    {"VIn", T::Number, M},          {"VOut", T::Number, M},          {"PointsList", T::List},
    {"CurvesList", T::List},        {"SurfacesList", T::List},       {"VolumesList", T::List},
    {"IncludeBoundary", T::Boolean, 1}, {"IncludeEmbedded", T::Boolean, 1}};
constexpr FieldOptionSpec kDistance[] = {
    {"PointsList", T::List},    {"CurvesList", T::List},   {"SurfacesList", T::List},
    {"Sampling", T::Integer, 20},
    {"NodesList", T::List, 0, "", "PointsList"},   {"EdgesList", T::List, 0, "", "CurvesList"},
    {"NNodesByEdge", T::Integer, 0, "", "Sampling"}, {"FacesList", T::List, 0, "", "SurfacesList"},
    {"NumPointsPerCurve", T::Integer, 0, "", "Sampling"},
    {"FieldX", T::Integer, -1}, {"FieldY", T::Integer, -1}, {"FieldZ", T::Integer, -1}};
constexpr FieldOptionSpec kAttractorAniso[] = {
    {"CurvesList", T::List},           {"Sampling", T::Integer, 20},      {"DistMin", T::Number, 0.1},
    {"DistMax", T::Number, 0.5},       {"SizeMinTangent", T::Number, 0.5}, {"SizeMaxTangent", T::Number, 0.5},
    {"SizeMinNormal", T::Number, 0.05}, {"SizeMaxNormal", T::Number, 0.5},
    {"EdgesList", T::List, 0, "", "CurvesList"}, {"NNodesByEdge", T::Integer, 0, "", "Sampling"},
    {"NumPointsPerCurve", T::Integer, 0, "", "Sampling"}, {"dMin", T::Number, 0, "", "DistMin"},
    {"dMax", T::Number, 0, "", "DistMax"}, {"lMinTangent", T::Number, 0, "", "SizeMinTangent"},
    {"lMaxTangent", T::Number, 0, "", "SizeMaxTangent"}, {"lMinNormal", T::Number, 0, "", "SizeMinNormal"},
    {"lMaxNormal", T::Number, 0, "", "SizeMaxNormal"}};
constexpr FieldOptionSpec kExtend[] = {
    {"SurfacesList", T::List}, {"VolumesList", T::List}, {"SizeMax", T::Number, M},
    {"Ratio", T::Number, 1.2}, {"IncludeEmbedded", T::Boolean, 1}};
constexpr FieldOptionSpec kLonLat[] = {
    {"InField", T::Integer, 1}, {"FromStereo", T::Integer, 0}, {"RadiusStereo", T::Number, 6371e3},
    {"IField", T::Integer, 0, "", "InField"}};
constexpr FieldOptionSpec kOctree[] = {{"InField", T::Integer, 1}};
constexpr FieldOptionSpec kPostView[] = {
    {"ViewIndex", T::Integer, 0}, {"ViewTag", T::Integer, -1}, {"CropNegativeValues", T::Boolean, 1},
    {"UseClosest", T::Boolean, 1}, {"IView", T::Integer, 0, "", "ViewIndex"}};
constexpr FieldOptionSpec kStructured[] = {
    {"FileName", T::Path, 0, ""}, {"TextFormat", T::Boolean, 0}, {"SetOutsideValue", T::Boolean, 0},
    {"OutsideValue", T::Number, M}};
constexpr FieldOptionSpec kExternal[] = {{"CommandLine", T::String, 0, ""}};
constexpr FieldOptionSpec kAutomatic[] = {
    {"NumPointsPerCurve", T::Integer, 0}, {"nPointsPerCircle", T::Integer, 20}, {"nPointsPerGap", T::Integer, 0},
    {"hBulk", T::Number, -1}, {"hMax", T::Number, -1}, {"hMin", T::Number, -1}, {"gradation", T::Number, 1.1},
    {"p4estFileToLoad", T::String, 0, ""}};
constexpr FieldOptionSpec kBoundaryLayer[] = {
    {"CurvesList", T::List},          {"FanPointsList", T::List},     {"FanPointsSizesList", T::List},
    {"PointsList", T::List},          {"Size", T::Number, 0.1},       {"SizesList", T::NumberList},
    {"Ratio", T::Number, 1.1},        {"SizeFar", T::Number, 1},      {"Thickness", T::Number, 0.01},
    {"Quads", T::Integer, 0},         {"IntersectMetrics", T::Integer, 0}, {"AnisoMax", T::Number, 1e10},
    {"BetaLaw", T::Integer, 0},       {"Beta", T::Number, 1.01},      {"NbLayers", T::Integer, 10},
    {"ExcludedSurfacesList", T::List},
    {"EdgesList", T::List, 0, "", "CurvesList"}, {"FanNodesList", T::List, 0, "", "FanPointsList"},
    {"NodesList", T::List, 0, "", "PointsList"}, {"hwall_n", T::Number, 0, "", "Size"},
    {"hwall_n_nodes", T::NumberList, 0, "", "SizesList"}, {"ratio", T::Number, 0, "", "Ratio"},
    {"hfar", T::Number, 0, "", "SizeFar"}, {"thickness", T::Number, 0, "", "Thickness"},
    {"ExcludedFaceList", T::List, 0, "", "ExcludedSurfacesList"}};

const FieldTypeSpec kTypes[] = {
    {"Attractor", kDistance},
    {"AttractorAnisoCurve", kAttractorAniso},
    {"AutomaticMeshSizeField", kAutomatic, "the AutomaticMeshSizeField type is not implemented yet"},
    {"Ball", kBall},
    {"BoundaryLayer", kBoundaryLayer},
    {"Box", kBox},
    {"Constant", kConstant},
    {"Curvature", kDifferential},
    {"Cylinder", kCylinder},
    {"Distance", kDistance},
    {"Extend", kExtend},
    {"ExternalProcess", kExternal, "the ExternalProcess type (a size from another program) is not implemented"},
    {"Frustum", kFrustum},
    {"Gradient", kGradient},
    {"IntersectAniso", kFieldsList},
    {"Laplacian", kDifferential},
    {"LonLat", kLonLat},
    {"MathEval", kMathEval},
    {"MathEvalAniso", kMathEvalAniso},
    {"Max", kFieldsList},
    {"MaxEigenHessian", kDifferential},
    {"Mean", kDifferential},
    {"Min", kFieldsList},
    {"MinAniso", kFieldsList},
    {"Octree", kOctree},
    {"Param", kParam},
    {"PostView", kPostView},
    {"Restrict", kRestrict},
    {"Structured", kStructured},
    {"Threshold", kThreshold},
};
// clang-format on

const char* kindName(FieldOptionType t) {
  switch (t) {
    case T::Integer:
    case T::Number:
    case T::Boolean: return "a number";
    case T::List:
    case T::NumberList: return "a list of numbers";
    default: return "a string";
  }
}

const char* valueName(const FieldValue& v) {
  return std::holds_alternative<double>(v)        ? "a number"
         : std::holds_alternative<std::string>(v) ? "a string"
                                                  : "a list";
}

// The option's spec (canonical, after following a deprecated spelling), or an error.
const FieldOptionSpec& optionSpec(const FieldTypeSpec& type, std::string_view name, int tag) {
  for (const FieldOptionSpec& o : type.options) {
    if (name != o.name) continue;
    if (!o.canonical) return o;
    for (const FieldOptionSpec& c : type.options)
      if (std::string_view(c.name) == o.canonical) return c;
  }
  std::string names;
  for (const FieldOptionSpec& o : type.options)
    if (!o.canonical) names += std::string(names.empty() ? "" : ", ") + o.name;
  throw ScriptError(fmt::format("Field {} of type {} has no option '{}' (its options: {})", tag,
                                type.name, name, names));
}

}  // namespace

const FieldTypeSpec* findFieldType(std::string_view name) {
  // Gmsh 4.8.4's .geo_unrolled files name Distance fields so (its getName()); geovm reads
  // them back (gmsh 4.8.4 itself does not).
  if (name == "DistanceField") name = "Distance";
  for (const FieldTypeSpec& t : kTypes)
    if (name == t.name) return &t;
  return nullptr;
}

std::string fieldTypeNames() {
  std::string s;
  for (const FieldTypeSpec& t : kTypes) s += std::string(s.empty() ? "" : ", ") + t.name;
  return s;
}

void FieldDefinition::set(std::string_view name, const FieldValue& value, int tag) {
  const FieldOptionSpec& o = optionSpec(*type, name, tag);
  FieldValue v = value;
  const bool numeric = o.type == T::Integer || o.type == T::Number || o.type == T::Boolean;
  const bool list = o.type == T::List || o.type == T::NumberList;
  if (numeric) {
    if (auto* l = std::get_if<std::vector<double>>(&v); l && l->size() == 1) {
      const double x = (*l)[0];  // copied before v changes alternative
      v = x;
    }
  } else if (list) {
    if (auto* d = std::get_if<double>(&v)) {
      const double x = *d;
      v = std::vector<double>{x};
    }
  }
  const bool ok = numeric ? std::holds_alternative<double>(v)
                  : list  ? std::holds_alternative<std::vector<double>>(v)
                          : std::holds_alternative<std::string>(v);
  if (!ok)
    throw ScriptError(fmt::format("Field {} ({}): option '{}' needs {}, not {}", tag, type->name,
                                  name, kindName(o.type), valueName(value)));
  options[o.name] = std::move(v);
}

FieldValue FieldDefinition::get(std::string_view name, int tag) const {
  const FieldOptionSpec& o = optionSpec(*type, name, tag);
  auto it = options.find(o.name);
  if (it != options.end()) return it->second;
  switch (o.type) {
    case T::List:
    case T::NumberList: return std::vector<double>{};
    case T::String:
    case T::Path: return std::string(o.text);
    default: return o.number;
  }
}

}  // namespace geovm::mesh
