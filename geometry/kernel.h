// The geometry kernel interface: what a CAD kernel (the built-in one, OpenCASCADE)
// gives the rest of geovm. A kernel owns entities of dimension 0 to 3 (points, curves,
// surfaces, volumes) named by positive tags, their adjacency with orientations, and
// their parametric geometry; it knows nothing of meshing attributes, physical groups or
// visibility (the session's model keeps those in tables keyed by (dim, tag)).
//
// Conventions (Gmsh's):
//   - A negative curve tag is the curve run backwards: its begin and end swap, its
//     parameter runs the other way over the same range (see CurveShape).
//   - A surface's boundary is a list of closed wires of signed curves, the outer one
//     first; a curve met with both signs in one surface is a seam of it.
//   - A volume's boundary is a list of closed shells of signed surfaces, the sign
//     giving the surface's orientation relative to the volume, the outer shell first.
//   - Tags of a dimension are listed in ascending order.
// Errors (an unknown tag, an evaluation outside what the kernel supports) throw
// geovm::ScriptError with a message naming the entity ("Unknown curve 7").
//
// geometry/README.md says how a new kernel implements this.
#pragma once
#include <Eigen/Dense>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "geometry/extrusion.h"
#include "geometry/types.h"

namespace geovm::geo {

// A parameter interval [min, max].
struct ParamRange {
  double min = 0., max = 1.;
};

// A curve's parametrisation P(t), t in range(): a snapshot the mesher may keep and
// evaluate from any thread without touching the kernel. For a reversed (negative-tag)
// curve, P(t) is the positive curve at min + max - t.
class CurveShape {
 public:
  virtual ~CurveShape() = default;
  virtual ParamRange range() const = 0;
  virtual Vec3 point(double t) const = 0;
  virtual Vec3 d1(double t) const = 0;  // dP/dt
  virtual Vec3 d2(double t) const = 0;  // d2P/dt2
  // The parameter of the point of the curve closest to p; *closest gets that point.
  virtual double project(const Vec3& p, Vec3* closest = nullptr) const = 0;
  // The curve ends where it begins (a full circle, a closed spline).
  virtual bool closed() const = 0;
};

// A surface's parametrisation S(u, v) over rangeU() x rangeV(): a snapshot like
// CurveShape. The normal is du x dv normalised: it gives the surface's orientation.
class SurfaceShape {
 public:
  virtual ~SurfaceShape() = default;
  virtual ParamRange rangeU() const = 0;
  virtual ParamRange rangeV() const = 0;
  virtual Vec3 point(double u, double v) const = 0;
  virtual Vec3 du(double u, double v) const = 0;
  virtual Vec3 dv(double u, double v) const = 0;
  // du and dv together (a kernel may compute them more cheaply at once).
  virtual void tangents(double u, double v, Vec3& du, Vec3& dv) const {
    du = this->du(u, v), dv = this->dv(u, v);
  }
  virtual Vec3 normal(double u, double v) const = 0;
  // (u, v) of the point of the surface closest to p.
  virtual Eigen::Vector2d project(const Vec3& p) const = 0;
  // The surface is a piece of a plane (then normal() is constant).
  virtual bool planar() const = 0;
  // Periodicity in u (dir 0) or v (dir 1): S(u + period, v) = S(u, v). Seam curves
  // of a periodic surface lie on u = min and u = max (or v).
  virtual bool periodic(int dir) const { return (void)dir, false; }
  virtual double period(int dir) const { return (void)dir, 0.; }
};

// What a curve is, for the 1D mesher's choices (as Gmsh's GEdge::geomType): a line, a
// circle or ellipse arc, anything else, or a degenerated curve (a pole: no shape, no mesh).
enum class CurveForm { Line, Conic, Other, Degenerate };

// What a surface is, for the 2D meshers' choices (as Gmsh's GFace::geomType):
//   Plane     a piece of a plane, parametrised by a frame of its plane;
//   Ruled     the built-in kernel's 4-sided filling, on the unit square with its four
//             boundary curves on the sides v = 0, u = 1, v = 1, u = 0 in order;
//   Triangle  its 3-sided filling, the same with the third side on the diagonal u = v;
//   Extruded  the built-in kernel's extrusion of a curve, on the unit square as Ruled;
//   OnSphere  a plane surface drawn in the (u, v) of a PolarSphere;
//   Other     anything else.
// Plane and OnSphere are the surfaces scripts make with `Plane Surface`.
enum class SurfaceForm { Plane, Ruled, Triangle, Extruded, OnSphere, Other };

// A point as meshing sees it: its tag, position and the mesh size it was defined with
// (0 if none).
struct MeshPoint {
  int tag = 0;
  Vec3 x = Vec3::Zero();
  double size = 0.;
};

class Kernel {
 public:
  virtual ~Kernel() = default;
  // "Built-in" or "OpenCASCADE", for messages.
  virtual std::string kernelName() const = 0;

