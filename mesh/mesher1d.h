// The 1D mesher's core: places the nodes of one curve the way Gmsh's meshGEdge does,
// against a small abstract curve interface so that it works for any curve kernel.
// The number of intervals comes from integrating 1/size along the arc length (rounded
// as (int)(a + 1.99), with Mesh.MinimumCurveNodes / MinimumCircleNodes), smoothed by
// Mesh.SmoothRatio, and the nodes are placed at equal increments of that integral;
// transfinite curves use Gmsh's Progression / Bump / Beta densities.
#pragma once
#include <array>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "mesh/mesh_data.h"

namespace geovm::mesh {

using Point3 = std::array<double, 3>;

// What the mesher needs from a curve.
class CurveEvaluator {
 public:
  virtual ~CurveEvaluator() = default;
  virtual std::pair<double, double> range() const = 0;  // parameter bounds
  virtual Point3 point(double t) const = 0;
  virtual Point3 firstDerivative(double t) const = 0;
  // Curvature at t (used by MeshSizeFromCurvature); the default differentiates the
  // first derivative numerically.
  virtual double curvature(double t) const;
};

// Gmsh's MAX_LC: "no size prescribed".
inline constexpr double kMaxSize = 1e22;

// Transfinite Curve {tag} = numNodes Using Progression|Bump|Beta coef. `type` is signed
// as Gmsh stores it: +-1 progression (negative when the curve tag was negative, which
// reverses it), 2 bump, +-3 beta law.
struct TransfiniteCurve {
  int numNodes = 2;
  int type = 1;
  double coef = 1.0;
};

enum class CurveKind { Line, Circle, Other };  // Circle covers circles and ellipses

struct Mesh1DOptions {
  int minCurveNodes = 3;                 // Mesh.MinimumCurveNodes (MinimumCurvePoints)
  int minCircleNodes = 7;                // Mesh.MinimumCircleNodes (MinimumCirclePoints)
  double lcIntegrationPrecision = 1e-9;  // Mesh.LcIntegrationPrecision
  double smoothRatio = 1.8;              // Mesh.SmoothRatio
  bool flexibleTransfinite = false;      // Mesh.FlexibleTransfinite
  double meshSizeFactor = 1.0;           // Mesh.MeshSizeFactor (for FlexibleTransfinite)
  double modelSize = 1.0;                // the model's bounding box diagonal (Gmsh's CTX lc)
};

// One curve to mesh.
struct CurveMeshInput {
  const CurveEvaluator* curve = nullptr;
  int tag = 0;  // the curve's tag, for messages
  CurveKind kind = CurveKind::Other;
  double angle = 0;             // swept angle of a circle or ellipse arc (radians)
  int minimumMeshSegments = 1;  // the curve's own minimum (meshAttributes)
  // The target element size at parameter t and point p (already combining point
  // sizes, fields, curvature, min/max and factors: see CurveSizeModel).
  std::function<double(double t, const Point3& p)> size;
  // Anisotropic meshing (Mesh.Algorithm 7 with a metric background field): the density
  // sqrt(d^T M d) at parameter t, point p and derivative d, integrated instead of
  // |d| / size, with no smoothing of the primitive and no filtering of the nodes, as
  // Gmsh's meshGEdge does for BAMG (empty: the isotropic size).
  std::function<double(double t, const Point3& p, const Point3& d)> metricDensity;
  std::optional<TransfiniteCurve> transfinite;
  bool degenerate = false;  // a degenerate curve gets no mesh
  // Recombination asks for an odd number of nodes (1), or Gmsh's stronger rule for the
  // blossom algorithms (2); 0 for none.
  int recombineParity = 0;
  // Gmsh's filter of too-close nodes (filterPoints); off between boundary layer nodes.
  bool filter = true;
};

struct CurveMesh1D {
  bool meshed = false;         // false for degenerate curves (no elements)
  double length = 0;           // arc length
  std::vector<double> params;  // interior nodes: parameters, from begin to end
  std::vector<Point3> points;  // interior nodes: coordinates
  std::size_t numElements() const { return meshed ? params.size() + 1 : 0; }
};

// Meshes one curve (throws ScriptError when the input is unusable).
CurveMesh1D meshCurve(const CurveMeshInput& in, const Mesh1DOptions& opt);

// Stores a curve mesh in the data model: the interior nodes on entity (1, tag), with
// their parameters, numbered from nextNode, and the 2-node lines from beginNode through
// them to endNode, numbered from nextElement (both counters advance). The entity's
// previous mesh is replaced.
void storeCurveMesh(Mesh& mesh, int tag, Tag beginNode, Tag endNode, const CurveMesh1D& m,
                    Tag& nextNode, Tag& nextElement);

// The minimum number of segments Gmsh imposes on a curve of this kind.
int minimumSegments(const CurveMeshInput& in, const Mesh1DOptions& opt);

// Gmsh's size at a curve point (BGM_MeshSize): the minimum of the model size, the
// sizes of the end points interpolated linearly in the parameter
// (Mesh.MeshSizeFromPoints; a tenth of the model size when neither has one), the
// curvature size 2*pi/(curvature*n) (Mesh.MeshSizeFromCurvature = n; the curvature is
// the largest of the curve's and of the surfaces it bounds there), the background field and the
// entity's own size, clamped to [Mesh.MeshSizeMin, Mesh.MeshSizeMax] and multiplied by the factors.
struct CurveSizeModel {
  double modelSize = 1.0;
  double beginSize = kMaxSize, endSize = kMaxSize;
  bool fromPoints = true;
  int fromCurvature = 0;
  std::function<double(const Point3&)> field;  // empty: no background field
  // With fromCurvature: the largest curvature of the surfaces the curve bounds at
  // parameter t, which sizes it when above the curve's own (empty: none).
  std::function<double(double t)> surfaceCurvature;
  double entitySize = kMaxSize;
  double minSize = 0, maxSize = 1e22;
  double entityFactor = 1.0, factor = 1.0;

  double operator()(const CurveEvaluator& c, double t, const Point3& p) const;
};

}  // namespace geovm::mesh
