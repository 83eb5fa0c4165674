// Plugins Eigenvalues and Lambda2, as Gmsh 4.8.4's. Eigenvalues: for a view's tensors, three new
// scalar views
// "<name>_MinEigenvalues", "_MidEigenvalues" and "_MaxEigenvalues" on the same elements
// holding the roots of each tensor's characteristic polynomial
// x^3 - I1 x^2 + I2 x - I3 (I1 the trace, I2 = (I1^2 - trace(A^2)) / 2, I3 the
// determinant), solved in closed form as Gmsh does; when two roots are complex both
// get their real part. Gmsh 4.8.4 leaves the values undefined for a singular tensor
// (its cubic solver returns early when I3 = 0); geovm gives the roots then (0 and the
// two of the remaining quadratic). Lambda2 (list-based views only): a scalar view
// "<name>_Lambda2" whose elements hold, at every node, eigenvalue number `Eigenvalue`
// (1 the largest) of S^2 + Om^2, S and Om the symmetric and antisymmetric parts of the
// velocity gradient: the tensor of the element's first node for tensor views, the
// gradient of the velocities on vector triangles and tetrahedra (the only vector
// elements Gmsh reads); tensor elements first, then vector ones, as Gmsh.
#include <algorithm>
#include <cmath>
#include <functional>

#include "post/plugins/numerical.h"

namespace geovm::post {

namespace {

// The real parts of the roots of x^3 + b x^2 + c x + d, largest first.
void cubicRoots(double b, double c, double d, double r[3]) {
  if (d == 0) {  // x (x^2 + b x + c)
    double disc = b * b - 4 * c;
    double s = disc > 0 ? std::sqrt(disc) : 0;
    r[0] = 0, r[1] = (-b + s) / 2, r[2] = (-b - s) / 2;
  } else {
    // Cardano on the depressed cubic, each quantity formed as Gmsh forms it (the same
    // roundings): q, r, the discriminant q^3 + r^2 and the shift b / 3.
    auto root3 = [](double x) { return x < 0 ? -std::pow(-x, 1. / 3) : std::pow(x, 1. / 3); };
    double q = (3 * c - b * b) / 9, rr = (-(27 * d) + b * (9 * c - 2 * (b * b))) / 54;
    double disc = q * q * q + rr * rr, shift = b / 3;
    if (disc > 0) {  // one real root; the complex pair's real part
      double s = root3(rr + std::sqrt(disc)), t = root3(rr - std::sqrt(disc));
      r[0] = -shift + s + t;
      r[1] = r[2] = -(shift + (s + t) / 2);
    } else if (disc == 0) {
      double s = root3(rr);
      r[0] = -shift + 2 * s;
      r[1] = r[2] = -(s + shift);
    } else {  // three distinct real roots (q < 0)
      double m = -q, theta = std::acos(rr / std::sqrt(m * m * m)), a = 2 * std::sqrt(m);
      for (int k = 0; k < 3; ++k) r[k] = -shift + a * std::cos((theta + 2 * M_PI * k) / 3);
    }
  }
  std::sort(r, r + 3, std::greater<>());
}

// The eigenvalues of the 3x3 tensor t (row by row), largest first.
void eigenvalues(const double* t, double w[3]) {
  double trace = t[0] + t[4] + t[8];
  // trace(A^2) summed row by row, as Gmsh sums it.
  double trace2 = (t[0] * t[0] + t[3] * t[1] + t[6] * t[2]) +
                  (t[3] * t[1] + t[4] * t[4] + t[5] * t[7]) +
                  (t[6] * t[2] + t[7] * t[5] + t[8] * t[8]);
  double det = t[0] * (t[4] * t[8] - t[5] * t[7]) - t[1] * (t[3] * t[8] - t[5] * t[6]) +
               t[2] * (t[3] * t[7] - t[4] * t[6]);
  cubicRoots(-trace, 0.5 * (trace * trace - trace2), -det, w);
}

// Eigenvalue `which` (0 the largest) of S^2 + Om^2 for the velocity gradient g (row by
// row: g[3 i + j] = d v_i / d x_j).
double lambda(const double* g, int which) {
  double a[9];
  for (int m = 0; m < 3; ++m)
    for (int n = 0; n < 3; ++n) {
      a[3 * m + n] = 0;
      for (int l = 0; l < 3; ++l) {
        double sml = 0.5 * (g[3 * m + l] + g[3 * l + m]), sln = 0.5 * (g[3 * l + n] + g[3 * n + l]);
        double oml = 0.5 * (g[3 * m + l] - g[3 * l + m]), oln = 0.5 * (g[3 * l + n] - g[3 * n + l]);
        a[3 * m + n] += sml * sln + oml * oln;
      }
    }
  double w[3];
  eigenvalues(a, w);
  return w[which];
}

// The velocity gradient of a vector triangle or tetrahedron at step `step`, formed as
// Gmsh's Lambda2 forms it (the same roundings): M's columns the edges from node 0 (and
// for a triangle their cross product), the shape functions' gradients through the
// cofactors of M over its determinant, then the velocities times those gradients.
void velocityGradient(const ConstListElement& e, int step, double g[9]) {
  double M[3][3];
  for (int m = 0; m < 3; ++m) {
    int node = m + 1 < e.nodes ? m + 1 : 0;
    M[0][m] = e.x(node) - e.x(0), M[1][m] = e.y(node) - e.y(0), M[2][m] = e.z(node) - e.z(0);
  }
  if (e.nodes == 3) {
    double a[3] = {M[0][0], M[1][0], M[2][0]}, b[3] = {M[0][1], M[1][1], M[2][1]};
    M[2][2] = a[0] * b[1] - a[1] * b[0];
    M[1][2] = -a[0] * b[2] + a[2] * b[0];
    M[0][2] = a[1] * b[2] - a[2] * b[1];
  }
  double det = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
               M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
               M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
  double cof[3][3] = {};  // cofactors over the determinant (Gmsh leaves zeros when det = 0)
  if (det != 0)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        int r0 = (i + 1) % 3, r1 = (i + 2) % 3, c0 = (j + 1) % 3, c1 = (j + 2) % 3;
        cof[i][j] = (1. / det) * (M[r0][c0] * M[r1][c1] - M[r0][c1] * M[r1][c0]);
      }
  // Reference gradients of the simplex's shape functions: node 0 (-1, ...), then unit.
  double ref[4][3] = {{-1, -1, e.nodes == 4 ? -1. : 0.}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  double phi[4][3];
  for (int k = 0; k < e.nodes; ++k)
    for (int l = 0; l < 3; ++l) {
      phi[k][l] = 0;
      for (int m = 0; m < 3; ++m) phi[k][l] += ref[k][m] * cof[l][m];
    }
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 3; ++l) {
      g[3 * k + l] = 0;
      for (int m = 0; m < e.nodes; ++m) g[3 * k + l] += e.value(step, m)[k] * phi[m][l];
    }
}

}  // namespace

