// The OpenCASCADE geometry kernel: entities are native OCCT shapes (one TopoDS_Shape
// per tag and dimension, never translated), with Gmsh's tag bookkeeping (OCC_Internals
// rules): creating a shape binds it and, recursively, its unbound sub-shapes to the
// next free tags; shapes found again (shared boundaries) keep their tags; deleting
// unbinds a shape and the sub-shapes no other bound shape uses; booleans keep the
// tags of unchanged or singly-replaced inputs. OCCT types stay behind this header
// (geometry/occ/internals.h): callers see tags, coordinates and plain structs.
//
// One call per script command (SetFactory("OpenCASCADE") in stdlib/occ_natives.cpp);
// errors throw geovm::ScriptError naming the command (stdlib adds the line), OCCT
// exceptions are caught here and become such errors. A negative tag asks for the next
// free one; every add* returns the tag it used.
#pragma once
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "common/log.h"
#include "geometry/entities.h"
#include "geometry/model.h"

namespace geovm::geo::occ {

class Engine;

// The Geometry.* options the kernel reads (stdlib fills them at each call).
struct OccSettings {
  double tolerance = 1e-8;           // Geometry.Tolerance
  double toleranceBoolean = 0.;      // Geometry.ToleranceBoolean (fuzzy booleans)
  bool autoFix = true;               // Geometry.OCCAutoFix
  bool preserveNumbering = true;     // Geometry.OCCBooleanPreserveNumbering
  bool unionUnify = true;            // Geometry.OCCUnionUnify
  bool parallel = false;             // Geometry.OCCParallel
  bool extrudeReturnLateral = true;  // Geometry.ExtrudeReturnLateralEntities
  int thruSectionsDegree = -1;       // Geometry.OCCThruSectionsDegree
  double scaling = 1.;               // Geometry.OCCScaling (imports)
  std::string targetUnit;            // Geometry.OCCTargetUnit (imports)
  bool importLabels = true;          // Geometry.OCCImportLabels
  // Shape healing of imports (Geometry.OCCFix*/OCCSewFaces/OCCMakeSolids).
  bool fixDegenerated = false, fixSmallEdges = false, fixSmallFaces = false;
  bool sewFaces = false, makeSolids = false;
};

enum class BooleanOp { Union, Intersection, Difference, Fragments };

// One entity of the kernel as the mesh module needs it: its bounding entities (signed
// by orientation for curves' end points: +first, -last), box and, for a point, its
// coordinates and prescribed mesh size.
struct OccEntity {
  int dim = 0, tag = 0;
  std::vector<int> boundary;
  BoundingBox box;
  Vec3 x = Vec3::Zero();
  double meshSize = 0.;
};

// The kernel implements geo::Kernel (geometry/kernel.h; geometry/occ/kernel_interface.cpp),
// so the kernel-independent operations and the meshers read it as the built-in one.
// This class is the executable's side (kernel.cpp): each call goes to the engine
// (engine.h) of the module libgeovm_occ.so, loaded on the first call that needs
// OpenCASCADE; before that, the queries answer as an empty kernel without loading it.
class Kernel final : public geo::Kernel {
 public:
  Kernel();
  ~Kernel();
  Kernel(const Kernel&) = delete;
  Kernel& operator=(const Kernel&) = delete;

  // ---- tags ---------------------------------------------------------------------
  // Highest tag in use for dim (-2 shells, -1 wires, 0..3), never lowered by setMaxTag.
  int maxTag(int dim) const;
  void setMaxTag(int dim, int tag);
  bool has(int dim, int tag) const;
  std::vector<int> tags(int dim) const;  // ascending
  bool empty() const;
  void clear();