  // ---- entities and tags --------------------------------------------------------
  // Tags of the entities of dimension dim (0..3), ascending.
  virtual std::vector<int> entityTags(int dim) const = 0;
  // Whether entity (dim, |tag|) exists.
  virtual bool hasEntity(int dim, int tag) const = 0;
  // The highest tag ever used in dimension dim (new entities get higher ones).
  virtual int maxEntityTag(int dim) const = 0;

  // ---- points -------------------------------------------------------------------
  virtual Vec3 pointPosition(int tag) const = 0;
  // The mesh size the point was defined with (`Point(t) = {x, y, z, lc}`), 0 if none.
  virtual double pointSize(int tag) const = 0;
  // The points meshing gives a node each, by ascending tag: the kernel's own points by
  // default; the built-in kernel adds the deleted points Gmsh's model still holds
  // (Model::stalePoints).
  virtual std::vector<MeshPoint> meshPoints() const;

  // ---- adjacency ----------------------------------------------------------------
  // Begin and end point of a signed curve (swapped for a negative tag); the same
  // point twice for a closed curve.
  virtual std::pair<int, int> curveEndPoints(int signedCurve) const = 0;
  // A surface's boundary as closed wires of signed curves, outer wire first.
  virtual std::vector<std::vector<int>> surfaceWires(int surface) const = 0;
  // A volume's boundary as closed shells of signed surfaces, outer shell first.
  virtual std::vector<std::vector<int>> volumeShells(int volume) const = 0;
  // Entities inside a surface or volume that are part of it without bounding it (an
  // OpenCASCADE face's internal edges and vertices, a solid's internal faces, ...), to
  // be meshed as embedded ones; ascending dimension. None by default.
  virtual std::vector<DimTag> internalEntities(int dim, int tag) const {
    return (void)dim, (void)tag, std::vector<DimTag>{};
  }
  // Names the kernel gives entities (STEP labels), in the order it made them.
  virtual std::vector<std::pair<DimTag, std::string>> entityNames() const { return {}; }

  // ---- what the meshers read beyond shapes (defaults for kernels without them) -----
  // The record of the extrusion that made entity (dim, tag) (geometry/extrusion.h), or
  // nullptr: an entity of a layered extrusion is meshed by copying layers of its source.
  virtual const ExtrusionInfo* extrusion(int dim, int tag) const {
    return (void)dim, (void)tag, nullptr;
  }
  // Entity (dim, tag) was made by a boundary-layer extrusion: it is placed and meshed
  // with the surfaces, along the normals of its source's mesh (none by default). For a
  // point (dim 0): the end of such an extrusion's lateral curve.
  virtual bool boundaryLayerEntity(int dim, int tag) const { return (void)dim, (void)tag, false; }

  // ---- what meshing changes in the kernel (defaults for kernels without it) --------
  // Brings the entities meshing reads up to date, as Gmsh synchronises its model before
  // meshing (the built-in kernel: Model::synchronize). Nothing by default.
  virtual void beforeMeshing() {}
  // Moves point `tag` to x: meshing a boundary layer places its points there (Gmsh moves
  // its built-in points so). By default a ScriptError: only the built-in kernel makes
  // boundary layers.
  virtual void setPointPosition(int tag, const Vec3& x);

