// Plugins ModulusPhase and HarmonicToTime, as Gmsh 4.8.4's: the time steps RealPart and
// ImaginaryPart of a view read as a complex field. ModulusPhase replaces them in place
// by the modulus and the phase (atan2) and renames the view "<name>_ModulusPhase.pos"
// (Gmsh 4.8.4 appends ".pos" to the name itself); on a mesh-based view as Gmsh's walk
// of the mesh's elements: node data once per node, element-node data per node of each
// element, element data once per node of the element (so, as in Gmsh, a triangle's
// value is transformed three times over). HarmonicToTime makes a new view
// "<name>_HarmonicToTime" of NumSteps steps, Re cos(p) +- Im sin(p) with
// p = 2 Pi NumPeriods k / NumSteps (the sign of TimeSign; p = 0 when Frequency is 0),
// at times 2 Pi NumPeriods k / Frequency / NumSteps, as Gmsh computes them.
#include <fmt/format.h>

#include <cmath>

#include "mesh/element_types.h"

#include "post/plugins/numerical.h"

namespace geovm::post {

namespace {

// Whether both steps exist (Gmsh's error otherwise).
bool checkParts(PluginHost& host, int re, int im, int steps) {
  if (re < 0 || re >= steps || im < 0 || im >= steps) {
    host.error("Wrong real or imaginary part index");
    return false;
  }
  return true;
}

// (vr, vi) -> (modulus, phase) for `n` components.
void toModulusPhase(double* vr, double* vi, int n) {
  for (int c = 0; c < n; ++c) {
    double modulus = std::sqrt(vr[c] * vr[c] + vi[c] * vi[c]), phase = std::atan2(vi[c], vr[c]);
    vr[c] = modulus;
    vi[c] = phase;
  }
}

// ModulusPhase on a mesh-based view (steps re and im both present).
void modulusPhaseModel(ModelData& d, int re, int im, const mesh::Mesh& m) {
  ModelStep &sr = d.steps[size_t(re)], &si = d.steps[size_t(im)];
  std::vector<int64_t> ir = sr.recordIndex(), ii = si.recordIndex();
  auto find = [](const std::vector<int64_t>& idx, mesh::Tag t) {
    return t < idx.size() ? idx[t] : int64_t(-1);
  };
  std::vector<char> done(sr.size(), 0);
  int nc = std::min(sr.numComp, si.numComp);
  for (const mesh::MeshEntity& e : m.entities())
    for (const mesh::ElementBlock& b : e.blocks) {
      int nn = mesh::elementType(b.type).numNodes;
      for (size_t k = 0; k < b.size(); ++k) {
        const mesh::Tag* en = &b.nodes[k * size_t(nn)];
        if (d.kind == ModelKind::NodeData) {
          bool all = true;
          for (int n = 0; n < nn && all; ++n) all = find(ir, en[n]) >= 0 && find(ii, en[n]) >= 0;
          for (int n = 0; n < nn && all; ++n) {
            size_t r = size_t(ir[en[n]]);
            if (!done[r]) toModulusPhase(sr.record(r), si.record(size_t(ii[en[n]])), nc);
            done[r] = 1;
          }
          continue;
        }
        int64_t r = find(ir, b.tags[k]), i = find(ii, b.tags[k]);
        if (r < 0 || i < 0) continue;
        bool perNode = d.kind == ModelKind::ElementNodeData;
        if (perNode && (sr.recordMult(size_t(r)) != nn || si.recordMult(size_t(i)) != nn)) continue;
        for (int n = 0; n < nn; ++n)
          toModulusPhase(sr.record(size_t(r)) + (perNode ? n * sr.numComp : 0),
                         si.record(size_t(i)) + (perNode ? n * si.numComp : 0), nc);
      }
    }
  sr.recomputeMinMax();
  si.recomputeMinMax();
  d.finalize(m);
}

}  // namespace

void runModulusPhase(const PluginValues& v, PluginHost& host) {
  int re = v.integer("RealPart"), im = v.integer("ImaginaryPart");
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  if (!checkParts(host, re, im, host.view(index).data->numTimeSteps)) return;
  View& view = host.view(index);
  if (ModelData* m = view.model()) {
    if (m->hasStep(re) && m->hasStep(im)) modulusPhaseModel(*m, re, im, host.mesh());
    m->name += "_ModulusPhase.pos";
    return;
  }
  ListData* d = view.list();
  forEachListElement(*d, [&](const ListElement& e) {
    if (re >= e.steps || im >= e.steps) return;
    for (int n = 0; n < e.nodes; ++n) toModulusPhase(e.value(re, n), e.value(im, n), e.numComp);
  });
  d->name += "_ModulusPhase.pos";
  d->finalize();
}

void runHarmonicToTime(const PluginValues& v, PluginHost& host) {
  int re = v.integer("RealPart"), im = v.integer("ImaginaryPart");
  int steps = v.integer("NumSteps"), periods = v.integer("NumPeriods");
  double sign = v.number("TimeSign") > 0 ? 1. : -1., frequency = v.number("Frequency");
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  std::shared_ptr<const ListData> d = host.listData(index);
  if (!checkParts(host, re, im, d->numTimeSteps)) return;
  if (steps <= 0) return host.error("nSteps should be > 0");
  auto out = std::make_shared<ListData>();
  std::vector<double> coords, vals;
  forEachListElement(*d, [&](const ConstListElement& e) {
    if (re >= e.steps || im >= e.steps) return;
    interleavedCoords(e, coords);
    vals.clear();
    for (int k = 0; k < steps; ++k) {
      double p = frequency != 0 ? 2 * M_PI * periods * k / steps : 0.;
      for (int n = 0; n < e.nodes; ++n)
        for (int c = 0; c < e.numComp; ++c)
          vals.push_back(e.value(re, n)[c] * std::cos(p) + sign * e.value(im, n)[c] * std::sin(p));
    }
    out->addElement(e.list, d->lists[e.list].order2, coords, vals);
  });
  for (int k = 0; k < steps; ++k)
    out->time.push_back(frequency != 0 ? 2 * M_PI * periods * k / frequency / double(steps) : 0.);
  addNamedView(host, out, d->name + "_HarmonicToTime");
}

}  // namespace geovm::post