  // ---- elementary entities (§2.2 with SetFactory("OpenCASCADE")) ------------------
  int addPoint(int tag, const Vec3& x, double meshSize);
  int addLine(int tag, const std::vector<int>& points);
  int addCircleArc(int tag, int start, int center, int end);
  int addCircle(int tag, const Vec3& c, double r, double a1, double a2);
  int addEllipseArc(int tag, int start, int center, int major, int end, Log& log);
  int addEllipse(int tag, const Vec3& c, double rx, double ry, double a1, double a2);
  int addSpline(int tag, const std::vector<int>& points, const OccSettings& s);
  int addBezier(int tag, const std::vector<int>& points);
  int addBSpline(int tag, const std::vector<int>& points, const OccSettings& s);
  // Nurbs: explicit degree, weights (none: unit), distinct knots and their multiplicities.
  int addBSpline(int tag, const std::vector<int>& points, int degree,
                 const std::vector<double>& weights, const std::vector<double>& knots,
                 const std::vector<int>& mults, const OccSettings& s);
  int addWire(int tag, const std::vector<int>& curves, bool closed);
  int addPlaneSurface(int tag, const std::vector<int>& wires, const OccSettings& s);
  int addSurfaceFilling(int tag, int wire, const std::vector<int>& points, const OccSettings& s);
  // BSpline Surface / Bezier Surface: a patch through the wire's 2 to 4 curves.
  int addCurvesFilling(int tag, int wire, bool bezier, const OccSettings& s);
  int addRectangle(int tag, const Vec3& p, double dx, double dy, double roundedRadius);
  int addDisk(int tag, const Vec3& c, double rx, double ry);
  int addSurfaceLoop(int tag, const std::vector<int>& surfaces, bool sewing, const OccSettings& s,
                     Log& log);
  int addVolume(int tag, const std::vector<int>& shells, const OccSettings& s);
  int addBox(int tag, const Vec3& p, const Vec3& d);
  int addSphere(int tag, const Vec3& c, double r, double a1, double a2, double a3);
  int addCylinder(int tag, const Vec3& p, const Vec3& d, double r, double angle);
  int addTorus(int tag, const Vec3& c, double r1, double r2, double angle);
  int addCone(int tag, const Vec3& p, const Vec3& d, double r1, double r2, double angle);
  int addWedge(int tag, const Vec3& p, const Vec3& d, double ltx);
  std::vector<DimTag> addThruSections(int tag, const std::vector<int>& wires, bool solid,
                                      bool ruled, const OccSettings& s);

  // ---- operations -----------------------------------------------------------------
  std::vector<DimTag> booleanOp(BooleanOp op, int tag, const std::vector<DimTag>& objects,
                                const std::vector<DimTag>& tools, bool removeObject,
                                bool removeTool, const OccSettings& s, Log& log);
  // Transformations in place (tags kept). `m` is a 3x4 row-major affine map.
  void translate(const std::vector<DimTag>& ents, const Vec3& t);
  void rotate(const std::vector<DimTag>& ents, const Vec3& p, const Vec3& axis, double angle);
  void affine(const std::vector<DimTag>& ents, const AffineMap& m);
  std::vector<DimTag> copy(const std::vector<DimTag>& ents);
  // Extrude (translation), revolve (rotation about axis through p), pipe (along wire):
  // per input entity its top, its body, then (with extrudeReturnLateral) its sides.
  // With `layers` (Layers{..}; Recombine;), the swept shapes remember how their mesh is
  // extruded from their sources', as Gmsh's extrusion attributes (extrusion()).
  std::vector<DimTag> extrude(const std::vector<DimTag>& ents, const Vec3& t, const OccSettings& s,
                              const ExtrudeLayers* layers = nullptr);
  std::vector<DimTag> revolve(const std::vector<DimTag>& ents, const Vec3& p, const Vec3& axis,
                              double angle, const OccSettings& s,
                              const ExtrudeLayers* layers = nullptr);
  std::vector<DimTag> pipe(const std::vector<DimTag>& ents, int wire, const OccSettings& s);
  // ThickSolid: the solid hollowed to a wall of thickness `offset`, open at `excluded`.
  std::vector<DimTag> thickSolid(int tag, int solid, const std::vector<int>& excluded,
                                 double offset, const OccSettings& s);
  std::vector<DimTag> fillet(const std::vector<int>& volumes, const std::vector<int>& curves,
                             const std::vector<double>& radii, bool removeVolume,
                             const OccSettings& s);
  std::vector<DimTag> chamfer(const std::vector<int>& volumes, const std::vector<int>& curves,
                              const std::vector<int>& surfaces,
                              const std::vector<double>& distances, bool removeVolume,
                              const OccSettings& s);
  void remove(const std::vector<DimTag>& ents, bool recursive);
  // Coherence: fragments of every entity of the highest dimension (inputs replaced).
  void removeAllDuplicates(const OccSettings& s, Log& log);
  // HealShapes: heals every entity together by the Geometry.OCCFix*/OCCSewFaces/
  // OCCMakeSolids steps (heal.cpp) and binds the result anew (tags restart at 1).
  std::vector<DimTag> healShapes(const OccSettings& s, Log& log);

