// What every view's data has, list-based (list_data.h) or mesh-based (model_data.h):
// its name, the time of each step and the statistics Gmsh prints and scripts read
// (View[i].NbTimeStep, Min, Max, MinVisible, MinX ...), computed once the data is
// complete.
#pragma once
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace geovm::post {

// Thrown on inconsistent data (wrong number of coordinates or values); the caller adds
// the location.
class DataError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Empty: min the largest double and max its negative, which an empty view's
// View[i].MinX ... give (as Gmsh's SBoundingBox3d).
struct BBox {
  static constexpr double kBig = std::numeric_limits<double>::max();
  double min[3] = {kBig, kBig, kBig}, max[3] = {-kBig, -kBig, -kBig};
  bool empty() const { return min[0] > max[0]; }
  void add(double x, double y, double z);
};

class ViewData {
 public:
  virtual ~ViewData() = default;
  std::string name;          // the view's name (shared by its aliases, as in Gmsh)
  std::vector<double> time;  // one value per time step
  int numTimeSteps = 0;
  double min = 1e200, max = -1e200;  // over every value (vector norm, von Mises)
  std::vector<double> stepMin, stepMax;
  BBox bbox;
};

// The scalar that represents `n` components (1: the value, 3: the norm, 9: von Mises;
// any other number: 0, as Gmsh).
double scalarOf(int n, const double* v);

}  // namespace geovm::post