  // ---- geometry -----------------------------------------------------------------
  virtual CurveForm curveForm(int curve) const = 0;
  // The angle (radians) a Conic curve sweeps, for the 1D mesher's sizes; by default the
  // length of its parameter range (an angle for OpenCASCADE's circles and ellipses).
  virtual double conicAngle(int curve) const;
  // Whether the curve's shape passes through its end points (false for the built-in
  // kernel's closed BSpline: the point's node is then moved to the curve's start).
  virtual bool curvePassesThroughEnds(int curve) const { return (void)curve, true; }
  // The parameter range of a curve, a degenerated one included (its image on a surface
  // is a segment of the parameter plane: curveParamOnSurface).
  virtual ParamRange curveRange(int curve) const { return curveShape(curve)->range(); }
  virtual std::unique_ptr<CurveShape> curveShape(int signedCurve) const = 0;
  virtual std::unique_ptr<SurfaceShape> surfaceShape(int surface) const = 0;
  // What the surface is (SurfaceForm); by default Plane for a planar shape, else Other.
  virtual SurfaceForm surfaceForm(int surface) const;
  // Gmsh's name of a curve's or a surface's type in its log lines ("Meshing curve 3
  // (Bezier)", "Meshing surface 2 (Cylinder, ...)": GEntity::getTypeString). By default
  // the built-in kernel's names, from curveForm and surfaceForm: Line, Circle (a conic of
  // constant speed), Ellipse, Nurb; Plane, Parametric surface (OnSphere), Surface.
  virtual std::string curveTypeName(int curve) const;
  virtual std::string surfaceTypeName(int surface) const;
  // How 2D meshing maps the surface's boundary into its (u, v): false (the default) for
  // Gmsh's parametrisations of the built-in kernel's surfaces (a frame of a plane, the
  // fillings' unit square, extrusions), true for the kernel's own (u, v) with the
  // boundary taken from the curves' images on the surface (curveParamOnSurface: the
  // seams and poles of OpenCASCADE's faces).
  virtual bool meshedInOwnParameters(int surface) const { return (void)surface, false; }
  // Axis-aligned box enclosing the entity (a kernel may sample: Gmsh's built-in
  // kernel samples the curves of the entity's closure).
  virtual BoundingBox entityBox(int dim, int tag) const = 0;
  // The box Gmsh's model size (the diagonal meshing scales sizes by) is taken from: by
  // default the points' positions and the other entities' boxes; the built-in kernel's
  // is the box of its points.
  virtual BoundingBox modelBox() const;
  // The (u, v) on `surface` of parameter t of `signedCurve`, a curve of its boundary.
  // For a seam, side 0 and 1 pick its two images. The default projects the point.
  virtual Eigen::Vector2d curveParamOnSurface(int surface, int signedCurve, double t,
                                              int side) const {
    (void)side;
    return surfaceShape(surface)->project(curveShape(signedCurve)->point(t));
  }
};

// ---- operations written once over the interface (geometry/kernel.cpp) -------------

// The entities one dimension down bounding `e`, oriented: a curve's begin then end
// point, a surface's wires' curves in order, a volume's shells' surfaces. As Gmsh,
// the sign of a surface or volume tag is ignored; points have no boundary.
std::vector<DimTag> entityBoundary(const Kernel& k, const DimTag& e);
// Boundary of a list of entities; combined: only those met once (shared ones cancel),
// by ascending dimension and |tag|, with the sign they were first met with.
std::vector<DimTag> boundary(const Kernel& k, const std::vector<DimTag>& ents, bool combined);
// Point tags entity by entity (duplicates across entities kept, as Gmsh): a point
// itself, a curve's begin then end point (once when closed), the sorted points of a
// surface's or volume's closure.
std::vector<int> pointsOf(const Kernel& k, const std::vector<DimTag>& ents);
// Union of the entities' boxes.
BoundingBox boundingBox(const Kernel& k, const std::vector<DimTag>& ents);
// Tags of dimension dim whose box lies inside [min, max] (up to a relative 1e-10).
std::vector<int> entitiesInBox(const Kernel& k, const Vec3& min, const Vec3& max, int dim);
// The highest of maxEntityTag over all dimensions.
int maxEntityTag(const Kernel& k);
// Gmsh's model size at meshing time (its CTX lc): the diagonal of the model's box once
// Gmsh has widened a flat or thin one (FinishUpBoundingBox: a box flat in x or y, or
// thin in two directions, is widened across them; a point's by 1; within `tolerance`,
// Geometry.Tolerance's default); 1 when the box is empty.
double modelSize(const BoundingBox& box, double tolerance = 1e-8);
double modelSize(const Kernel& k);

}  // namespace geovm::geo
