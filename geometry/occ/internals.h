// The OCCT side of the OpenCASCADE kernel (geometry/occ/kernel.h): the tag <-> shape
// maps of each dimension and the binding rules shared by the kernel's source files.
// Only geometry/occ/*.cpp include this header.
#pragma once
#include <fmt/format.h>
#include <BRep_Tool.hxx>
#include <NCollection_DataMap.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_DataMapOfIntegerShape.hxx>
#include <TopTools_DataMapOfShapeInteger.hxx>
#include <TopTools_ShapeMapHasher.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shape.hxx>

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "common/source_loc.h"
#include "geometry/occ/kernel.h"

namespace geovm::geo::occ {

// Dimensions -2 (shells) and -1 (wires) to 3 (solids) are slots 0..5.
inline int slot(int dim) { return dim + 2; }
// The OCCT shape type of a dimension.
TopAbs_ShapeEnum shapeType(int dim);
const char* dimWord(int dim);  // "point", "curve", ..., "surface loop"

struct Kernel::Impl {
  TopTools_DataMapOfIntegerShape tagShape[6];
  TopTools_DataMapOfShapeInteger shapeTag[6];
  int maxTag[6] = {0, 0, 0, 0, 0, 0};
  // Entities a boolean is keeping (OCCBooleanPreserveNumbering): never unbound.
  std::set<std::pair<int, int>> toPreserve;
  // Prescribed mesh sizes of points (the 4th coordinate of Point).
  NCollection_DataMap<TopoDS_Shape, double, TopTools_ShapeMapHasher> meshSize;
  std::vector<std::pair<DimTag, std::string>> names;
  // A layered extrusion's record on a swept shape (Gmsh's extrusion attributes): how the
  // mesh of `shape` (dimension dim) comes from that of `source` (dimension sourceDim).
  // Found again after later operations by the shape or, failing that, its box (within
  // `tolerance`, Geometry.Tolerance when it was made).
  struct ExtrudeRecord {
    int dim = 0;
    TopoDS_Shape shape;
    ExtrusionInfo info;  // mode, transform, layers (its source tag set when synchronising)
    int sourceDim = 0;
    TopoDS_Shape source;
    double tolerance = 1e-8;
  };
  std::vector<ExtrudeRecord> extrudeRecords;
  // The records found for the bound entities, by (dim, tag), at the last synchronize().
  std::map<std::pair<int, int>, ExtrusionInfo> extrusions;

  bool isBound(int dim, int tag) const { return tagShape[slot(dim)].IsBound(tag); }
  bool isBound(int dim, const TopoDS_Shape& s) const { return shapeTag[slot(dim)].IsBound(s); }
  const TopoDS_Shape& find(int dim, int tag) const { return tagShape[slot(dim)].Find(tag); }
  int find(int dim, const TopoDS_Shape& s) const { return shapeTag[slot(dim)].Find(s); }
  // The bound shape (dim, tag) or a ScriptError naming `what`.
  const TopoDS_Shape& get(int dim, int tag, const char* what) const;
  int nextTag(int dim) const { return maxTag[slot(dim)] + 1; }
  void bumpMax(int dim, int tag) { maxTag[slot(dim)] = std::max(maxTag[slot(dim)], tag); }
  void recomputeMax(int dim);

  // Binds `s` (of dimension dim) to `tag`; with `recursive`, its unbound sub-shapes
  // get the next free tags, in OCCT's exploration order (Gmsh's order).
  void bind(const TopoDS_Shape& s, int dim, int tag, bool recursive);
  // Unbinds `s` unless a bound shape of the dimension above uses it (or a boolean
  // preserves it); with `recursive`, then its sub-shapes by the same rule.
  void unbind(const TopoDS_Shape& s, int dim, int tag, bool recursive);
  // Unbinds `s` and all its sub-shapes, used or not (transformations rebind them).
  void unbindAll(const TopoDS_Shape& s);
  // Binds the solids, faces, edges then vertices of `s` (stopping after the first
  // dimension found with highestDimOnly): existing ones keep their tags; new ones
  // get `tag` (one entity only) or the next free tag. Appends what it binds (only the
  // new ones with returnNewOnly) to `out`.
  void multiBind(const TopoDS_Shape& s, int tag, std::vector<DimTag>& out, bool highestDimOnly,
                 bool recursive, bool returnNewOnly = false);
  // A new entity of dimension dim: checks the explicit tag is free, binds recursively.
  int bindNew(const TopoDS_Shape& s, int dim, int tag);
  void checkFree(int dim, int tag) const;
};

// Scales `shape` by OCCScaling, then heals it by the steps the settings ask for
// (OCCFixDegenerated, OCCFixSmallEdges, OCCFixSmallFaces, OCCSewFaces, OCCMakeSolids) with
// Geometry.Tolerance, logging as Gmsh; imports and HealShapes (heal.cpp).
TopoDS_Shape scaleAndHeal(TopoDS_Shape shape, double scaling, const OccSettings& s, Log& log);

// Runs an OCCT construction, turning Standard_Failure into a ScriptError naming `what`.
template <class F>
auto guarded(const char* what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Standard_Failure& e) {
    const char* m = e.GetMessageString();
    throw ScriptError(
        fmt::format("{}: OpenCASCADE failed ({})", what, m && *m ? m : e.DynamicType()->Name()));
  }
}

}  // namespace geovm::geo::occ
