// Plugin(AnalyseMeshQuality), as Gmsh 4.8.4's, for first-order simplices: per element of
// the dimensions asked (DimensionOfElements 1, 2 or 3; 4: 2D and 3D; otherwise the
// model's), the Jacobian determinant of the map from the reference element (constant
// on a straight simplex: length / 2, 2 x area, 6 x volume; minJ/maxJ is then 1) and with
// ICNMeasure the inverse condition number of the map from the ideal element (2 det /
// |J|^2 on triangles, mesh/quality's SICN; 3 det^(2/3) / |J|^2 on tetrahedra; 0 for
// lines, as Gmsh's); Gmsh's statistics lines; with CreateView, one
// ElementData view per measure and dimension ("minJ/maxJ 2D", "ICN 2D"). Each run
// computes again (Gmsh keeps the first run's results until Recompute). Curved and
// non-simplex elements, IGEMeasure and HidingThreshold are errors: Gmsh bounds those
// measures with Bezier expansions, which geovm does not have yet.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "common/source_loc.h"
#include "mesh/element_types.h"
#include "mesh/quality.h"
#include "post/plugins/plugin.h"
#include "post/views/model_data.h"

namespace geovm::post {

namespace {

struct ElementQuality {
  int dim;
  mesh::Tag tag;
  double minJ, maxJ, icn;
  double ratio() const { return maxJ > 0 ? minJ / maxJ : maxJ < 0 ? maxJ / minJ : 0; }
};

// The Jacobian determinant of a straight simplex of `n` corners at p (3 per corner).
double simplexJacobian(int n, const double* p) {
  double a[3], b[3], c[3];
  for (int k = 0; k < 3; ++k) a[k] = p[3 + k] - p[k];
  if (n == 2) return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) / 2;
  for (int k = 0; k < 3; ++k) b[k] = p[6 + k] - p[k];
  double cr[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  if (n == 3) return std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
  for (int k = 0; k < 3; ++k) c[k] = p[9 + k] - p[k];
  return cr[0] * c[0] + cr[1] * c[1] + cr[2] * c[2];
}

// Gmsh's ICN of a straight tetrahedron: 3 |det J|^(2/3) / |J|_F^2, J the map from the
// regular tetrahedron (J = E R^-1, E and R the edge matrices of the element and of the
// regular one; the measure does not depend on the size).
double tetICN(const double* p) {
  static constexpr double kS3 = 1.7320508075688772, kS23 = 0.81649658092772603;
  // R^-1 for the regular tetrahedron (0,0,0) (1,0,0) (1/2,sqrt3/2,0) (1/2,sqrt3/6,sqrt(2/3)),
  // columns its edges from the first corner.
  static const double kRinv[3][3] = {
      {1, -1 / kS3, -1 / (3 * kS23)}, {0, 2 / kS3, -1 / (3 * kS23)}, {0, 0, 1 / kS23}};
  double e[3][3], j[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e[r][c] = p[3 * (c + 1) + r] - p[r];
  double f = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      j[r][c] = e[r][0] * kRinv[0][c] + e[r][1] * kRinv[1][c] + e[r][2] * kRinv[2][c];
      f += j[r][c] * j[r][c];
    }
  double det = j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) -
               j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0]) +
               j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
  return f > 0 ? 3 * std::pow(std::fabs(det), 2. / 3.) / f : 0;
}

// The measures of the elements of dimension `dim`, entity by entity.
void measure(const mesh::Mesh& m, int dim, bool icn, std::vector<ElementQuality>& out) {
  mesh::NodeIndex nodes(m);
  for (const mesh::MeshEntity& e : m.entities()) {
    if (e.dim != dim) continue;
    for (const mesh::ElementBlock& b : e.blocks) {
      const mesh::ElementType& t = mesh::elementType(b.type);
      bool simplex = t.family == mesh::Family::Line || t.family == mesh::Family::Triangle ||
                     t.family == mesh::Family::Tetrahedron;
      if (!simplex || t.order != 1)
        throw ScriptError(
            fmt::format("Plugin(AnalyseMeshQuality): {} elements (curved or not simplices) are not "
                        "implemented yet",
                        t.name));
      double p[12];
      for (size_t el = 0; el < b.size(); ++el) {
        for (int n = 0; n < t.numNodes; ++n)
          std::copy_n(nodes.xyz(b.nodes[el * size_t(t.numNodes) + size_t(n)]), 3, p + 3 * n);
        double j = simplexJacobian(t.numNodes, p);
        double q = 0;
        if (icn && dim == 2 && j != 0) q = std::fabs(mesh::elementSICN(t.family, p));
        if (icn && dim == 3 && j != 0) q = tetICN(p);
        out.push_back({dim, b.tags[el], j, j, q});
      }
    }
  }
}

