// The built-in CAD kernel's model: a boundary representation with Gmsh's tags,
// orientations, numbering counters and behaviour, owned by the session (no globals).
//
// API for the stdlib natives, one call per script command (all tags are script tags;
// errors are geovm::ScriptError without location, warnings go to the Log passed in):
//
//   Point(t) = {x,y,z,lc};               addPoint(t, {x,y,z}, lc)
//   Line(t) = {p1,p2,...};               addCurve(t, CurveType::Line, pts)
//   Spline / BSpline / Bezier            addCurve(t, CurveType::Spline|BSpline|Bezier, pts)
//   Circle(t) = {start,centre,end};      addCircleArc(t, start, centre, end[, normal])
//   Ellipse(t) = {s,c,[major,]e};        addEllipseArc(t, s, c, major (=s if omitted), e)
//   Compound Spline/BSpline(t)=.. Using n addCompoundSpline(t, type, curves, n)
//   Curve Loop / Line Loop(t) = {...};   addCurveLoop(t, curves)
//   Plane Surface(t) = {loops};          addPlaneSurface(t, loops)
//   Surface(t) = {loop} [In Sphere{p}];  addSurfaceFilling(t, loops, p)
//   Surface Loop(t) = {...};             addSurfaceLoop(t, surfaces)
//   Volume(t) = {shells};                addVolume(t, shells)
//   PolarSphere(t) = {c, p};             addPolarSphere(t, c, p) (later points are on it)
//   newp newl/newc newll/newcl news      newTag(TagKind::..., settings)
//     newsl newv newreg
//   SetMaxTag / counters                 setMaxTag(dim, tag), maxTag(dim)
//   Translate {v}{ents}                  translate(ents, v, settings)
//   Rotate {{axis},{point},angle}{ents}  rotate(ents, axis, point, angle, settings)
//   Dilate {{c},f | {fx,fy,fz}}{ents}    dilate(ents, c, {fx,fy,fz}, settings)
//   Symmetry {a,b,c,d}{ents}             symmetry(ents, a, b, c, d, settings)
//   Affine {m11..m34}{ents}              transform(ents, AffineMap, settings)
//     (each runs Coherence afterwards when Geometry.AutoCoherence is set)
//   T {..}{Duplicata{ents}}              copies = copy(ents, settings), then T on copies;
//                                        the script's result is `copies`
//   Extrude {v}{ents}                    extrude(ents, {Translate, v}, layers, settings, log)
//   Extrude {{axis},{point},angle}{..}   extrude(ents, {Rotate, ...}, ...)
//   Extrude {v,{axis},{point},angle}{..} extrude(ents, {TranslateRotate, ...}, ...)
//     with Layers/Recombine/QuadTriNoNewVerts: pass an ExtrudeLayers (else nullptr)
//   Coherence;                           coherence(settings)
//   Delete{...}; Recursive Delete{...}   remove(entities, recursive)
//   Delete;                              clear()
//   Boundary / CombinedBoundary          boundary(entities, combined)
//   PointsOf{...}                        pointsOf(entities)
//   Point{t} (coordinates)               point(t).x
//   BoundingBox{...}                     boundingBox(entities)
//   Point/Curve/... In BoundingBox{..}   entitiesInBox(min, max, dim)
//   Mass / CenterOfMass                  mass(dim, tag), centerOfMass(dim, tag)
//   Characteristic Length / MeshSize     setMeshSize(points, lc)
//   Point{:}, Curve{:}, ...              tags(dim)
//   Physical groups, mesh attributes,    the EntityTables the model was given
//     Hide / Show, entity names            (geometry/entity_tables.h), for every kernel
//   Intersect Curve{..} Surface{s}       intersectCurvesWithSurface(curves, s)
//   Split Curve{c} Point{..}             splitCurve(c, points, settings)
//
// The model is the built-in kernel: it implements the Kernel interface
// (geometry/kernel.h) that a second kernel implements too, and the mesh module reads it
// only through that interface (its shapes are the evaluators of geometry/geom.h, made
// by curveGeom and surfaceGeom) and the attributes in tables()
// (geometry/entity_tables.h), which the model keeps in step when it copies, deletes or
// merges entities. Boundary, PointsOf, BoundingBox and entities in a box are the
// interface's kernel-independent operations.
#pragma once
#include <array>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "common/log.h"
#include "common/source_loc.h"
#include "geometry/entities.h"
#include "geometry/entity_tables.h"
#include "geometry/geom.h"
#include "geometry/kernel.h"
#include "geometry/model_tagmap.h"
#include "geometry/settings.h"

