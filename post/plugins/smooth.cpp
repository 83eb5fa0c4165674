// Plugin(Smooth), as Gmsh 4.8.4's, in place on a list-based view: every node of every
// element (points left out) gets the average of the values (all steps and components)
// of the element nodes at the same place, nodes within 1e-8 of the view's size being
// the same place (Gmsh's xyzv tolerance, with the scene's size there). A place met
// first with another number of values keeps those (Gmsh's smooth_data ignores the rest).
// On a mesh-based view, as Gmsh's: element data and element-node data become node data,
// each node holding the mean of the values its elements give it (the element's value,
// or its value at that node), counted over every element with a value; node data is
// left as it is.
#include <cmath>
#include <map>

#include "mesh/element_types.h"

#include "post/plugins/numerical.h"

namespace geovm::post {

namespace {

struct Place {
  double x, y, z;
};

// Gmsh's lexicographic order with a tolerance.
struct PlaceLess {
  double eps;
  bool operator()(const Place& a, const Place& b) const {
    if (b.x - a.x > eps) return true;
    if (a.x - b.x > eps) return false;
    if (b.y - a.y > eps) return true;
    if (a.y - b.y > eps) return false;
    return b.z - a.z > eps;
  }
};

struct Average {
  std::vector<double> vals;
  int count = 0;
};

// Smooth on a mesh-based view: element values averaged at the nodes.
void smoothModel(ModelData& d, const mesh::Mesh& m) {
  if (d.kind == ModelKind::NodeData) return;
  bool perNode = d.kind == ModelKind::ElementNodeData;
  for (ModelStep& st : d.steps) {
    std::vector<int64_t> idx = st.recordIndex();
    std::map<mesh::Tag, Average> sums;  // by node tag: the sum, then the number of elements
    for (const mesh::MeshEntity& e : m.entities())
      for (const mesh::ElementBlock& b : e.blocks) {
        int nn = mesh::elementType(b.type).numNodes;
        for (size_t k = 0; k < b.size(); ++k) {
          int64_t r = b.tags[k] < idx.size() ? idx[b.tags[k]] : -1;
          if (r < 0) continue;
          const double* v = st.record(size_t(r));
          int mult = st.recordMult(size_t(r));
          for (int n = 0; n < nn; ++n) {
            Average& a = sums[b.nodes[k * size_t(nn) + size_t(n)]];
            a.vals.resize(size_t(st.numComp), 0.);
            ++a.count;
            if (perNode && n >= mult) continue;
            for (int c = 0; c < st.numComp; ++c)
              a.vals[size_t(c)] += v[(perNode ? n : 0) * st.numComp + c];
          }
        }
      }
    ModelStep out;
    out.time = st.time;
    out.numComp = st.numComp;
    out.partitions = st.partitions;
    for (const auto& [tag, a] : sums) {
      double* v = out.addRecord(tag, 1);
      for (int c = 0; c < st.numComp; ++c) v[c] = a.vals[size_t(c)] / a.count;
      out.noteLastRecord();
    }
    st = std::move(out);
  }
  d.kind = ModelKind::NodeData;
  d.finalize(m);
}

}  // namespace

void runSmooth(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  if (ModelData* md = host.view(index).model()) return smoothModel(*md, host.mesh());
  ListData* d = host.view(index).list();
  const BBox& b = d->bbox;
  double size = b.empty() ? 0
                          : std::sqrt((b.max[0] - b.min[0]) * (b.max[0] - b.min[0]) +
                                      (b.max[1] - b.min[1]) * (b.max[1] - b.min[1]) +
                                      (b.max[2] - b.min[2]) * (b.max[2] - b.min[2]));
  std::map<Place, Average, PlaceLess> places(PlaceLess{size * 1e-8});
  std::vector<double> vals;
  // The node's values, step by step, as one vector.
  auto nodeValues = [&](const ListElement& e, int n) {
    vals.clear();
    for (int s = 0; s < e.steps; ++s)
      vals.insert(vals.end(), e.value(s, n), e.value(s, n) + e.numComp);
  };
  forEachListElement(*d, [&](const ListElement& e) {
    if (e.nodes < 2) return;
    for (int n = 0; n < e.nodes; ++n) {
      nodeValues(e, n);
      Average& a = places[Place{e.x(n), e.y(n), e.z(n)}];
      if (a.count == 0) a.vals.assign(vals.size(), 0.);
      if (a.vals.size() != vals.size()) continue;
      double w1 = double(a.count) / (a.count + 1), w2 = 1. / (a.count + 1);
      for (size_t i = 0; i < vals.size(); ++i) a.vals[i] = w1 * a.vals[i] + w2 * vals[i];
      ++a.count;
    }
  });
  forEachListElement(*d, [&](const ListElement& e) {
    if (e.nodes < 2) return;
    for (int n = 0; n < e.nodes; ++n) {
      const Average& a = places[Place{e.x(n), e.y(n), e.z(n)}];
      if (a.vals.size() != size_t(e.steps) * size_t(e.numComp)) continue;
      for (int s = 0; s < e.steps; ++s)
        std::copy(a.vals.begin() + s * e.numComp, a.vals.begin() + (s + 1) * e.numComp,
                  e.value(s, n));
    }
  });
  d->finalize();
}

}  // namespace geovm::post
