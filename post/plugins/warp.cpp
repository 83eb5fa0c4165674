// Plugins Warp and Transform (at the end), as Gmsh 4.8.4's. Warp: the nodes of a list-based view
// move by `Factor` times the vectors of step `TimeStep` of `OtherView` (the same elements, node by
// node), or, when both View and OtherView are < 0, by the surface normals of the view's triangles
// and quadrangles (averaged at shared points within `SmoothingAngle` degrees) times the
// view's scalar value at step 0. Points never move; list-based views have one set of
// coordinates for every step. Normals are kept as Gmsh keeps them, quantized to signed
// bytes (127 per unit), so the displacements agree with its to the same precision.
// On mesh-based views both move the session mesh's nodes, as Gmsh's (warpModelView,
// transformModelView).
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <tuple>

#include "mesh/element_types.h"
#include "post/plugins/list_elements.h"
#include "post/plugins/plugin.h"
#include "post/views/model_data.h"

namespace geovm::post {

namespace {

signed char toByte(double f) {
  float c = float(f) * 127.f;
  return c > 127.f ? 127 : c < -127.f ? -127 : static_cast<signed char>(int(c));
}
double fromByte(signed char c) { return float(c) / 127.f; }

void normal3(const double* x, const double* y, const double* z, double n[3]) {
  double t1[3] = {x[1] - x[0], y[1] - y[0], z[1] - z[0]};
  double t2[3] = {x[2] - x[0], y[2] - y[0], z[2] - z[0]};
  n[0] = t1[1] * t2[2] - t1[2] * t2[1];
  n[1] = t1[2] * t2[0] - t1[0] * t2[2];
  n[2] = t1[0] * t2[1] - t1[1] * t2[0];
  double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (l > 0)
    for (int k = 0; k < 3; ++k) n[k] /= l;
}

// Normals averaged by point, in clusters of normals within `tol` degrees of each other
// (Gmsh's smooth_normals: points equal within 1e-6, at most 100 clusters per point and
// 100 normals per cluster, the running average stored as bytes).
class SmoothNormals {
 public:
  explicit SmoothNormals(double tol) : tol_(float(tol)) {}
  void add(const double p[3], const double n[3]) {
    std::vector<Cluster>& cs = points_[key(p)];
    Byte3 b = {toByte(n[0]), toByte(n[1]), toByte(n[2])};
    if (cs.size() > 100) return;
    for (Cluster& c : cs)
      if (tol_ >= 180.f || std::fabs(angle(c.n, b)) < tol_) {
        if (c.nb < 100) {
          float c1 = float(c.nb) / float(c.nb + 1), c2 = 1.f / float(c.nb + 1);
          for (int k = 0; k < 3; ++k)
            c.n[k] = static_cast<signed char>(int(c1 * float(c.n[k]) + c2 * float(b[k])));
          ++c.nb;
        }
        return;
      }
    cs.push_back({b, 0});
  }
  // The smoothed normal at p of the cluster within tol of n (n unchanged if none).
  void get(const double p[3], double n[3]) const {
    auto it = points_.find(key(p));
    if (it == points_.end()) return;
    Byte3 b = {toByte(n[0]), toByte(n[1]), toByte(n[2])};
    for (const Cluster& c : it->second)
      if (std::fabs(angle(c.n, b)) < tol_) {
        for (int k = 0; k < 3; ++k) n[k] = fromByte(c.n[k]);
        return;
      }
  }

