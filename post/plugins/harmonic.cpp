// Plugins ModulusPhase and HarmonicToTime, as Gmsh 4.8.4's: the time steps RealPart and
// ImaginaryPart of a view read as a complex field. ModulusPhase replaces them in place
// by the modulus and the phase (atan2) and renames the view "<name>_ModulusPhase.pos"
// (Gmsh 4.8.4 appends ".pos" to the name itself). HarmonicToTime makes a new view
// "<name>_HarmonicToTime" of NumSteps steps, Re cos(p) +- Im sin(p) with
// p = 2 Pi NumPeriods k / NumSteps (the sign of TimeSign; p = 0 when Frequency is 0),
// at times 2 Pi NumPeriods k / Frequency / NumSteps, as Gmsh computes them.
#include <fmt/format.h>

#include <cmath>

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

}  // namespace

void runModulusPhase(const PluginValues& v, PluginHost& host) {
  int re = int(v.number("RealPart")), im = int(v.number("ImaginaryPart"));
  int index = pluginView(host, int(v.number("View")));
  if (index < 0) return;
  if (!checkParts(host, re, im, host.view(index).data->numTimeSteps)) return;
  ListData* d = inPlaceList(host, index, "ModulusPhase");
  if (!d) return;
  forEachListElement(*d, [&](const ListElement& e) {
    if (re >= e.steps || im >= e.steps) return;
    for (int n = 0; n < e.nodes; ++n)
      for (int c = 0; c < e.numComp; ++c) {
        double& vr = e.value(re, n)[c];
        double& vi = e.value(im, n)[c];
        double modulus = std::sqrt(vr * vr + vi * vi), phase = std::atan2(vi, vr);
        vr = modulus;
        vi = phase;
      }
  });
  d->name += "_ModulusPhase.pos";
  d->finalize();
}

void runHarmonicToTime(const PluginValues& v, PluginHost& host) {
  int re = int(v.number("RealPart")), im = int(v.number("ImaginaryPart"));
  int steps = int(v.number("NumSteps")), periods = int(v.number("NumPeriods"));
  double sign = v.number("TimeSign") > 0 ? 1. : -1., frequency = v.number("Frequency");
  int index = pluginView(host, int(v.number("View")));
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