namespace geovm::geo {

// The automatic-tag functions of scripts.
enum class TagKind { Point, Curve, CurveLoop, Surface, SurfaceLoop, Volume, Region, Physical };

// A 3x4 affine map (row-major) applied to point coordinates.
using AffineMap = std::array<double, 12>;

// The affine maps of Gmsh's transformation commands.
struct Affine {
  static AffineMap translation(const Vec3& t);
  // Gmsh builds its rotation matrix from the axis by Gram-Schmidt; rotating about an
  // axis through `p` is translate(-p), rotate, translate(p) (three steps, like Gmsh).
  static AffineMap rotation(const Vec3& axis, double angle);
  static AffineMap dilation(const Vec3& center, const Vec3& factors);
  static AffineMap symmetry(double a, double b, double c, double d);
  static Vec3 apply(const AffineMap& m, const Vec3& x);
};

class Model final : public Kernel {
 public:
  // A model with tables of its own (tools and tests).
  Model();
  // A model whose entities' attributes live in `tables` (the session's, shared with the
  // other kernel); the tables must outlive the model.
  explicit Model(EntityTables& tables);
  Model(Model&&) = default;
  Model& operator=(Model&&) = default;

  // ---- the Kernel interface (geometry/kernel.h) ----------------------------------
  std::string kernelName() const override { return "Built-in"; }
  std::vector<int> entityTags(int dim) const override { return tags(dim); }
  bool hasEntity(int dim, int tag) const override { return exists(dim, tag); }
  int maxEntityTag(int dim) const override { return maxTag(dim); }
  Vec3 pointPosition(int tag) const override { return point(tag).x; }
  double pointSize(int tag) const override { return point(tag).lc; }
  std::pair<int, int> curveEndPoints(int signedCurve) const override;
  std::vector<std::vector<int>> surfaceWires(int surface) const override {
    return surfaceBoundaryLoops(surface);
  }
  // The volume's surfaces split into closed shells, in the order they were given.
  std::vector<std::vector<int>> volumeShells(int volume) const override;
  CurveForm curveForm(int curve) const override;
  std::unique_ptr<CurveShape> curveShape(int signedCurve) const override;
  std::unique_ptr<SurfaceShape> surfaceShape(int surface) const override;
  // Points: the point; curves, surfaces, volumes: 20 samples of each curve of the
  // closure (as Gmsh's built-in kernel).
  BoundingBox entityBox(int dim, int tag) const override;
  // The points and the deleted points Gmsh's model still holds (stalePoints()).
  std::vector<MeshPoint> meshPoints() const override;
  const ExtrusionInfo* extrusion(int dim, int tag) const override;
  bool boundaryLayerEntity(int dim, int tag) const override;
  double conicAngle(int curve) const override;
  // A closed BSpline does not pass through its first control point.
  bool curvePassesThroughEnds(int curve) const override;
  BoundingBox modelBox() const override { return boundingBox(); }
  // From surfaceGeom's kind: Plane, OnSphere, Ruled, Triangle or Extruded.
  SurfaceForm surfaceForm(int surface) const override;
  void beforeMeshing() override { synchronize(); }