void runLambda2(const PluginValues& v, PluginHost& host) {
  int which = v.integer("Eigenvalue");
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  const ListData* d = host.view(index).list();
  if (!d) return host.error("This plugin can only be run on list-based views (`.pos' files)");
  auto out = std::make_shared<ListData>();
  std::vector<double> coords, vals;
  if (which >= 1 && which <= 3)
    for (bool tensors : {true, false})
      forEachListElement(*d, [&](const ConstListElement& e) {
        bool simplex = (e.shape == kTriangle || e.shape == kTetrahedron) &&
                       e.nodes == shapeNodes(e.shape, false);
        if (tensors ? e.numComp != 9 : e.numComp != 3 || !simplex) return;
        interleavedCoords(e, coords);
        vals.clear();
        for (int s = 0; s < e.steps; ++s) {
          double g[9];
          if (tensors)
            std::copy(e.value(s, 0), e.value(s, 0) + 9, g);
          else
            velocityGradient(e, s, g);
          vals.insert(vals.end(), size_t(e.nodes), lambda(g, which - 1));
        }
        out->addElement(3 * e.shape, d->lists[e.list].order2, coords, vals);
      });
  out->time = d->time;
  addNamedView(host, out, d->name + "_Lambda2");
}

void runEigenvalues(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  std::shared_ptr<const ListData> d = host.listData(index);
  tensorsToMinMidMax(host, *d, 0, "Eigenvalues", [](const double* t, std::vector<double>* vals) {
    double w[3];
    eigenvalues(t, w);
    for (int k = 0; k < 3; ++k) vals[k].push_back(w[2 - k]);  // min, mid, max
  });
}

}  // namespace geovm::post
