// Plugin(ModifyComponents) on a mesh-based view, as Gmsh's PViewDataGModel walk: the
// elements of the mesh's entities in order, skipping those without a value; node data
// is changed once per node (the first element reaching it), element data once per node
// of the element with the value as changed by the previous node (so "v0 + 1" on a
// triangle's value adds 3, as in Gmsh), element-node data per node of each element.
#include <array>

#include "mesh/element_types.h"
#include "mesh/fields/field_expr.h"
#include "post/plugins/plugin.h"

namespace geovm::post {

namespace {

// One step being changed, with its records by tag and those of the other step.
struct StepWalk {
  ModelStep& st;
  const ModelStep* other;  // w0..w8 (nullptr: the values before the change)
  std::vector<int64_t> idx, otherIdx;
  std::vector<char> done;  // node data: the records changed already

  int64_t find(const std::vector<int64_t>& in, mesh::Tag t) const {
    return t < in.size() ? in[t] : -1;
  }
};

// Evaluates the expressions at one node: vars holds Time, TimeStep and gets v and w.
void evalNode(const double* xyz, double* val, int nc, const double* w, int nw,
              const std::vector<mesh::FieldExpression>& f, const std::vector<bool>& set,
              std::array<double, 20>& vars) {
  std::fill(vars.begin() + 2, vars.end(), 0.);
  std::copy(val, val + std::min(nc, 9), vars.begin() + 2);
  if (w)
    std::copy(w, w + std::min(nw, 9), vars.begin() + 11);
  else
    std::copy(val, val + std::min(nc, 9), vars.begin() + 11);
  double res[9];
  for (int c = 0; c < nc && c < 9; ++c)
    res[c] =
        set[size_t(c)] ? f[size_t(c)].eval(xyz[0], xyz[1], xyz[2], nullptr, vars.data()) : val[c];
  std::copy(res, res + std::min(nc, 9), val);
}

}  // namespace

void modifyModel(ModelData& d, const ModelData* other, int timeStep, int otherTs,
                 const std::vector<mesh::FieldExpression>& f, const std::vector<bool>& set,
                 PluginHost& host) {
  const mesh::Mesh& m = host.mesh();
  mesh::NodeIndex nodes(m);
  for (int s = 0; s < int(d.steps.size()); ++s) {
    if (!d.hasStep(s) || (timeStep >= 0 && s != timeStep)) continue;
    int s2 = otherTs < 0 ? s : otherTs;
    const ModelStep* o = other && other->hasStep(s2) ? &other->steps[size_t(s2)] : nullptr;
    if (!other && s2 != s) o = d.hasStep(s2) ? &d.steps[size_t(s2)] : nullptr;
    StepWalk w{d.steps[size_t(s)], o, {}, {}, {}};
    w.idx = w.st.recordIndex();
    if (o) w.otherIdx = o->recordIndex();
    w.done.assign(w.st.size(), 0);
    std::array<double, 20> vars{};
    vars[0] = w.st.time;
    vars[1] = s;
    int nc = w.st.numComp, nw = o ? o->numComp : nc;
    for (const mesh::MeshEntity& e : m.entities())
      for (const mesh::ElementBlock& b : e.blocks) {
        int nn = mesh::elementType(b.type).numNodes;
        for (size_t k = 0; k < b.size(); ++k) {
          const mesh::Tag* en = &b.nodes[k * size_t(nn)];
          if (d.kind == ModelKind::NodeData) {
            bool all = true;
            for (int n = 0; n < nn && all; ++n) all = w.find(w.idx, en[n]) >= 0 && nodes.has(en[n]);
            if (!all) continue;
            for (int n = 0; n < nn; ++n) {
              size_t r = size_t(w.idx[en[n]]);
              if (w.done[r]) continue;
              w.done[r] = 1;
              int64_t ro = o ? w.find(w.otherIdx, en[n]) : -1;
              evalNode(nodes.xyz(en[n]), w.st.record(r), nc,
                       ro >= 0 ? o->record(size_t(ro)) : nullptr, nw, f, set, vars);
            }
            continue;
          }
          int64_t r = w.find(w.idx, b.tags[k]);
          if (r < 0) continue;
          bool perNode = d.kind == ModelKind::ElementNodeData;
          if (perNode && w.st.recordMult(size_t(r)) != nn) continue;
          int64_t ro = o ? w.find(w.otherIdx, b.tags[k]) : -1;
          for (int n = 0; n < nn; ++n) {
            if (!nodes.has(en[n])) continue;
            double* val = w.st.record(size_t(r)) + (perNode ? n * nc : 0);
            const double* wv = nullptr;
            if (ro >= 0)
              wv =
                  o->record(size_t(ro)) + (perNode && o->recordMult(size_t(ro)) == nn ? n * nw : 0);
            evalNode(nodes.xyz(en[n]), val, nc, wv, nw, f, set, vars);
          }
        }
      }
    w.st.recomputeMinMax();
  }
  d.finalize(m);
}

}  // namespace geovm::post