  // MeshSize{points} = lc: returns the tags that are not points of this kernel.
  std::vector<int> setMeshSize(const std::vector<int>& points, double lc);

  // ---- files ----------------------------------------------------------------------
  // STEP, IGES or BREP (by extension); returns the imported entities (highest
  // dimension only if asked). STEP/IGES part names become entity names (names()).
  std::vector<DimTag> importShapes(const std::string& path, bool highestDimOnly,
                                   const OccSettings& s, Log& log);
  void exportShapes(const std::string& path) const;

  // ---- queries ----------------------------------------------------------------------
  // Binds sub-shapes that have no tag yet (as Gmsh's model synchronisation does), then
  // gives the bound entities the layered extrusions recorded on their shapes.
  void synchronize();
  std::vector<DimTag> boundary(const std::vector<DimTag>& ents, bool combined, bool oriented,
                               bool recursive) const;
  BoundingBox boundingBox(int dim, int tag) const;
  // Gmsh's box with Geometry.OCCBoundsUseStl: the faces triangulated first (deflections
  // `linear`, `angular`: Mesh.StlLinearDeflection, StlAngularDeflection; not when
  // `triangulate` is false, Geometry.OCCDisableStl), then the box of the triangulation
  // shrunk on each side by `linear` and OCCT's confusion tolerance.
  BoundingBox stlBoundingBox(int dim, int tag, double linear, double angular,
                             bool triangulate) const;
  double mass(int dim, int tag) const;
  Vec3 centerOfMass(int dim, int tag) const;
  Vec3 point(int tag) const;
  std::vector<OccEntity> entities() const;  // every bound entity, by dim then tag
  const std::vector<std::pair<DimTag, std::string>>& names() const;

  // ---- geo::Kernel ------------------------------------------------------------------
  std::string kernelName() const override { return "OpenCASCADE"; }
  std::vector<int> entityTags(int dim) const override { return tags(dim); }
  bool hasEntity(int dim, int tag) const override { return has(dim, dim ? std::abs(tag) : tag); }
  int maxEntityTag(int dim) const override { return maxTag(dim); }
  Vec3 pointPosition(int tag) const override { return point(tag); }
  double pointSize(int tag) const override;
  // The edge's own first and last vertex (swapped for a negative tag).
  std::pair<int, int> curveEndPoints(int signedCurve) const override;
  std::vector<std::vector<int>> surfaceWires(int surface) const override;
  std::vector<std::vector<int>> volumeShells(int volume) const override;
  // INTERNAL-oriented sub-shapes (Gmsh's embedded entities of OCC faces and solids).
  std::vector<DimTag> internalEntities(int dim, int tag) const override;
  std::vector<std::pair<DimTag, std::string>> entityNames() const override { return names(); }
  CurveForm curveForm(int curve) const override;
  // Gmsh's OCCEdge and OCCFace type names: OCCT's class of the edge's curve and of the
  // face's surface ("Bezier", "BSpline", "Cylinder", "BSpline surface", "Unknown"...).
  std::string curveTypeName(int curve) const override;
  std::string surfaceTypeName(int surface) const override;
  bool meshedInOwnParameters(int surface) const override { return (void)surface, true; }
  ParamRange curveRange(int curve) const override;
  // From the edge's curve on the face (its p-curve): a seam's two images are the edge's
  // forward and reversed p-curves, picked by the sign (side 1 takes the other one).
  Eigen::Vector2d curveParamOnSurface(int surface, int signedCurve, double t,
                                      int side) const override;
  std::unique_ptr<CurveShape> curveShape(int signedCurve) const override;
  std::unique_ptr<SurfaceShape> surfaceShape(int surface) const override;
  BoundingBox entityBox(int dim, int tag) const override { return boundingBox(dim, tag); }
  // The layered extrusion that made (dim, tag), as of the last synchronize().
  const ExtrusionInfo* extrusion(int dim, int tag) const override;

  // Whether the module is loaded (the kernel has been used).
  bool loaded() const { return engine_ != nullptr; }

 private:
  // The engine, the module loaded first if needed (a clear error if it cannot be).
  Engine& engine() const;
  mutable std::unique_ptr<Engine> engine_;
  const std::vector<std::pair<DimTag, std::string>> noNames_{};
};

}  // namespace geovm::geo::occ
