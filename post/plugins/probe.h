// Values of a list-based view at arbitrary points, as Gmsh's OctreePost finds them for
// the plugins (CutGrid, Probe): the first element containing the point, trying the
// shapes in Gmsh's order (tetrahedra, hexahedra, prisms, pyramids, triangles,
// quadrangles, lines, points) among the lists of the field asked (scalar, vector or
// tensor), its values interpolated with the element's shape functions at every step.
// First-order elements only; each query visits the elements whose box holds the point.
#pragma once
#include <vector>

#include "post/views/list_data.h"

namespace geovm::post {

class ViewProbe {
 public:
  explicit ViewProbe(const ListData& d) : d_(d) {}
  // The values (numSteps x numComp, numComp 1, 3 or 9) at p; zeros and false when no
  // element of that field contains p.
  bool search(int numComp, const double p[3], std::vector<double>& values) const;
  // Whether the view has elements of the field of numComp components.
  bool has(int numComp) const;

 private:
  const ListData& d_;
};

}  // namespace geovm::post
