// Plugin(Eigenvectors), as Gmsh 4.8.4's: for a view's tensors, three new vector views
// "<name>_MinEigenvectors", "_MidEigenvectors" and "_MaxEigenvectors" on the same
// elements holding, at every node and step, the tensor's eigenvectors sorted by the real
// part of their eigenvalue, scaled by that real part when ScaleByEigenvalues is set.
// The decomposition is Eigen's general EigenSolver, as Gmsh 4.8.4 built with Eigen (and
// without LAPACK) computes it, so the vectors have Gmsh's signs: unit columns of the
// real part of the complex eigenvectors, sorted by selection on the real parts. Tensors
// with complex eigenvalues are counted in an error, as Gmsh; a tensor Eigen cannot
// decompose gives zero vectors and an error.
#include <fmt/format.h>
#include <Eigen/Eigenvalues>

#include "post/plugins/numerical.h"

namespace geovm::post {

namespace {

// The real parts of the eigenvalues of the 3x3 tensor t (row by row) in w and their
// eigenvectors' real parts in the columns of vecs, ascending by w; whether one
// eigenvalue is complex. False when Eigen fails.
bool eigenvectors(const double* t, double w[3], Eigen::Matrix3d& vecs, bool& complex) {
  Eigen::MatrixXd a(3, 3);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) = t[3 * i + j];
  Eigen::EigenSolver<Eigen::MatrixXd> es(a);
  if (es.info() != Eigen::Success) return false;
  double wi[3];
  for (int k = 0; k < 3; ++k) {
    w[k] = es.eigenvalues()(k).real();
    wi[k] = es.eigenvalues()(k).imag();
    vecs.col(k) = es.eigenvectors().col(k).real();
  }
  for (int i = 0; i < 2; ++i) {  // selection sort on the real parts, as Gmsh's eigSort
    int k = i;
    for (int j = i + 1; j < 3; ++j)
      if (w[j] < w[k]) k = j;
    if (k != i) {
      std::swap(w[i], w[k]);
      std::swap(wi[i], wi[k]);
      vecs.col(i).swap(vecs.col(k));
    }
  }
  complex = wi[0] != 0 || wi[1] != 0 || wi[2] != 0;
  return true;
}

}  // namespace

void runEigenvectors(const PluginValues& v, PluginHost& host) {
  bool scale = v.integer("ScaleByEigenvalues") != 0;
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  std::shared_ptr<const ListData> d = host.listData(index);
  int numComplex = 0;
  tensorsToMinMidMax(host, *d, 1, "Eigenvectors", [&](const double* t, std::vector<double>* vals) {
    double w[3];
    Eigen::Matrix3d vecs;
    bool complex = false;
    if (!eigenvectors(t, w, vecs, complex)) {
      host.warning("Eigen could not compute eigenvalues/eigenvectors");
      host.error("Could not compute eigenvalues/vectors");
      w[0] = w[1] = w[2] = 0;  // zero vectors keep the element whole
      vecs.setZero();
    }
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) vals[k].push_back((scale ? w[k] : 1.) * vecs(i, k));
    numComplex += complex;
  });
  if (numComplex) host.error(fmt::format("{} tensors have complex eigenvalues", numComplex));
}

}  // namespace geovm::post
