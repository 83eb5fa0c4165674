// The keyword table: every reserved word of the .geo language with the grammar token
// it lexes to and its canonical spelling. Sorted by spelling (byte order) for binary
// search; tests/lang checks the order. Words not listed are identifiers. Predefined
// names (Pi, newp, Today, ...) are identifiers too: the compiler resolves them.
#include <algorithm>
#include <cstring>
#include <span>

#include "lang/grammar.h"
#include "lang/lexer.h"

namespace geovm::lang {
namespace {

// clang-format off
const Keyword kKeywords[] = {
    {"Abort", TK_ABORT, "Abort"},
    {"Abs", TK_FUNC, "Abs"},
    {"AbsolutePath", TK_FUNC, "AbsolutePath"},
    {"Acos", TK_FUNC, "Acos"},
    {"AdaptMesh", TK_SIMPLECMD, "AdaptMesh"},
    {"Affine", TK_VALUECMD, "Affine"},
    {"Alias", TK_SIMPLECMD, "Alias"},
    {"AliasWithOptions", TK_SIMPLECMD, "AliasWithOptions"},
    {"ArcCos", TK_FUNC, "Acos"},
    {"ArcSin", TK_FUNC, "Asin"},
    {"ArcTan", TK_FUNC, "Atan"},
    {"ArcTan2", TK_FUNC, "Atan2"},
    {"Asin", TK_FUNC, "Asin"},
    {"Atan", TK_FUNC, "Atan"},
    {"Atan2", TK_FUNC, "Atan2"},
    {"BSpline", TK_DEFWORD, "BSpline"},
    {"Background", TK_BACKGROUND, "Background"},
    {"Beta", TK_USINGWORD, "Beta"},
    {"Betti", TK_SIMPLECMD, "Betti"},
    {"Bezier", TK_DEFWORD, "Bezier"},
    {"Block", TK_DEFWORD, "Box"},
    {"BooleanCoherence", TK_VALUECMD, "BooleanFragments"},
    {"BooleanCommon", TK_VALUECMD, "BooleanIntersection"},
    {"BooleanCut", TK_VALUECMD, "BooleanDifference"},
    {"BooleanDifference", TK_VALUECMD, "BooleanDifference"},
    {"BooleanFragments", TK_VALUECMD, "BooleanFragments"},
    {"BooleanFuse", TK_VALUECMD, "BooleanUnion"},
    {"BooleanIntersection", TK_VALUECMD, "BooleanIntersection"},
    {"BooleanSection", TK_VALUECMD, "BooleanSection"},
    {"BooleanUnion", TK_VALUECMD, "BooleanUnion"},
    {"Boundary", TK_VALUECMD, "Boundary"},
    {"BoundingBox", TK_BOUNDINGBOX, "BoundingBox"},
    {"Box", TK_DEFWORD, "Box"},
    {"Bump", TK_USINGWORD, "Bump"},
    {"Call", TK_CALL, "Call"},
    {"Catenary", TK_FUNC, "Catenary"},
    {"CatmullRom", TK_DEFWORD, "Spline"},
    {"Ceil", TK_FUNC, "Ceil"},
    {"CenterOfMass", TK_MASSWORD, "CenterOfMass"},
    {"Chamfer", TK_VALUECMD, "Chamfer"},
    {"Characteristic", TK_CHARACTERISTIC, "Characteristic"},
    {"Circle", TK_DEFWORD, "Circle"},
    {"ClassifySurfaces", TK_SIMPLECMD, "ClassifySurfaces"},
    {"Coherence", TK_SIMPLECMD, "Coherence"},
    {"Cohomology", TK_SIMPLECMD, "Cohomology"},
    {"Color", TK_COLOR, "Color"},
    {"Combine", TK_SIMPLECMD, "Combine"},
    {"CombinedBoundary", TK_VALUECMD, "CombinedBoundary"},
    {"Compound", TK_COMPOUND, "Compound"},
    {"Cone", TK_DEFWORD, "Cone"},
    {"Coordinates", TK_SIMPLECMD, "Coordinates"},
    {"CopyOptions", TK_SIMPLECMD, "CopyOptions"},
    {"Cos", TK_FUNC, "Cos"},
    {"Cosh", TK_FUNC, "Cosh"},
    {"CreateDir", TK_SIMPLECMD, "CreateDir"},
    {"CreateGeometry", TK_BLOCKCMD, "CreateGeometry"},
    {"CreateTopology", TK_SIMPLECMD, "CreateTopology"},
    {"Curve", TK_ENT, "Curve"},
    {"Cylinder", TK_DEFWORD, "Cylinder"},
    {"DefineConstant", TK_DEFINECONSTANT, "DefineConstant"},
    {"DefineNumber", TK_DEFINENUMBER, "DefineNumber"},
    {"DefineString", TK_DEFINESTRING, "DefineString"},
    {"Degenerated", TK_MESHCMD, "Degenerated"},
    {"Delete", TK_DELETE, "Delete"},
    {"Dilate", TK_VALUECMD, "Dilate"},
    {"DimNameSpace", TK_FUNC, "DimNameSpace"},
    {"DirName", TK_FUNC, "DirName"},
    {"Disk", TK_DEFWORD, "Disk"},
    {"Draw", TK_SIMPLECMD, "Draw"},
    {"Duplicata", TK_DUPLICATA, "Duplicata"},
    {"Ellipse", TK_DEFWORD, "Ellipse"},
    {"Ellipsis", TK_DEFWORD, "Ellipse"},
    {"Ellipsoid", TK_DEFWORD, "Ellipsoid"},
    {"Else", TK_ELSE, "Else"},
    {"ElseIf", TK_ELSEIF, "ElseIf"},
    {"EndFor", TK_ENDFOR, "EndFor"},
    {"EndIf", TK_ENDIF, "EndIf"},
    {"Error", TK_PRINTCMD, "Error"},
    {"Euclidian", TK_SIMPLECMD, "Euclidian"},
    {"Exists", TK_FUNC, "Exists"},
    {"Exit", TK_EXIT, "Exit"},
    {"Exp", TK_FUNC, "Exp"},
    {"Extrude", TK_VALUECMD, "Extrude"},
    {"Fabs", TK_FUNC, "Fabs"},
    {"Field", TK_FIELD, "Field"},
    {"FileExists", TK_FUNC, "FileExists"},
    {"Fillet", TK_VALUECMD, "Fillet"},
    {"Find", TK_FUNC, "Find"},
    {"FixRelativePath", TK_FUNC, "FixRelativePath"},
    {"Floor", TK_FUNC, "Floor"},
    {"Fmod", TK_FUNC, "Fmod"},
    {"For", TK_FOR, "For"},
    {"Function", TK_MACRO, "Function"},
    {"GetEnv", TK_FUNC, "GetEnv"},
    {"GetForced", TK_FUNC, "GetForced"},
    {"GetForcedStr", TK_FUNC, "GetForcedStr"},
    {"GetNumber", TK_FUNC, "GetNumber"},
    {"GetString", TK_FUNC, "GetString"},
    {"GetStringValue", TK_FUNC, "GetStringValue"},
    {"GetValue", TK_FUNC, "GetValue"},
    {"HealShapes", TK_SIMPLECMD, "HealShapes"},
    {"Hide", TK_BLOCKCMD, "Hide"},
    {"Hole", TK_HOLE, "Hole"},
    {"Homology", TK_SIMPLECMD, "Homology"},
    {"Hypot", TK_FUNC, "Hypot"},
    {"If", TK_IF, "If"},
    {"In", TK_IN, "In"},
    {"Include", TK_INCLUDE, "Include"},
    {"Intersect", TK_VALUECMD, "Intersect"},
    {"Layers", TK_LAYERS, "Layers"},
    {"LinSpace", TK_FUNC, "LinSpace"},
    {"Line", TK_ENT, "Curve"},
    {"List", TK_FUNC, "List"},
    {"ListFromFile", TK_FUNC, "ListFromFile"},
    {"Log", TK_FUNC, "Log"},
    {"Log10", TK_FUNC, "Log10"},
    {"LogSpace", TK_FUNC, "LogSpace"},
    {"Loop", TK_LOOP, "Loop"},
    {"LowerCase", TK_FUNC, "LowerCase"},
    {"LowerCaseIn", TK_FUNC, "LowerCaseIn"},
    {"Macro", TK_MACRO, "Macro"},
    {"Mass", TK_MASSWORD, "Mass"},
    {"MatrixOfInertia", TK_MASSWORD, "MatrixOfInertia"},
    {"Max", TK_FUNC, "Max"},
    {"Merge", TK_SIMPLECMD, "Merge"},
    {"MergeWithBoundingBox", TK_SIMPLECMD, "MergeWithBoundingBox"},
    {"Mesh", TK_MESH, "Mesh"},
    {"MeshAlgorithm", TK_MESHCMD, "MeshAlgorithm"},
    {"MeshSize", TK_MESHCMD, "MeshSize"},
    {"MeshSizeFromBoundary", TK_MESHCMD, "MeshSizeFromBoundary"},
    {"Min", TK_FUNC, "Min"},
    {"Modulo", TK_FUNC, "Modulo"},
    {"N2S", TK_FUNC, "NameToString"},
    {"NameStruct", TK_FUNC, "NameStruct"},
    {"NameToString", TK_FUNC, "NameToString"},
    {"NewModel", TK_SIMPLECMD, "NewModel"},
    {"NonBlockingSystemCall", TK_SIMPLECMD, "NonBlockingSystemCall"},
    {"Nurbs", TK_DEFWORD, "Nurbs"},
    {"OnelabRun", TK_CALLCMD, "OnelabRun"},
    {"OptimizeMesh", TK_SIMPLECMD, "OptimizeMesh"},
    {"Parametric", TK_PARAMETRIC, "Parametric"},
    {"Parent", TK_MASSWORD, "Parent"},
    {"PartitionMesh", TK_SIMPLECMD, "PartitionMesh"},
    {"Periodic", TK_MESHCMD, "Periodic"},
    {"Physical", TK_PHYSICAL, "Physical"},
    {"Plane", TK_PLANE, "Plane"},
    {"Plugin", TK_PLUGIN, "Plugin"},
    {"Point", TK_ENT, "Point"},
    {"PointsOf", TK_VALUECMD, "PointsOf"},
    {"PolarSphere", TK_POLARSPHERE, "PolarSphere"},
    {"Power", TK_USINGWORD, "Power"},
    {"Print", TK_SIMPLECMD, "Print"},
    {"Printf", TK_PRINTCMD, "Printf"},
    {"Progression", TK_USINGWORD, "Progression"},
    {"QuadTriAddVerts", TK_QUADTRI, "QuadTriAddVerts"},
    {"QuadTriNoNewVerts", TK_QUADTRI, "QuadTriNoNewVerts"},
    {"QuadtriAddVerts", TK_QUADTRI, "QuadTriAddVerts"},
    {"QuadtriNoNewVerts", TK_QUADTRI, "QuadTriNoNewVerts"},
    {"Rand", TK_FUNC, "Rand"},
    {"RecombLaterals", TK_RECOMBLATERALS, "RecombLaterals"},
    {"Recombine", TK_RECOMBINE, "Recombine"},
    {"RecombineMesh", TK_SIMPLECMD, "RecombineMesh"},
    {"Recomblaterals", TK_RECOMBLATERALS, "RecombLaterals"},
    {"Rectangle", TK_DEFWORD, "Rectangle"},
    {"Recursive", TK_RECURSIVE, "Recursive"},
    {"RefineMesh", TK_SIMPLECMD, "RefineMesh"},
    {"RelocateMesh", TK_MESHCMD, "RelocateMesh"},
    {"RenumberMeshElements", TK_SIMPLECMD, "RenumberMeshElements"},
    {"RenumberMeshNodes", TK_SIMPLECMD, "RenumberMeshNodes"},
    {"ReorientMesh", TK_MESHCMD, "ReorientMesh"},
    {"Return", TK_RETURN, "Return"},
    {"Reverse", TK_MESHCMD, "ReverseMesh"},
    {"ReverseMesh", TK_MESHCMD, "ReverseMesh"},
    {"Rotate", TK_VALUECMD, "Rotate"},
    {"Round", TK_FUNC, "Round"},
    {"Ruled", TK_RULED, "Ruled"},
    {"S2N", TK_FUNC, "StringToName"},
    {"Save", TK_SIMPLECMD, "Save"},
    {"ScaleLastLayer", TK_SCALELASTLAYER, "ScaleLastLayer"},
    {"SetChanged", TK_SIMPLECMD, "SetChanged"},
    {"SetCurrentWindow", TK_SIMPLECMD, "SetCurrentWindow"},
    {"SetFactory", TK_CALLCMD, "SetFactory"},
    {"SetMaxTag", TK_MESHCMD, "SetMaxTag"},
    {"SetName", TK_SIMPLECMD, "SetName"},
    {"SetNumber", TK_CALLCMD, "SetNumber"},
    {"SetOrder", TK_SIMPLECMD, "SetOrder"},
    {"SetPartition", TK_CALLCMD, "SetPartition"},
    {"SetString", TK_CALLCMD, "SetString"},
    {"SetTag", TK_CALLCMD, "SetTag"},
    {"Sewing", TK_SEWING, "Sewing"},
    {"ShapeFromFile", TK_VALUECMD, "ShapeFromFile"},
    {"Show", TK_BLOCKCMD, "Show"},
    {"Sin", TK_FUNC, "Sin"},
    {"Sinh", TK_FUNC, "Sinh"},
    {"Sleep", TK_SIMPLECMD, "Sleep"},
    {"Smoother", TK_MESHCMD, "Smoother"},
    {"Sphere", TK_SPHERE, "Sphere"},
    {"Spline", TK_DEFWORD, "Spline"},
    {"Split", TK_VALUECMD, "Split"},
    {"SplitCurrentWindowHorizontal", TK_SIMPLECMD, "SplitCurrentWindowHorizontal"},
    {"SplitCurrentWindowVertical", TK_SIMPLECMD, "SplitCurrentWindowVertical"},
    {"Sprintf", TK_FUNC, "Sprintf"},
    {"Sqrt", TK_FUNC, "Sqrt"},
    {"Str", TK_FUNC, "Str"},
    {"StrCat", TK_FUNC, "StrCat"},
    {"StrChoice", TK_FUNC, "StrChoice"},
    {"StrCmp", TK_FUNC, "StrCmp"},
    {"StrFind", TK_FUNC, "StrFind"},
    {"StrLen", TK_FUNC, "StrLen"},
    {"StrPrefix", TK_FUNC, "StrPrefix"},
    {"StrRelative", TK_FUNC, "StrRelative"},
    {"StrReplace", TK_FUNC, "StrReplace"},
    {"StrSub", TK_FUNC, "StrSub"},
    {"StringToName", TK_FUNC, "StringToName"},
    {"Struct", TK_STRUCT, "Struct"},
    {"Surface", TK_ENT, "Surface"},
    {"Symmetry", TK_VALUECMD, "Symmetry"},
    {"SyncModel", TK_SIMPLECMD, "SyncModel"},
    {"SystemCall", TK_SIMPLECMD, "SystemCall"},
    {"Tan", TK_FUNC, "Tan"},
    {"Tanh", TK_FUNC, "Tanh"},
    {"TextAttributes", TK_FUNC, "TextAttributes"},
    {"ThickSolid", TK_DEFWORD, "ThickSolid"},
    {"ThruSections", TK_DEFWORD, "ThruSections"},
    {"Torus", TK_DEFWORD, "Torus"},
    {"TransfQuadTri", TK_MESHCMD, "TransfQuadTri"},
    {"TransfQuadtri", TK_MESHCMD, "TransfQuadTri"},
    {"Transfinite", TK_MESHCMD, "Transfinite"},
    {"TransformMesh", TK_SIMPLECMD, "TransformMesh"},
    {"Translate", TK_VALUECMD, "Translate"},
    {"UndefineConstant", TK_UNDEFINECONSTANT, "UndefineConstant"},
    {"Unique", TK_FUNC, "Unique"},
    {"UnpartitionMesh", TK_SIMPLECMD, "UnpartitionMesh"},
    {"UnsplitWindow", TK_SIMPLECMD, "UnsplitWindow"},
    {"UpperCase", TK_FUNC, "UpperCase"},
    {"Using", TK_USING, "Using"},
    {"View", TK_VIEW, "View"},
    {"Volume", TK_ENT, "Volume"},
    {"Warning", TK_PRINTCMD, "Warning"},
    {"Wedge", TK_DEFWORD, "Wedge"},
    {"Wire", TK_DEFWORD, "Wire"},
};
// clang-format on

// The table again as an open-addressing hash (FNV-1a, linear probing) of indices + 1,
// and the canonical spellings as views: built once, they make the lexer's look-up of
// every word a hash and one comparison.
struct KeywordIndex {
  static constexpr size_t kSlots = 1024;  // a power of two, about 4 times the table
  uint16_t slot[kSlots] = {};
  std::string_view canonical[std::size(kKeywords)];