  // ---- creation ----------------------------------------------------------------
  void addPoint(int tag, const Vec3& x, double lc = 0.);
  void addCurve(int tag, CurveType type, const std::vector<int>& points);
  // Nurbs(t) = {points} Knots {k..} Order n; (as Gmsh, the degree is knots - points - 1
  // and the order given is not used).
  void addNurbs(int tag, const std::vector<int>& points, const std::vector<double>& knots);
  void addCircleArc(int tag, int start, int center, int end, const Vec3* normal = nullptr,
                    const GeoSettings& s = GeoSettings());
  void addEllipseArc(int tag, int start, int center, int major, int end,
                     const Vec3* normal = nullptr, const GeoSettings& s = GeoSettings());
  // Samples `intervals` intervals on each curve (new points) and passes a spline through.
  void addCompoundSpline(int tag, CurveType type, const std::vector<int>& curves, int intervals);
  // Sorts the curves into a chain (Gmsh's order); throws for an open or broken loop.
  void addCurveLoop(int tag, const std::vector<int>& curves, bool reorient = false);
  void addPlaneSurface(int tag, const std::vector<int>& loops);
  void addSurfaceFilling(int tag, const std::vector<int>& loops, int sphereCenter = -1);
  void addSurfaceLoop(int tag, const std::vector<int>& surfaces);
  // A loop's surface the model does not hold is kept by tag with its loop sign (as
  // Gmsh's SurfacesByTag: another kernel's or a merged mesh's; the caller checks it).
  void addVolume(int tag, const std::vector<int>& shells);
  // PolarSphere(t) = {centre, p}: later points are (u, v) coordinates on this sphere.
  void addPolarSphere(int tag, int center, int pointOnSphere);
  int currentSurface() const { return currentSurface_; }  // 0 when points are 3D
  // `Coordinates Surface t;` (t a PolarSphere: later points are on it again) and
  // `Euclidian Coordinates;` (t = 0: later points are 3D).
  void setCurrentSurface(int tag);
  const std::map<int, PolarSphere>& polarSpheres() const { return spheres_; }

  // ---- tags ----------------------------------------------------------------------
  int newTag(TagKind kind, const GeoSettings& s) const;
  // Counters per dimension: -2 surface loops, -1 curve loops, 0..3 entities.
  int maxTag(int dim) const { return maxTag_[dim + 2]; }
  void setMaxTag(int dim, int tag) { maxTag_[dim + 2] = tag; }
  std::vector<int> tags(int dim) const;  // all tags of a dimension, ascending
  bool exists(int dim, int tag) const;

  // ---- transformations (applied in place, each point once) ----------------------
  void transform(const std::vector<DimTag>& ents, const AffineMap& m, const GeoSettings& s);
  void translate(const std::vector<DimTag>& ents, const Vec3& t, const GeoSettings& s);
  void rotate(const std::vector<DimTag>& ents, const Vec3& axis, const Vec3& p, double angle,
              const GeoSettings& s);
  void dilate(const std::vector<DimTag>& ents, const Vec3& c, const Vec3& f, const GeoSettings& s);
  void symmetry(const std::vector<DimTag>& ents, double a, double b, double c, double d,
                const GeoSettings& s);
  // Duplicata: copies with new tags (Gmsh's order of allocation); returns the copies.
  std::vector<DimTag> copy(const std::vector<DimTag>& ents, const GeoSettings& s);
  // Extrude: for each entity, its top, the extruded entity, then (if
  // Geometry.ExtrudeReturnLateralEntities) the lateral entities.
  std::vector<DimTag> extrude(const std::vector<DimTag>& ents, const ExtrudeTransform& t,
                              const ExtrudeLayers* layers, const GeoSettings& s, Log& log);
  // Coherence: merges points closer than Geometry.Tolerance (relative to the model
  // size), then identical curves, then identical surfaces (lowest tag kept).
  void coherence(const GeoSettings& s);
  // Coherence Point {t0, t1, ..}: the points after the first take its position and kind
  // (boundary layer, layer index), then Coherence runs (Gmsh's mergeVertices).
  void mergePoints(const std::vector<int>& tags, const GeoSettings& s);

  // ---- deletion -----------------------------------------------------------------
  // Entities still used by a higher-dimensional one are kept, as in Gmsh.
  void remove(const std::vector<DimTag>& ents, bool recursive);
  void clear();

  // ---- queries ------------------------------------------------------------------
  std::vector<DimTag> boundary(const std::vector<DimTag>& ents, bool combined) const;
  // Point tags entity by entity (duplicates across entities kept, as Gmsh).
  std::vector<int> pointsOf(const std::vector<DimTag>& ents) const;
  BoundingBox boundingBox(const std::vector<DimTag>& ents) const;
  BoundingBox boundingBox() const;  // of all points (cached)
  std::vector<int> entitiesInBox(const Vec3& min, const Vec3& max, int dim) const;
  double mass(int dim, int tag) const;  // length, area or volume
  Vec3 centerOfMass(int dim, int tag) const;

