// List-based view data (see list_data.h): adding elements and text with their checks,
// and the statistics Gmsh computes when a view is complete.
#include "post/views/list_data.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/huge_pages.h"

namespace geovm::post {

namespace {

constexpr char kShapeLetters[kNumShapes + 1] = "PLTQSHIY";
constexpr char kFieldLetters[4] = "SVT";
constexpr int kNodes1[kNumShapes] = {1, 2, 3, 4, 4, 8, 6, 5};
constexpr int kNodes2[kNumShapes] = {1, 3, 6, 9, 10, 27, 18, 14};

}  // namespace

std::string listName(int list) { return {kFieldLetters[list % 3], kShapeLetters[list / 3]}; }

int shapeNodes(Shape s, bool order2) { return order2 ? kNodes2[s] : kNodes1[s]; }

int findList(std::string_view type, bool& order2) {
  order2 = false;
  if (type.size() == 3 && type[2] == '2' && type[1] != 'P')
    order2 = true;
  else if (type.size() != 2)
    return -1;
  const char* f = std::char_traits<char>::find(kFieldLetters, 3, type[0]);
  const char* s = std::char_traits<char>::find(kShapeLetters, kNumShapes, type[1]);
  if (!f || !s) return -1;
  return 3 * int(s - kShapeLetters) + int(f - kFieldLetters);
}

void BBox::add(double x, double y, double z) {
  const double p[3] = {x, y, z};
  for (int k = 0; k < 3; ++k) {
    min[k] = std::min(min[k], p[k]);
    max[k] = std::max(max[k], p[k]);
  }
}

void ListData::addElement(int list, bool order2, std::span<const double> coords,
                          std::span<const double> values) {
  ElementList& l = lists[list];
  auto name = [&] { return listName(list) + (order2 ? "2" : ""); };  // for errors only
  int expected = 3 * shapeNodes(listShape(list), order2);
  bool geometryScheme = interpolation.size() == 4 && interpolationShape == listShape(list);
  if (geometryScheme ? coords.empty() || coords.size() % 3 : int(coords.size()) != expected)
    throw DataError(name() + " takes " + std::to_string(expected) + " coordinates (" +
                    std::to_string(expected / 3) + " node" + (expected > 3 ? "s" : "") + "), not " +
                    std::to_string(coords.size()));
  int nodes = int(coords.size() / 3);
  int stride = int(coords.size() + values.size());
  if (l.count == 0) {
    l.nodes = nodes;
    l.stride = stride;
    l.order2 = order2;
  } else if (l.order2 != order2) {
    throw DataError(name() + ": first- and second-order " + listName(list) +
                    " cannot be mixed in one view");
  } else if (l.nodes != nodes || l.stride != stride) {
    throw DataError(name() + " has " + std::to_string(coords.size()) + " coordinates and " +
                    std::to_string(values.size()) + " values, the first " + name() +
                    " of the view has " + std::to_string(3 * l.nodes) + " and " +
                    std::to_string(l.stride - 3 * l.nodes));
  }
  if (l.data.capacity() < l.data.size() + size_t(stride))
    l.data.reserve(std::max(l.data.size() * 2, size_t(64 * stride)));
  size_t at = l.data.size();
  l.data.resize(at + size_t(stride));
  double* out = l.data.data() + at;
  for (int k = 0; k < 3; ++k)
    for (int n = 0; n < nodes; ++n) *out++ = coords[size_t(3 * n + k)];
  std::copy(values.begin(), values.end(), out);
  ++l.count;
}

void ListData::reserve(int list, size_t elements, size_t stride) {
  std::vector<double>& d = lists[list].data;
  d.reserve(d.size() + elements * stride);
  adviseHugePages(d.data(), d.capacity() * sizeof(double));
}

void ListData::setInterpolation(std::vector<Matrix> matrices) {
  if (matrices.size() != 2 && matrices.size() != 4)
    throw DataError("INTERPOLATION_SCHEME takes 2 or 4 matrices, not " +
                    std::to_string(matrices.size()));
  for (const Matrix& m : matrices)
    if (m.rows * m.cols != int(m.v.size()) || m.rows == 0)
      throw DataError("INTERPOLATION_SCHEME: every row of a matrix must have the same length");
  // As Gmsh: the scheme belongs to the first shape with elements (lines first).
  static constexpr Shape kOrder[] = {kLine,    kTriangle, kQuadrangle, kTetrahedron,
                                     kPyramid, kPrism,    kHexahedron};
  interpolationShape = -1;
  for (Shape s : kOrder)
    if (lists[3 * s].count || lists[3 * s + 1].count) {
      interpolationShape = s;
      break;
    }
  interpolation = std::move(matrices);
}

// The number of nodes and of values per time step and component that the list's shape
// (or the interpolation scheme given for it) needs.
void ListData::checkList(int list) const {
  const ElementList& l = lists[list];
  if (!l.count) return;
  Shape s = listShape(list);
  bool scheme = interpolationShape == s && !interpolation.empty();
  int nodes = scheme && interpolation.size() == 4 ? interpolation[2].rows : shapeNodes(s, l.order2);
  int coefs = scheme ? interpolation[0].rows : nodes;
  std::string name = listName(list) + (l.order2 ? "2" : "");
  if (l.nodes != nodes)
    throw DataError(name + " takes " + std::to_string(3 * nodes) + " coordinates (" +
                    std::to_string(nodes) + " node" + (nodes > 1 ? "s" : "") + "), not " +
                    std::to_string(3 * l.nodes));
  int nv = l.stride - 3 * l.nodes, perStep = coefs * listComponents(list);
  if (nv == 0 || nv % perStep)
    throw DataError(name + " takes a multiple of " + std::to_string(perStep) + " values (" +
                    std::to_string(coefs) + (scheme ? " coefficient" : " node") +
                    (coefs > 1 ? "s" : "") + " x " + std::to_string(listComponents(list)) +
                    " component" + (listComponents(list) > 1 ? "s" : "") + " per time step), not " +
                    std::to_string(nv));
}

void ListData::addText(int dim, std::span<const double> coordsAndStyle,
                       std::span<const std::string> strings) {
  TextList& t = dim == 2 ? text2d : text3d;
  if (coordsAndStyle.size() != size_t(dim + 1))
    throw DataError("T" + std::to_string(dim) + " takes " + std::to_string(dim + 1) + " numbers (" +
                    (dim == 2 ? "x, y" : "x, y, z") + ", style), not " +
                    std::to_string(coordsAndStyle.size()));
  t.data.insert(t.data.end(), coordsAndStyle.begin(), coordsAndStyle.end());
  t.data.push_back(double(t.chars.size()));
  for (const std::string& s : strings) {
    t.chars.insert(t.chars.end(), s.begin(), s.end());
    t.chars.push_back('\0');
  }
  ++t.count;
}

size_t ListData::numElements() const {
  size_t n = 0;
  for (const ElementList& l : lists) n += l.count;
  return n;
}

double scalarOf(int n, const double* v) {
  if (n == 1) return v[0];
  if (n == 3) return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n != 9) return 0.;
  double tr = (v[0] + v[4] + v[8]) / 3.;
  double d[9] = {v[0] - tr, v[1], v[2], v[3], v[4] - tr, v[5], v[6], v[7], v[8] - tr};
  double s = 0;
  for (double x : d) s += x * x;
  return std::sqrt(1.5 * s);
}

