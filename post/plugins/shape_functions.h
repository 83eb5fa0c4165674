// First-order shape functions of Gmsh's elements (node orders of the MSH format) and
// Gauss rules on them, for the plugins that integrate or differentiate a view's values
// on its elements (Integrate): the value interpolated at a Gauss point, the Jacobian of
// the map from the reference element, and integrals of a scalar, of a vector along a
// line (circulation) or through a surface element (flux).
#pragma once
#include "post/views/list_data.h"

namespace geovm::post {

// An element of shape `shape` with shapeNodes(shape, false) nodes at x, y, z.
struct ElementGeometry {
  Shape shape;
  const double *x, *y, *z;
};

// The integral over the element of the values interpolated from `val` (one per node).
double integrateScalar(const ElementGeometry& g, const double* val);
// The integral of v . t along a line (v: 3 components per node; t = dx/du, so the
// circulation), or of v . n over a triangle or quadrangle (n the unit normal of the
// node order: the flux). 0 for other shapes.
double integrateVector(const ElementGeometry& g, const double* val);

// The reference coordinates (u, v, w) of point p in the element (Newton's method from
// the reference origin, as Gmsh's; for surface and line elements the missing directions
// are unit normals, so w, or v and w, are distances from the element) and whether they
// lie inside it within 1e-6 (Gmsh's tolerance). N receives the shape functions there.
bool locate(const ElementGeometry& g, const double p[3], double uvw[3], double* N);

// At the element's node `node` (Gmsh's reference node; a node past the first-order
// ones is taken at the reference origin, as Gmsh's getNode): the derivatives dN of the
// first-order shape functions in reference coordinates (3 per node) and the inverse of
// the Jacobian (rows d(x, y, z)/du_k), completed as Gmsh's for line and surface
// elements (rows normal to the element, not unit), so that the gradient of values v_i
// is inv * sum_i v_i dN[i], computed in Gmsh's order. False, and a zero inverse, when
// the Jacobian is singular; points have the identity and zero derivatives.
// The first-order shape functions N and their reference derivatives dN at uvw.
void shapeFunctions(Shape s, const double uvw[3], double* N, double (*dN)[3]);

bool nodeJacobian(const ElementGeometry& g, int node, double dN[8][3], double inv[3][3]);

}  // namespace geovm::post