  const Point& point(int tag) const;
  const Curve& curve(int tag) const;  // |tag|
  const CurveLoop& curveLoop(int tag) const;
  const Surface& surface(int tag) const;
  const SurfaceLoop& surfaceLoop(int tag) const;
  const Volume& volume(int tag) const;
  const TagMap<Point>& points() const { return points_; }
  const TagMap<Curve>& curves() const { return curves_; }
  const TagMap<Surface>& surfaces() const { return surfaces_; }
  const TagMap<Volume>& volumes() const { return volumes_; }
  // A surface's boundary curves split into closed loops (outer loop first, then the
  // holes, each oriented as stored).
  std::vector<std::vector<int>> surfaceBoundaryLoops(int tag) const;
  // Begin/end point of a signed curve.
  int curveBegin(int signedTag) const;
  int curveEnd(int signedTag) const;

  // Evaluators (snapshots, see geom.h). A negative curve tag gives the reversed curve.
  CurveGeom curveGeom(int signedTag) const;
  SurfaceGeom surfaceGeom(int tag) const;

  // ---- what scripts attach to entities (geometry/entity_tables.h) ---------------
  EntityTables& tables() { return *tables_; }
  const EntityTables& tables() const { return *tables_; }
  const MeshAttributes& attributes() const { return tables_->mesh; }

  // ---- point sizes and positions -------------------------------------------------
  // Meshing a boundary layer moves its points to their extruded position, as Gmsh
  // moves its GEO points (the curves through them are not recomputed, as in Gmsh).
  void setPointPosition(int tag, const Vec3& x) override;
  // List setters return the tags they did not find (stdlib warns about them).
  std::vector<int> setMeshSize(const std::vector<int>& points, double lc);

  // ---- Gmsh's model entities (geometry/stale_points.cpp) ------------------------
  // Gmsh keeps the entities of its kernel in a second model, brought up to date when
  // a command needs it (Color, {:} queries, meshing, output): synchronize() does what
  // that update does to the points. A deleted point stays in Gmsh's model while a
  // curve of that model is listed on it, and a deleted curve stays there while a
  // surface of that model lists it; so points that Coherence removes after a Color
  // command can stay to the end (benchmarks/2d/machine3).
  void synchronize();
  // The points deleted from this model that Gmsh's model still holds, by tag.
  const std::map<int, Point>& stalePoints() const { return stale_; }

  // Gmsh reads Geometry.OldRuledSurface (the 3-sided filling's formula) and
  // Geometry.ExactExtrusion (an extruded surface evaluated by its extrusion, or as a
  // filling of its curves, which stays right when the surface was transformed after it)
  // each time it evaluates a surface: stdlib sets them before each command and meshing.
  void setSurfaceEvaluation(bool oldRuledSurface, bool exactExtrusion) {
    oldRuledSurface_ = oldRuledSurface, exactExtrusion_ = exactExtrusion;
  }

  // Intersect Curve{..} Surface{s}: for each curve, Gmsh's Newton iteration on
  // surface(u, v) = curve(t) from (0.5, 0.5, 0.5); where it converges (also outside the
  // parameter ranges, as Gmsh), a new point at curve(t) with the curve's interpolated
  // size. Returns the new points' tags.
  std::vector<int> intersectCurvesWithSurface(const std::vector<int>& curves, int surface);
  // Split Curve{c} Point{..}: replaces c (Line, Spline or BSpline) by pieces.
  std::vector<int> splitCurve(int curve, const std::vector<int>& points, const GeoSettings& s);

 private:
  Point& pointRef(int tag);
  // Creates a point at x (no PolarSphere mapping, outside the script box).
  Point& insertPoint(int tag, const Vec3& x, double lc);
  Curve& curveRef(int tag);
  Surface& surfaceRef(int tag);
  Volume& volumeRef(int tag);
  void bumpMax(int dim, int tag);
  // Recomputes derived curve data (arc frame and angles); throws on bad arcs.
  void finishCurve(Curve& c, bool check = true, bool expert = false);
  void setSurfaceCurves(Surface& s, const std::vector<int>& loops);
  void computePlane(const Surface& s, SurfaceGeom& g) const;