  static uint32_t hash(std::string_view w) {
    uint32_t h = 2166136261u;
    for (char c : w) h = (h ^ uint8_t(c)) * 16777619u;
    return h;
  }
  KeywordIndex() {
    for (size_t i = 0; i < std::size(kKeywords); ++i) {
      size_t j = hash(kKeywords[i].spelling) & (kSlots - 1);
      while (slot[j]) j = (j + 1) & (kSlots - 1);
      slot[j] = uint16_t(i + 1);
      canonical[i] = kKeywords[i].canonical;
    }
  }
};
const KeywordIndex& keywordIndex() {
  static const KeywordIndex index;
  return index;
}

}  // namespace

const Keyword* findKeyword(std::string_view word) {
  const KeywordIndex& x = keywordIndex();
  for (size_t j = KeywordIndex::hash(word) & (KeywordIndex::kSlots - 1); x.slot[j];
       j = (j + 1) & (KeywordIndex::kSlots - 1)) {
    const Keyword& k = kKeywords[x.slot[j] - 1];
    if (word == k.spelling) return &k;
  }
  return nullptr;
}

std::string_view Token::canonical() const {
  return keyword ? keywordIndex().canonical[keyword - 1] : view();
}

std::span<const Keyword> keywordTable() { return kKeywords; }

}  // namespace geovm::lang
