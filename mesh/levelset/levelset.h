// Level-set functions (`Levelset Plane/Sphere/Ellipsoid/Cylinder/MathEval/PostView`, combined by
// `Levelset Intersection/Union/Cut/Reverse`) and the cut of a mesh along the zero level
// set (`Levelset CutMesh {t};`, `Levelset CutMeshTri {t};`), as Gmsh's buildCutGModel:
// negative values are inside. Each element is copied to the "inside" entity (which
// keeps its tag) or the "outside" one (a new tag after the largest of its dimension);
// elements crossed by the zero level set are split: curve elements into child lines
// (MSH type 70), surface elements into an inside and an outside polygon, whose common
// edges become line elements (MSH type 67) of new curves tagged by the primitive level
// set that made them. Physical groups follow Gmsh's rules (split groups get "_in" and
// "_out" names, outside parts new tags, level-set curves "levelset_L<t>" groups).
//
// Gmsh 4.8 leaves the polygons out of MSH 4.1 files; they are not kept in the mesh
// either (their element tags are used, as Gmsh numbers them). Volume meshes are not cut.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "common/log.h"
#include "mesh/fields/field_expr.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

class ViewSampler;  // mesh/fields/field.h

// One level set: a primitive (a function of x, y, z) or a combination of others.
struct LevelSet {
  enum class Kind { Plane, Sphere, Quadric, MathEval, PostView, Intersection, Union, Cut, Reverse };
  Kind kind = Kind::Plane;
  int tag = 0;
  // Plane: a, b, c, d (a x + b y + c z + d). Sphere: centre, radius.
  std::vector<double> params;
  // Quadric (Ellipsoid, Cylinder): x^T A x + B.x + C.
  double A[3][3] = {}, B[3] = {}, C = 0;
  std::shared_ptr<FieldExpression> expr;  // MathEval
  // PostView: the view's value at the point (step 0), 1 outside it or without a view
  std::shared_ptr<const ViewSampler> view;
  std::vector<int> children;  // combinations: the tags they combine

  bool primitive() const { return kind <= Kind::PostView; }
};

// The level sets of a session, by tag.
class LevelSets {
 public:
  // Plane {a,b,c,d}, {{point},{normal}} or {{p1},{p2},{p3}} (normal (p2-p1)x(p3-p1)).
  void addPlane(int tag, const std::vector<double>& v);
  // Sphere {{centre}, radius} (a negative radius: the outside of the sphere).
  void addSphere(int tag, const std::vector<double>& v);
  // Ellipsoid {{centre}, {axis}, a, b, c}: half-axes a along `axis`, b and c across.
  void addEllipsoid(int tag, const std::vector<double>& v);
  // Cylinder {{point}, {axis}, radius}: the infinite cylinder about the axis.
  void addCylinder(int tag, const std::vector<double>& v);
  void addMathEval(int tag, const std::string& expression);
  // PostView {i}: view i's values (`view` null when view i does not exist: 1 everywhere).
  void addPostView(int tag, std::shared_ptr<const ViewSampler> view);
  // Intersection (max), Union (min), Cut (the first minus the others), Reverse (-f).
  void addCombination(int tag, LevelSet::Kind kind, const std::vector<int>& children);

  bool has(int tag) const { return sets_.count(tag) != 0; }
  const LevelSet& get(int tag) const;
  // The value of level set `tag` at (x, y, z).
  double value(int tag, double x, double y, double z) const;
  // The primitives of `tag` in post-order (the order of Gmsh's RPN), with repetitions.
  std::vector<int> primitives(int tag) const;
  // The value of the combination `tag` from the values of its primitives (in the order
  // of primitives(tag)).
  double combine(int tag, const double* primitiveValues) const;

 private:
  double combineAt(int tag, const double* values, size_t& next) const;
  void add(LevelSet ls);
  std::map<int, LevelSet> sets_;
};

// Replaces the mesh by its cut along the zero level set of `tag` (see the top of this
// file; CutMesh and CutMeshTri make the same cut: they differ only in how Gmsh saves the
// polygons). Throws ScriptError for a volume mesh, an element type it cannot cut or an
// unknown level set.
void cutMesh(Mesh& mesh, const LevelSets& sets, int tag, Log& log);

}  // namespace geovm::mesh