 private:
  using Byte3 = std::array<signed char, 3>;
  struct Cluster {
    Byte3 n;
    int nb;
  };
  struct Key {
    float x[3];
  };
  struct Less {
    bool operator()(const Key& a, const Key& b) const {
      for (int k = 0; k < 3; ++k) {
        if (b.x[k] - a.x[k] > 1e-6f) return true;
        if (b.x[k] - a.x[k] < -1e-6f) return false;
      }
      return false;
    }
  };
  static Key key(const double p[3]) { return {{float(p[0]), float(p[1]), float(p[2])}}; }
  // The angle in degrees between two byte normals.
  static float angle(const Byte3& a, const Byte3& b) {
    double u[3], v[3], c[3];
    for (int k = 0; k < 3; ++k) u[k] = fromByte(a[k]), v[k] = fromByte(b[k]);
    auto unit = [](double* w) {
      double l = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      if (l > 0)
        for (int k = 0; k < 3; ++k) w[k] /= l;
    };
    unit(u);
    unit(v);
    c[0] = u[1] * v[2] - u[2] * v[1];
    c[1] = u[2] * v[0] - u[0] * v[2];
    c[2] = u[0] * v[1] - u[1] * v[0];
    double cs = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    double sn = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    return float(std::atan2(sn, cs) * 180. / M_PI);
  }
  float tol_;
  std::map<Key, std::vector<Cluster>, Less> points_;
};

// The elements of the mesh in the order of Gmsh's mesh-based views: entities by
// dimension and tag, elements by family within each; f(block, k, nodes of k, count).
template <class F>
void forEachModelElement(mesh::Mesh& m, F f) {
  std::vector<mesh::MeshEntity*> ents;
  for (mesh::MeshEntity& e : m.entities()) ents.push_back(&e);
  std::sort(ents.begin(), ents.end(),
            [](auto* a, auto* b) { return std::tie(a->dim, a->tag) < std::tie(b->dim, b->tag); });
  for (mesh::MeshEntity* e : ents)
    for (mesh::Family family : mesh::kGmshFamilyOrder)
      for (mesh::ElementBlock& b : e->blocks) {
        if (mesh::elementType(b.type).family != family) continue;
        const int n = b.nodesPerElement();
        for (size_t k = 0; k < b.size(); ++k) f(b, k, &b.nodes[k * size_t(n)], n);
      }
}

// The values of node `nod` of element k of block b in a step of d (index: the step's
// record index), or null where the step has none.
const double* modelValue(const ModelData& d, const ModelStep& st, const std::vector<int64_t>& index,
                         const mesh::ElementBlock& b, size_t k, const mesh::Tag* nodes, int nod) {
  mesh::Tag t = d.kind == ModelKind::NodeData ? nodes[nod] : b.tags[k];
  if (t >= index.size() || index[t] < 0) return nullptr;
  const double* r = st.record(size_t(index[t]));
  return d.kind == ModelKind::ElementNodeData ? r + size_t(nod) * size_t(st.numComp) : r;
}

// Whether element k of block b has data in a step of d (Gmsh's skipElement: every node
// has a record for NodeData, the element has one otherwise).
bool hasData(const ModelData& d, const ModelStep& st, const std::vector<int64_t>& index,
             const mesh::ElementBlock& b, size_t k, const mesh::Tag* nodes, int n) {
  for (int i = 0; i < (d.kind == ModelKind::NodeData ? n : 1); ++i)
    if (!modelValue(d, st, index, b, k, nodes, i)) return false;
  return true;
}

// The nodes' coordinates of the mesh by node tag (null where no node).
std::vector<double*> nodeCoordinates(mesh::Mesh& m) {
  std::vector<double*> xyz(size_t(m.maxNodeTag()) + 1, nullptr);
  for (mesh::MeshEntity& e : m.entities())
    for (size_t i = 0; i < e.numNodes(); ++i) xyz[e.nodeTags[i]] = &e.xyz[3 * i];
  return xyz;
}

// Transform on a mesh-based view, as Gmsh's: x' = A x + T moves (once) every node of
// the mesh's elements that have data in some step of the view, and SwapOrientation
// reverses the elements that have data in its first step. The mesh changes, not the
// view's values; its box stays the entities' (as Gmsh's).
void transformModelView(ModelData& d, mesh::Mesh& m, const double A[3][3], const double T[3],
                        bool swap) {
  std::vector<double*> xyz = nodeCoordinates(m);
  std::vector<char> moved(xyz.size(), 0);
  std::vector<mesh::Tag> tmp;
  for (size_t st = 0; st < d.steps.size(); ++st) {
    if (!d.hasStep(int(st))) continue;
    std::vector<int64_t> index = d.steps[st].recordIndex();
    forEachModelElement(m, [&](mesh::ElementBlock& b, size_t k, mesh::Tag* nodes, int n) {
      if (!hasData(d, d.steps[st], index, b, k, nodes, n)) return;
      for (int i = 0; i < n; ++i) {
        if (moved[nodes[i]]) continue;
        double* p = xyz[nodes[i]];
        double x[3] = {p[0], p[1], p[2]};
        for (int r = 0; r < 3; ++r) p[r] = A[r][0] * x[0] + A[r][1] * x[1] + A[r][2] * x[2] + T[r];
        moved[nodes[i]] = 1;
      }
      if (!swap || st != 0) return;
      std::span<const int> perm = mesh::reversePermutation(b.type);
      if (perm.empty())
        throw DataError(fmt::format("reversing elements of type {} is not implemented",
                                    mesh::elementType(b.type).name));
      tmp.assign(nodes, nodes + n);
      for (int i = 0; i < n; ++i) nodes[i] = tmp[size_t(perm[size_t(i)])];
    });
  }
  d.finalize(m);
}

// Warp on a mesh-based view d1, as Gmsh's: each node of the elements with data (in
// Gmsh's element order, step after step) moves once, by Factor times the vector of
// `d2` at step `timeStep` on the same element and node, or, without d2, by the smoothed
// normal of the surface elements (built from the first step's triangles and
// quadrangles) times d1's scalar value there; nodes first met on other elements move
// by nothing, as in Gmsh.
void warpModelView(ModelData& d1, const ModelData* d2, mesh::Mesh& m, double factor, int timeStep,
                   double angleTol) {
  std::vector<double*> xyz = nodeCoordinates(m);
  std::unique_ptr<SmoothNormals> normals;
  if (!d2) {
    normals = std::make_unique<SmoothNormals>(angleTol);
    std::vector<int64_t> index = d1.hasStep(0) ? d1.steps[0].recordIndex() : std::vector<int64_t>();
    if (d1.hasStep(0))
      forEachModelElement(m, [&](mesh::ElementBlock& b, size_t k, mesh::Tag* nodes, int n) {
        mesh::Family f = mesh::elementType(b.type).family;
        if (f != mesh::Family::Triangle && f != mesh::Family::Quadrangle) return;
        if (!hasData(d1, d1.steps[0], index, b, k, nodes, n)) return;
        double x[3], y[3], z[3], nn[3];
        for (int i = 0; i < 3; ++i)
          x[i] = xyz[nodes[i]][0], y[i] = xyz[nodes[i]][1], z[i] = xyz[nodes[i]][2];
        normal3(x, y, z, nn);
        for (int i = 0; i < (f == mesh::Family::Triangle ? 3 : 4); ++i)
          normals->add(xyz[nodes[i]], nn);
      });
  }
  std::vector<int64_t> index2 =
      d2 ? d2->steps[size_t(timeStep)].recordIndex() : std::vector<int64_t>();
  std::vector<char> moved(xyz.size(), 0);
  for (size_t st = 0; st < d1.steps.size(); ++st) {
    if (!d1.hasStep(int(st))) continue;
    const ModelStep& s1 = d1.steps[st];
    std::vector<int64_t> index = s1.recordIndex();
    forEachModelElement(m, [&](mesh::ElementBlock& b, size_t k, mesh::Tag* nodes, int n) {
      if (n < 2 || !hasData(d1, s1, index, b, k, nodes, n)) return;
      int dim = mesh::elementType(b.type).dim;
      double nn[3] = {0, 0, 0};
      if (normals && dim == 2) {
        double x[3], y[3], z[3];
        for (int i = 0; i < 3; ++i)
          x[i] = xyz[nodes[i]][0], y[i] = xyz[nodes[i]][1], z[i] = xyz[nodes[i]][2];
        normal3(x, y, z, nn);
      }
      for (int i = 0; i < n; ++i) {
        if (moved[nodes[i]]) continue;
        double* p = xyz[nodes[i]];
        double mult = 1, val[3] = {nn[0], nn[1], nn[2]};
        if (normals) {
          if (dim == 2) {
            normals->get(p, val);
            mult = scalarOf(s1.numComp, modelValue(d1, s1, index, b, k, nodes, i));
          }
        } else if (d2->steps[size_t(timeStep)].numComp == 3) {
          const double* w = modelValue(*d2, d2->steps[size_t(timeStep)], index2, b, k, nodes, i);
          for (int c = 0; c < 3; ++c) val[c] = w ? w[c] : 0.;
        }
        for (int c = 0; c < 3; ++c) p[c] += factor * mult * val[c];
        moved[nodes[i]] = 1;
      }
    });
  }
  d1.finalize(m);
}

}  // namespace

void runWarp(const PluginValues& v, PluginHost& host) {
  double factor = v.number("Factor");
  int timeStep = v.integer("TimeStep");
  int iView = v.integer("View"), otherView = v.integer("OtherView");
  int i1 = pluginView(host, iView);
  if (i1 < 0) return;
  if (otherView < 0) otherView = iView;
  int i2 = pluginView(host, otherView);
  if (i2 < 0) return;
  ListData* d1 = host.view(i1).list();
  if (!d1) {
    const ModelData* m2 = host.view(i2).model();
    if (!m2)
      return host.error(
          "Plugin(Warp): a mesh-based view warped by a list-based one is not implemented yet");
    if (timeStep < 0 || timeStep > m2->numTimeSteps - 1)
      return host.error(fmt::format("Invalid TimeStep ({}) in View[{}]", timeStep, i2));
    return warpModelView(*host.view(i1).model(), otherView < 0 ? nullptr : m2, host.editMesh(),
                         factor, timeStep, v.number("SmoothingAngle"));
  }
  std::shared_ptr<const ListData> d2 = host.listData(i2);
  if (d1->numElements() != d2->numElements()) return host.error("Incompatible views");
  if (timeStep < 0 || timeStep > d2->numTimeSteps - 1)
    return host.error(fmt::format("Invalid TimeStep ({}) in View[{}]", timeStep, i2));
  std::unique_ptr<SmoothNormals> normals;
  if (otherView < 0) {
    normals = std::make_unique<SmoothNormals>(v.number("SmoothingAngle"));
    forEachListElement(*d1, [&](const ListElement& e) {
      if (e.shape != kTriangle && e.shape != kQuadrangle) return;
      double n[3];
      normal3(&e.x(0), &e.y(0), &e.z(0), n);
      for (int k = 0; k < (e.shape == kTriangle ? 3 : 4); ++k) {
        double p[3] = {e.x(k), e.y(k), e.z(k)};
        normals->add(p, n);
      }
    });
  }
  std::vector<ConstListElement> others;
  forEachListElement(*d2, [&](const ConstListElement& e) { others.push_back(e); });
  size_t k = 0;
  forEachListElement(*d1, [&](const ListElement& e) {
    const ConstListElement& o = others[k++];
    if (e.nodes < 2) return;
    double n[3] = {0, 0, 0};
    bool surface = e.dim() == 2;
    if (normals && surface) normal3(&e.x(0), &e.y(0), &e.z(0), n);
    for (int i = 0; i < e.nodes; ++i) {
      double mult = 1, val[3] = {n[0], n[1], n[2]};
      if (normals) {
        if (surface) {
          double p[3] = {e.x(i), e.y(i), e.z(i)};
          normals->get(p, val);
          mult = e.steps > 0 ? scalarOf(e.numComp, e.value(0, i)) : 0;
        }
      } else if (o.numComp == 3 && o.nodes == e.nodes && timeStep < o.steps) {
        for (int c = 0; c < 3; ++c) val[c] = o.value(timeStep, i)[c];
      }
      e.x(i) += factor * mult * val[0];
      e.y(i) += factor * mult * val[1];
      e.z(i) += factor * mult * val[2];
    }
  });
  d1->finalize();
}

// Plugin(Transform): x' = A x + T on every node of a list-based view (SwapOrientation
// only reorients mesh-based views in Gmsh, so a list-based view keeps its node order),
// or on the mesh's nodes under a mesh-based view (transformModelView).
void runTransform(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  double A[3][3], T[3] = {v.number("Tx"), v.number("Ty"), v.number("Tz")};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A[i][j] = v.number(fmt::format("A{}{}", i + 1, j + 1));
  ListData* d = host.view(index).list();
  if (!d)
    return transformModelView(*host.view(index).model(), host.editMesh(), A, T,
                              v.number("SwapOrientation") != 0);
  forEachListElement(*d, [&](const ListElement& e) {
    for (int n = 0; n < e.nodes; ++n) {
      double x[3] = {e.x(n), e.y(n), e.z(n)};
      e.x(n) = A[0][0] * x[0] + A[0][1] * x[1] + A[0][2] * x[2] + T[0];
      e.y(n) = A[1][0] * x[0] + A[1][1] * x[1] + A[1][2] * x[2] + T[1];
      e.z(n) = A[2][0] * x[0] + A[2][1] * x[1] + A[2][2] * x[2] + T[2];
    }
  });
  d->finalize();
}

}  // namespace geovm::post
