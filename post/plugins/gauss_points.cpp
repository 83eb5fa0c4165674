// Plugin(GaussPoints), as Gmsh 4.8.4's: a list-based view "GaussPoints" of scalar points
// at the integration points of order `Order` of the mesh's elements of dimension
// `Dimension` (all its entities, or those of physical group `PhysicalGroup` when not 0),
// each holding its element's tag; entities by tag, elements by Gmsh's family order
// within an entity, points in the order of Gmsh's rules, mapped by the first-order shape
// functions. The rules are Gmsh's: Gauss-Legendre on lines, quadrangles and hexahedra
// (tensor products, (Order + 1) / 2 rounded up points per direction; Order 1: Gmsh's 3-
// and 6-point rules), P. Solin's triangle and tetrahedron rules (Order <= 3 here), prisms
// as triangle times Gauss-Legendre, pyramids as Gauss-Legendre times Gauss-Jacobi (2, 0)
// through the Duffy map. The rules Gmsh takes from its own tables of digits (triangles,
// tetrahedra and prisms above Order 3, quadrangles and hexahedra at Order 2) and
// high-order elements give a clear error.
#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>

#include "mesh/element_types.h"
#include "post/plugins/numerical.h"
#include "post/plugins/shape_functions.h"

namespace geovm::post {

namespace {

// The n Gauss-Jacobi points of weight (1-x)^a (1+x)^b on [-1, 1], ascending (a = b = 0:
// Gauss-Legendre): eigenvalues of the Jacobi matrix of the orthogonal polynomials.
std::vector<double> gaussJacobi(int n, double a, double b) {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  for (int k = 0; k < n; ++k) {
    double s = 2 * k + a + b;
    J(k, k) = k == 0 ? (b - a) / (a + b + 2) : (b * b - a * a) / (s * (s + 2));
    if (k + 1 < n) {
      double m = k + 1, t = 2 * m + a + b;
      J(k, k + 1) = J(k + 1, k) =
          std::sqrt(4 * m * (m + a) * (m + b) * (m + a + b) / (t * t * (t + 1) * (t - 1)));
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(J, Eigen::EigenvaluesOnly);
  std::vector<double> x(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) x[size_t(k)] = es.eigenvalues()[k];
  for (int k = 0; k < n / 2 && a == b; ++k)  // exactly symmetric, as tables are
    x[size_t(k)] = -(x[size_t(n - 1 - k)] = (x[size_t(n - 1 - k)] - x[size_t(k)]) / 2);
  if (n % 2 && a == b) x[size_t(n / 2)] = 0;
  return x;
}

using Points = std::vector<std::array<double, 3>>;

// Gmsh's triangle rules of order <= 3 (P. Solin's: the centroid with Gmsh's digits, then
// 3 and 4 points); empty for higher orders.
Points trianglePoints(int order) {
  constexpr double kThird = 0.333333333333333;  // Gmsh's tables' digits
  if (order <= 1) return {{kThird, kThird, 0}};
  if (order == 2) return {{1. / 6, 1. / 6, 0}, {1. / 6, 2. / 3, 0}, {2. / 3, 1. / 6, 0}};
  if (order == 3) return {{kThird, kThird, 0}, {0.2, 0.2, 0}, {0.2, 0.6, 0}, {0.6, 0.2, 0}};
  return {};
}

// Gmsh's tetrahedron rules of order <= 3 (Solin's 1, 4 and 5 points); empty above.
Points tetrahedronPoints(int order) {
  if (order <= 1) return {{0.25, 0.25, 0.25}};
  double a = (5 + 3 * std::sqrt(5.)) / 20, b = (5 - std::sqrt(5.)) / 20, s = 1. / 6;
  if (order == 2) return {{b, b, b}, {a, b, b}, {b, a, b}, {b, b, a}};
  if (order == 3) return {{0.25, 0.25, 0.25}, {s, s, s}, {s, s, 0.5}, {s, 0.5, s}, {0.5, s, s}};
  return {};
}

// Gauss-Legendre tensor points, x outermost (Gmsh's loops), in `dim` directions.
Points tensorPoints(int n, int dim) {
  std::vector<double> g = gaussJacobi(n, 0, 0);
  Points out;
  for (double x : g)
    for (double y : dim > 1 ? g : std::vector<double>{0.})
      for (double z : dim > 2 ? g : std::vector<double>{0.}) out.push_back({x, y, z});
  return out;
}

// The integration points of order `order` of a shape in reference coordinates, as Gmsh
// 4.8.4's getIntegrationPoints gives them; empty when geovm does not have that rule
// (triangles, tetrahedra and prisms above order 3, quadrangles and hexahedra at order 2:
// Gmsh's own tables).
Points integrationPoints(Shape s, int order) {
  int glCount = int((order + 1) / 2.0 + 0.5);  // Gmsh's (order + 1) / 2 rounded up
  switch (s) {
    case kPoint: return {{0, 0, 0}};
    case kLine: return tensorPoints(glCount, 1);
    case kTriangle: return trianglePoints(order);
    case kTetrahedron: return tetrahedronPoints(order);
    case kQuadrangle: {
      if (order <= 0) return {{0, 0, 0}};
      double a = std::sqrt(2. / 3), b = 1 / std::sqrt(6.), c = std::pow(2., -0.25);
      if (order == 1) return {{a, 0, 0}, {-b, c, 0}, {-b, -c, 0}};
      return order == 2 ? Points{} : tensorPoints(glCount, 2);
    }
    case kHexahedron: {
      if (order <= 0) return {{0, 0, 0}};
      double a1 = 1 / std::sqrt(6.), a2 = 2 / std::sqrt(6.), b = std::sqrt(0.5),
             c = 1 / std::sqrt(3.);
      if (order == 1)
        return {{a1, b, -c}, {a1, -b, -c}, {-a1, b, c}, {-a1, -b, c}, {-a2, 0, -c}, {a2, 0, c}};
      return order == 2 ? Points{} : tensorPoints(glCount, 3);
    }
    case kPrism: {
      Points out;
      std::vector<double> g = gaussJacobi((order + 3) / 2, 0, 0);
      for (const auto& t : trianglePoints(order))
        for (double z : g) out.push_back({t[0], t[1], z});
      return out;
    }
    case kNumShapes: break;
    case kPyramid: {
      int n = order / 2 + 1;
      std::vector<double> g = gaussJacobi(n, 0, 0), w = gaussJacobi(n, 2, 0);
      Points out;
      for (double wp : w)
        for (double up : g)
          for (double vp : g)
            out.push_back({0.5 * (1 - wp) * up, 0.5 * (1 - wp) * vp, 0.5 * (1 + wp)});
      return out;
    }
  }
  return {};
}

// Whether entity e is one of the plugin's.
bool chosen(const mesh::MeshEntity& e, int dim, int physical) {
  if (e.dim != dim) return false;
  if (!physical) return true;
  return std::any_of(e.physicals.begin(), e.physicals.end(),
                     [&](int p) { return p == physical || p == -physical; });
}

}  // namespace

void runGaussPoints(const PluginValues& v, PluginHost& host) {
  int order = v.integer("Order"), dim = v.integer("Dimension");
  int physical = v.integer("PhysicalGroup");
  const mesh::Mesh& m = host.mesh();
  std::vector<const mesh::MeshEntity*> entities;
  for (const mesh::MeshEntity& e : m.entities())
    if (chosen(e, dim, physical)) entities.push_back(&e);
  std::sort(entities.begin(), entities.end(), [](auto* a, auto* b) { return a->tag < b->tag; });
  if (entities.empty()) return host.error("No entities");
  mesh::NodeIndex nodes(m);
  auto out = std::make_shared<ListData>();
  for (const mesh::MeshEntity* e : entities)
    for (mesh::Family family : mesh::kGmshFamilyOrder)
      for (const mesh::ElementBlock& b : e->blocks) {
        const mesh::ElementType& t = mesh::elementType(b.type);
        if (t.family != family) continue;
        if (t.order > 1)
          return host.error(fmt::format(
              "Plugin(GaussPoints) on high-order elements ({}) is not implemented yet", t.name));
        Shape s = shapeOf(family);
        Points uvw = integrationPoints(s, order);
        if (uvw.empty())
          return host.error(
              fmt::format("Plugin(GaussPoints): Order {} on {} is not implemented yet (Gmsh's own "
                          "tables)",
                          order, t.name));
        std::vector<std::array<double, 8>> N(uvw.size());
        double dN[8][3];
        for (size_t q = 0; q < uvw.size(); ++q) shapeFunctions(s, uvw[q].data(), N[q].data(), dN);
        for (size_t k = 0; k < b.size(); ++k)
          for (size_t q = 0; q < uvw.size(); ++q) {
            double p[3] = {0, 0, 0};
            for (int n = 0; n < t.numNodes; ++n) {
              const double* x = nodes.xyz(b.nodes[k * size_t(t.numNodes) + size_t(n)]);
              for (int c = 0; c < 3; ++c) p[c] += N[q][size_t(n)] * x[c];
            }
            double tag = double(b.tags[k]);
            out->addElement(3 * kPoint, false, p, {&tag, 1});
          }
      }
  addNamedView(host, out, "GaussPoints");
}

}  // namespace geovm::post