  TagMap<Point> points_;
  TagMap<Curve> curves_;  // positive tags; -t is the reversed curve
  TagMap<CurveLoop> curveLoops_;
  TagMap<Surface> surfaces_;
  TagMap<SurfaceLoop> surfaceLoops_;
  TagMap<Volume> volumes_;
  std::unique_ptr<EntityTables> ownTables_;  // when not given tables
  EntityTables* tables_ = nullptr;
  // A new entity (dim, tag) takes the place of any earlier one: no attributes yet.
  void freshEntity(int dim, int tag) { tables_->mesh.erase(dim, tag); }
  std::map<int, PolarSphere> spheres_;
  // Box of the coordinates of the points the script created (`Point(t) = ...`), never
  // shrinking: Gmsh's Coherence tolerance is relative to its diagonal (points made by
  // transformations, copies and extrusions do not count, nor moves).
  BoundingBox scriptBox_;
  // Bounding box of all points, kept while points are only added.
  mutable BoundingBox bbox_;
  mutable bool bboxValid_ = false;
  void pointsMoved() { bboxValid_ = false; }
  int currentSurface_ = 0;
  bool oldRuledSurface_ = false, exactExtrusion_ = true;  // setSurfaceEvaluation
  // The sphere all the points lie on (0 if none or mixed).
  int commonSphere(const std::vector<int>& points) const;
  int maxTag_[6] = {0, 0, 0, 0, 0, 0};
  // Gmsh's model (synchronize()): the end points of its curves, the curves listed on
  // each point, the curves of its surfaces, the points only it still holds, and the
  // points deleted since the last synchronisation (as they were then).
  std::map<int, std::pair<int, int>> gmshCurveEnds_;
  std::map<int, std::set<int>> gmshPointCurves_;
  std::map<int, std::vector<int>> gmshSurfaceCurves_;
  std::map<int, Point> stale_, deletedPoints_;
  void pointDeleted(int tag) { deletedPoints_.insert_or_assign(tag, points_.at(tag)); }
  MeshAttributes& attrs() { return tables_->mesh; }

  // ---- the steps of transformations, copies, extrusions and Coherence (ops.cpp) ----
  // Points moved by a transformation of `ents` (each once), in Gmsh's visiting order;
  // `curves` (if given) receives the curves visited. Throws for an unknown entity.
  std::vector<int> pointsToMove(const std::vector<DimTag>& ents,
                                std::vector<int>* curves = nullptr);
  void applyPasses(const std::vector<DimTag>& ents, const std::vector<AffineMap>& passes,
                   bool allArcs = false);
  void refreshArcs(const std::vector<int>& moved);
  // Gmsh's DuplicateVertex / DuplicateCurve / DuplicateSurface / DuplicateVolume.
  int dupPoint(int p, const GeoSettings& s);
  int dupCurve(int signedTag, const GeoSettings& s);
  int dupSurface(int tag, const GeoSettings& s);
  int dupVolume(int tag, const GeoSettings& s);
  // What Coherence merged into what (removed -> kept, signed for curves).
  struct Remap {
    std::unordered_map<int, int> points, curves, surfaces;
  };
  Remap mergeCoincident(const GeoSettings& s);
  std::unordered_map<int, int> mergePointsInTreeOrder(const GeoSettings& s, double eps,
                                                      bool& complete);
  std::unordered_map<int, int> mergePointsByPosition(const GeoSettings& s, double eps);
  void removeDegenerate();
  template <class F>
  void forEachReference(int dim, F f);
  template <class Entities, class Match>
  std::unordered_map<int, int> mergeDuplicates(int dim, Entities& entities, Match duplicateOf,
                                               const GeoSettings& s);
  double coherenceTolerance(const GeoSettings& s) const;
  bool samePosition(int a, int b, double eps) const;
  // Extrusion of one entity; see extrude. `final` runs Coherence (when AutoCoherence
  // is set) and maps the returned top through it.
  int extrudePoint(int p, const ExtrudeTransform& t, const ExtrudeLayers* layers, bool final,
                   const GeoSettings& s, int* body);
  int extrudeCurve(int c, const ExtrudeTransform& t, const ExtrudeLayers* layers, bool final,
                   const GeoSettings& s, Log& log, int* body);
  int extrudeSurface(int sf, const ExtrudeTransform& t, const ExtrudeLayers* layers,
                     const GeoSettings& s, Log& log, int* body);
  void markLayerPoint(int p, const ExtrudeLayers* layers, bool kind);
  void markLayerCurve(int c, const ExtrudeLayers* layers);
  static ExtrusionInfo extrusionInfo(ExtrusionInfo::Mode mode, const ExtrudeTransform& t,
                                     int source, const ExtrudeLayers* layers);
};

}  // namespace geovm::geo