// One list's share of the statistics. As in Gmsh, the first element of the view sets
// the number of time steps and a later element with fewer steps lowers it; min and max
// cover every value.
void ListData::statList(int list, bool& first) {
  const ElementList& l = lists[list];
  int nc = listComponents(list), nn = l.nodes;
  bool scheme = interpolationShape == listShape(list) && !interpolation.empty();
  int perStep = nc * (scheme ? interpolation[0].rows : nn);
  for (size_t e = 0; e < l.count; ++e) {
    const double* x = l.data.data() + e * l.stride;
    for (int n = 0; n < nn; ++n) bbox.add(x[n], x[nn + n], x[2 * nn + n]);
    int nv = l.stride - 3 * nn;
    int steps = nv / perStep;
    if (first) {
      numTimeSteps = steps;
      stepMin.assign(steps, 1e200);
      stepMax.assign(steps, -1e200);
      first = false;
    } else if (steps < numTimeSteps) {
      numTimeSteps = steps;
    }
    const double* v = x + 3 * nn;
    for (int j = 0; j < nv; j += nc) {
      double s = scalarOf(nc, v + j);
      min = std::min(min, s);
      max = std::max(max, s);
      size_t ts = size_t(j / perStep);
      if (int(ts) < numTimeSteps && ts < stepMin.size()) {
        stepMin[ts] = std::min(stepMin[ts], s);
        stepMax[ts] = std::max(stepMax[ts], s);
      }
    }
  }
}

void ListData::finalize() {
  bbox = BBox();
  min = 1e200;
  max = -1e200;
  numTimeSteps = 0;
  stepMin.clear();
  stepMax.clear();
  // Text first: a view of strings only has as many steps as its longest item.
  for (int dim = 2; dim <= 3; ++dim) {
    const TextList& t = dim == 2 ? text2d : text3d;
    size_t nb = size_t(dim + 2);
    for (size_t i = 0; i < t.count; ++i) {
      size_t beg = size_t(t.data[i * nb + nb - 1]);
      size_t end = i + 1 < t.count ? size_t(t.data[(i + 1) * nb + nb - 1]) : t.chars.size();
      int steps = int(std::count(t.chars.begin() + beg, t.chars.begin() + end, '\0'));
      numTimeSteps = std::max(numTimeSteps, steps);
      if (dim == 3) bbox.add(t.data[i * nb], t.data[i * nb + 1], t.data[i * nb + 2]);
    }
  }
  for (int list = 0; list < kNumLists; ++list) checkList(list);
  bool first = true;
  for (int list = 0; list < kNumLists; ++list) statList(list, first);
  for (size_t i = time.size(); i < size_t(numTimeSteps); ++i) time.push_back(double(i));
}

}  // namespace geovm::post
