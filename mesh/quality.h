// Element quality measures, for every element family, from the corner nodes (a second
// order element is measured by its corners):
//   gamma  normalised inradius/circumradius: 2 r/R for triangles and 3 r/R for
//          tetrahedra (1 for the equilateral/regular element, 0 when degenerate);
//          quadrangles, hexahedra, prisms and pyramids take the minimum over the
//          simplices made at their corners, normalised so the ideal element (square,
//          cube, right prism on an equilateral triangle, pyramid with unit edges) is 1;
//   SICN   signed inverse condition number of the Jacobian (Frobenius norms) of the map
//          from the ideal element, minimum over the corners: 1 for the ideal element,
//          0 when degenerate, negative when inverted. Surface elements are signed by
//          the normal `n` given (or the element's own normal when none is);
//   eta    the angle quality of a quadrangle used by recombination:
//          1 - max |angle - 90°| / 90° over its corners (0 for a non-convex quadrangle).
#pragma once
#include <cstddef>
#include <map>

#include "mesh/element_types.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh {

enum class QualityMeasure { Gamma, SICN };

// xyz holds 3 coordinates per corner, in the MSH node order of the family.
double elementGamma(Family family, const double* xyz);
double elementSICN(Family family, const double* xyz, const double* normal = nullptr);
// Gamma (3 r / R) of the tetrahedron p0 p1 p2 p3, either orientation.
double tetGamma(const double* p0, const double* p1, const double* p2, const double* p3);
double elementQuality(QualityMeasure m, Family family, const double* xyz);
double quadEta(const double* xyz, const double* normal = nullptr);

struct QualitySummary {
  std::size_t count = 0;
  double min = 1.0, sum = 0.0;
  void add(double q);
  double mean() const { return count ? sum / double(count) : 0.0; }
};

// Element counts per family and gamma / SICN statistics of the elements of
// dimension `dim` (every entity of that dimension), computed on `threads` threads (the
// same figures for any number).
struct QualityReport {
  std::map<Family, std::size_t> counts;
  QualitySummary gamma, sicn;
};
QualityReport meshQuality(const Mesh& mesh, int dim, int threads = 1);

}  // namespace geovm::mesh
