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
#include "geometry/occ/engine.h"
#include "geometry/occ/exchange.h"

namespace geovm::geo::occ {

// Dimensions -2 (shells) and -1 (wires) to 3 (solids) are slots 0..5.
inline int slot(int dim) { return dim + 2; }
// The OCCT shape type of a dimension.
TopAbs_ShapeEnum shapeType(int dim);
const char* dimWord(int dim);  // "point", "curve", ..., "surface loop"

// The engine the module implements (build.cpp, ops.cpp, query.cpp, tags.cpp, heal.cpp,
// kernel_interface.cpp): the tag <-> shape maps in Impl.
class EngineImpl final : public Engine {
 public:
  EngineImpl();
  ~EngineImpl() override;
  EngineImpl(const EngineImpl&) = delete;
  EngineImpl& operator=(const EngineImpl&) = delete;

  int maxTag(int dim) const override;
  void setMaxTag(int dim, int tag) override;
  bool has(int dim, int tag) const override;
  std::vector<int> tags(int dim) const override;
  bool empty() const override;
  void clear() override;
  int addPoint(int tag, const Vec3& x, double meshSize) override;
  int addLine(int tag, const std::vector<int>& points) override;
  int addCircleArc(int tag, int start, int center, int end) override;
  int addCircle(int tag, const Vec3& c, double r, double a1, double a2) override;
  int addEllipseArc(int tag, int start, int center, int major, int end, Log& log) override;
  int addEllipse(int tag, const Vec3& c, double rx, double ry, double a1, double a2) override;
  int addSpline(int tag, const std::vector<int>& points, const OccSettings& s) override;
  int addBezier(int tag, const std::vector<int>& points) override;
  int addBSpline(int tag, const std::vector<int>& points, const OccSettings& s) override;
  int addBSpline(int tag, const std::vector<int>& points, int degree,
                 const std::vector<double>& weights, const std::vector<double>& knots,
                 const std::vector<int>& mults, const OccSettings& s) override;
  int addWire(int tag, const std::vector<int>& curves, bool closed) override;
  int addPlaneSurface(int tag, const std::vector<int>& wires, const OccSettings& s) override;
  int addSurfaceFilling(int tag, int wire, const std::vector<int>& points,
                        const OccSettings& s) override;
  int addCurvesFilling(int tag, int wire, bool bezier, const OccSettings& s) override;
  int addRectangle(int tag, const Vec3& p, double dx, double dy, double roundedRadius) override;
  int addDisk(int tag, const Vec3& c, double rx, double ry) override;
  int addSurfaceLoop(int tag, const std::vector<int>& surfaces, bool sewing, const OccSettings& s,
                     Log& log) override;
  int addVolume(int tag, const std::vector<int>& shells, const OccSettings& s) override;
  int addBox(int tag, const Vec3& p, const Vec3& d) override;
  int addSphere(int tag, const Vec3& c, double r, double a1, double a2, double a3) override;
  int addCylinder(int tag, const Vec3& p, const Vec3& d, double r, double angle) override;
  int addTorus(int tag, const Vec3& c, double r1, double r2, double angle) override;
  int addCone(int tag, const Vec3& p, const Vec3& d, double r1, double r2, double angle) override;
  int addWedge(int tag, const Vec3& p, const Vec3& d, double ltx) override;
  std::vector<DimTag> addThruSections(int tag, const std::vector<int>& wires, bool solid,
                                      bool ruled, const OccSettings& s) override;
  std::vector<DimTag> booleanOp(BooleanOp op, int tag, const std::vector<DimTag>& objects,
                                const std::vector<DimTag>& tools, bool removeObject,
                                bool removeTool, const OccSettings& s, Log& log) override;
  void translate(const std::vector<DimTag>& ents, const Vec3& t) override;
  void rotate(const std::vector<DimTag>& ents, const Vec3& p, const Vec3& axis,
              double angle) override;
  void affine(const std::vector<DimTag>& ents, const AffineMap& m) override;
  std::vector<DimTag> copy(const std::vector<DimTag>& ents) override;
  std::vector<DimTag> extrude(const std::vector<DimTag>& ents, const Vec3& t, const OccSettings& s,
                              const ExtrudeLayers* layers) override;
  std::vector<DimTag> revolve(const std::vector<DimTag>& ents, const Vec3& p, const Vec3& axis,
                              double angle, const OccSettings& s,
                              const ExtrudeLayers* layers) override;
  std::vector<DimTag> pipe(const std::vector<DimTag>& ents, int wire,
                           const OccSettings& s) override;
  std::vector<DimTag> thickSolid(int tag, int solid, const std::vector<int>& excluded,
                                 double offset, const OccSettings& s) override;
  std::vector<DimTag> fillet(const std::vector<int>& volumes, const std::vector<int>& curves,
                             const std::vector<double>& radii, bool removeVolume,
                             const OccSettings& s) override;
  std::vector<DimTag> chamfer(const std::vector<int>& volumes, const std::vector<int>& curves,
                              const std::vector<int>& surfaces,
                              const std::vector<double>& distances, bool removeVolume,
                              const OccSettings& s) override;
  void remove(const std::vector<DimTag>& ents, bool recursive) override;
  void removeAllDuplicates(const OccSettings& s, Log& log) override;
  std::vector<DimTag> healShapes(const OccSettings& s, Log& log) override;
  std::vector<int> setMeshSize(const std::vector<int>& points, double lc) override;
  std::vector<DimTag> importShapes(const std::string& path, bool highestDimOnly,
                                   const OccSettings& s, Log& log) override;
  void exportShapes(const std::string& path) const override;
  void synchronize() override;
  std::vector<DimTag> boundary(const std::vector<DimTag>& ents, bool combined, bool oriented,
                               bool recursive) const override;
  BoundingBox boundingBox(int dim, int tag) const override;
  BoundingBox stlBoundingBox(int dim, int tag, double linear, double angular,
                             bool triangulate) const override;
  double mass(int dim, int tag) const override;
  Vec3 centerOfMass(int dim, int tag) const override;
  Vec3 point(int tag) const override;
  std::vector<OccEntity> entities() const override;
  const std::vector<std::pair<DimTag, std::string>>& names() const override;

  // geo::Kernel (the answers read from the functions above are Engine's)
  double pointSize(int tag) const override;
  std::pair<int, int> curveEndPoints(int signedCurve) const override;
  std::vector<std::vector<int>> surfaceWires(int surface) const override;
  std::vector<std::vector<int>> volumeShells(int volume) const override;
  std::vector<DimTag> internalEntities(int dim, int tag) const override;
  CurveForm curveForm(int curve) const override;
  std::string curveTypeName(int curve) const override;
  std::string surfaceTypeName(int surface) const override;
  bool meshedInOwnParameters(int surface) const override { return (void)surface, true; }
  ParamRange curveRange(int curve) const override;
  Eigen::Vector2d curveParamOnSurface(int surface, int signedCurve, double t,
                                      int side) const override;
  std::unique_ptr<CurveShape> curveShape(int signedCurve) const override;
  std::unique_ptr<SurfaceShape> surfaceShape(int surface) const override;
  const ExtrusionInfo* extrusion(int dim, int tag) const override;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

struct EngineImpl::Impl {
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
  // STEP and IGES files' module (exchange.h), loaded on the first use (query.cpp).
  std::unique_ptr<Exchange> exchange;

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