void printStatistics(const std::vector<ElementQuality>& d, bool icn, PluginHost& host) {
  if (d.empty()) return host.info("No stat to print");
  double infJ = 1e10, supJ = -1e10, avgJ = 0, infR = 1e10, supR = -1e10, avgR = 0;
  for (const ElementQuality& q : d) {
    infJ = std::min(infJ, q.minJ), supJ = std::max(supJ, q.minJ), avgJ += q.minJ;
    infR = std::min(infR, q.ratio()), supR = std::max(supR, q.ratio()), avgR += q.ratio();
  }
  double n = double(d.size());
  host.info(fmt::format("minJ      = {:>8}, {:>8}, {:>8} (min, avg, max)",
                        fmt::format("{:.3g}", infJ), fmt::format("{:.3g}", avgJ / n),
                        fmt::format("{:.3g}", supJ)));
  host.info(fmt::format("minJ/maxJ = {:>8}, {:>8}, {:>8} (worst, avg, best)",
                        fmt::format("{:.3g}", infR), fmt::format("{:.3g}", avgR / n),
                        fmt::format("{:.3g}", supR)));
  if (!icn) return;
  double infI = d[0].icn, supI = d[0].icn, avgI = 0;
  for (const ElementQuality& q : d)
    infI = std::min(infI, q.icn), supI = std::max(supI, q.icn), avgI += q.icn;
  host.info(fmt::format("ICN       = {:>8}, {:>8}, {:>8} (worst, avg, best)",
                        fmt::format("{:.3g}", infI), fmt::format("{:.3g}", avgI / n),
                        fmt::format("{:.3g}", supI)));
}

// An ElementData view named `name` with one value per element of dimension `dim`.
void addQualityView(PluginHost& host, const std::vector<ElementQuality>& d, int dim,
                    const std::string& name, double (*value)(const ElementQuality&)) {
  std::map<mesh::Tag, double> byTag;
  for (const ElementQuality& q : d)
    if (q.dim == dim) byTag[q.tag] = value(q);
  if (byTag.empty()) return;
  auto v = std::make_shared<ModelData>(ModelKind::ElementData);
  v->name = name;
  ModelStep& st = v->step(0);
  st.numComp = 1;
  for (auto [tag, val] : byTag) {
    *st.addRecord(tag, 1) = val;
    st.noteLastRecord();
  }
  st.partitions.push_back(1);
  v->finalize(host.mesh());
  host.addView(v, name + ".msh");
}

}  // namespace

void runAnalyseMeshQuality(const PluginValues& v, PluginHost& host) {
  bool jac = v.number("JacobianDeterminant") != 0, icn = v.number("ICNMeasure") != 0;
  if (v.number("IGEMeasure") != 0)
    throw ScriptError("Plugin(AnalyseMeshQuality): IGEMeasure is not implemented yet");
  if (v.number("HidingThreshold") < 99 && (jac || icn))
    throw ScriptError(
        "Plugin(AnalyseMeshQuality): HidingThreshold (hiding elements) is not implemented yet");
  const mesh::Mesh& m = host.mesh();
  int modelDim = 0;
  for (const mesh::MeshEntity& e : m.entities()) modelDim = std::max(modelDim, e.dim);
  int asked = v.integer("DimensionOfElements");
  if (asked < 0 || asked > 4) asked = modelDim;
  std::vector<ElementQuality> d;
  for (int dim = 1; dim <= 3 && dim <= modelDim; ++dim) {
    if (!((asked == 4 && dim > 1) || dim == asked)) continue;
    host.info(fmt::format("Computing Jacobian for {}D elements...", dim));
    measure(m, dim, icn, d);
  }
  printStatistics(d, icn, host);
  if (v.number("CreateView") == 0) return;
  for (int dim = 1; dim <= 3; ++dim) {
    if (!((asked == 4 && dim > 1) || dim == asked)) continue;
    if (jac)
      addQualityView(host, d, dim, fmt::format("minJ/maxJ {}D", dim),
                     [](const ElementQuality& q) { return q.ratio(); });
    if (icn)
      addQualityView(host, d, dim, fmt::format("ICN {}D", dim),
                     [](const ElementQuality& q) { return q.icn; });
  }
}

}  // namespace geovm::post
