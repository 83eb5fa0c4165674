// Entry points of the numerical plugins (crack.cpp, distance.cpp, differentiate.cpp,
// components.cpp, harmonic.cpp, tensors.cpp, eigenvectors.cpp, smooth.cpp, spherical.cpp,
// streamlines.cpp, gauss_points.cpp, extract_edges.cpp, tetrahedralize.cpp), kept apart from
// plugin.h so the plugin families grow without touching the shared header; and the helpers they
// share to build a list-based view element by element.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "post/plugins/list_elements.h"
#include "post/plugins/plugin.h"

namespace geovm::post {

// Their options, with Gmsh 4.8.4's names and defaults (the rows of plugin.cpp's table).
inline constexpr NumberOption kViewOnlyNum[] = {{"View", -1.}};
inline constexpr NumberOption kCrackNum[] = {
    {"Dimension", 1.}, {"PhysicalGroup", 1.}, {"OpenBoundaryPhysicalGroup", 0.},
    {"NormalX", 0.},   {"NormalY", 0.},       {"NormalZ", 1.}};
inline constexpr NumberOption kDistanceNum[] = {{"PhysicalPoint", 0.},   {"PhysicalLine", 0.},
                                                {"PhysicalSurface", 0.}, {"DistanceType", 0.},
                                                {"MinScale", 0.},        {"MaxScale", 0.}};
inline constexpr NumberOption kExtractEdgesNum[] = {{"Angle", 40.}, {"IncludeBoundary", 1.}};
inline constexpr NumberOption kGaussPointsNum[] = {
    {"Order", 0.}, {"Dimension", 2.}, {"PhysicalGroup", 0.}};
inline constexpr NumberOption kHarmonicToTimeNum[] = {
    {"RealPart", 0.},  {"ImaginaryPart", 1.}, {"NumSteps", 20.}, {"TimeSign", -1.},
    {"Frequency", 1.}, {"NumPeriods", 1.},    {"View", -1.}};
inline constexpr NumberOption kEigenvectorsNum[] = {{"ScaleByEigenvalues", 1.}, {"View", -1.}};
inline constexpr NumberOption kLambda2Num[] = {{"Eigenvalue", 2.}, {"View", -1.}};
inline constexpr NumberOption kModulusPhaseNum[] = {
    {"RealPart", 0.}, {"ImaginaryPart", 1.}, {"View", -1.}};
inline constexpr NumberOption kScal2TensNum[] = {{"NumberOfComponents", 9.},
                                                 {"View0", -1.},
                                                 {"View1", -1.},
                                                 {"View2", -1.},
                                                 {"View3", -1.},
                                                 {"View4", -1.},
                                                 {"View5", -1.},
                                                 {"View6", -1.},
                                                 {"View7", -1.},
                                                 {"View8", -1.}};
inline constexpr NumberOption kScal2VecNum[] = {{"ViewX", -1.}, {"ViewY", -1.}, {"ViewZ", -1.}};
inline constexpr StringOption kNameNewViewStr[] = {{"NameNewView", "NewView"}};
inline constexpr NumberOption kSphericalRaiseNum[] = {
    {"Xc", 0.},     {"Yc", 0.},       {"Zc", 0.},   {"Raise", 1.},
    {"Offset", 0.}, {"TimeStep", 0.}, {"View", -1.}};
inline constexpr NumberOption kStreamLinesNum[] = {
    {"X0", 0.},        {"Y0", 0.},          {"Z0", 0.},         {"X1", 1.},
    {"Y1", 0.},        {"Z1", 0.},          {"X2", 0.},         {"Y2", 1.},
    {"Z2", 0.},        {"NumPointsU", 10.}, {"NumPointsV", 1.}, {"DT", 0.1},
    {"MaxIter", 100.}, {"TimeStep", 0.},    {"View", -1.},      {"OtherView", -1.}};
inline constexpr NumberOption kParticlesNum[] = {
    {"X0", 0.}, {"Y0", 0.}, {"Z0", 0.},  {"X1", 1.},          {"Y1", 0.},         {"Z1", 0.},
    {"X2", 0.}, {"Y2", 1.}, {"Z2", 0.},  {"NumPointsU", 10.}, {"NumPointsV", 1.}, {"A2", 1.},
    {"A1", 0.}, {"A0", 0.}, {"DT", 0.1}, {"MaxIter", 100.},   {"TimeStep", 0.},   {"View", -1.}};

void runCrack(const PluginValues& v, PluginHost& host);
void runCurl(const PluginValues& v, PluginHost& host);
void runDistance(const PluginValues& v, PluginHost& host);
void runDivergence(const PluginValues& v, PluginHost& host);
void runEigenvalues(const PluginValues& v, PluginHost& host);
void runEigenvectors(const PluginValues& v, PluginHost& host);
void runExtractEdges(const PluginValues& v, PluginHost& host);
void runGaussPoints(const PluginValues& v, PluginHost& host);
void runGradient(const PluginValues& v, PluginHost& host);
void runHarmonicToTime(const PluginValues& v, PluginHost& host);
void runLambda2(const PluginValues& v, PluginHost& host);
void runLongitudeLatitude(const PluginValues& v, PluginHost& host);
void runModulusPhase(const PluginValues& v, PluginHost& host);
void runParticles(const PluginValues& v, PluginHost& host);
void runScal2Tens(const PluginValues& v, PluginHost& host);
void runScal2Vec(const PluginValues& v, PluginHost& host);
void runSmooth(const PluginValues& v, PluginHost& host);
void runSphericalRaise(const PluginValues& v, PluginHost& host);
void runStreamLines(const PluginValues& v, PluginHost& host);
void runTetrahedralize(const PluginValues& v, PluginHost& host);

// The list of a shape holding `numComp` components per node (1, 3 or 9), or -1 for
// another count (Gmsh's incrementList gives no list then and the element is skipped).
// Second-order elements stay second order in the new views (the caller passes the
// input list's order): Gmsh 4.8.4 appends them to the first-order list of their shape,
// which garbles that list (its elements no longer have one size), so there is no Gmsh
// result to follow.
inline int listOf(Shape s, int numComp) {
  return numComp == 1 ? 3 * s : numComp == 3 ? 3 * s + 1 : numComp == 9 ? 3 * s + 2 : -1;
}

// The interleaved node coordinates (x1 y1 z1 x2 ...) of an element, as addElement takes.
template <class E>
void interleavedCoords(const E& e, std::vector<double>& out) {
  out.clear();
  for (int n = 0; n < e.nodes; ++n) out.insert(out.end(), {e.x(n), e.y(n), e.z(n)});
}

// Names, finalizes and adds a new view "<name>" from file "<name>.pos"; its index.
int addNamedView(PluginHost& host, const std::shared_ptr<ListData>& out, const std::string& name);

// The tensor elements of `d` mapped to three new views "<name>_Min<what>", "_Mid<what>" and
// "_Max<what>" on the same elements (scalar lists for offset 0, vector lists for 1):
// node(tensor, vals) appends to vals[0..2] the values of each at every step and node.
template <class F>
void tensorsToMinMidMax(PluginHost& host, const ListData& d, int offset, const std::string& what,
                        F node) {
  std::shared_ptr<ListData> out[3] = {std::make_shared<ListData>(), std::make_shared<ListData>(),
                                      std::make_shared<ListData>()};
  std::vector<double> coords, vals[3];
  forEachListElement(d, [&](const ConstListElement& e) {
    if (e.numComp != 9) return;
    interleavedCoords(e, coords);
    for (auto& vv : vals) vv.clear();
    for (int s = 0; s < e.steps; ++s)
      for (int n = 0; n < e.nodes; ++n) node(e.value(s, n), vals);
    for (int k = 0; k < 3; ++k)
      out[k]->addElement(3 * e.shape + offset, d.lists[e.list].order2, coords, vals[k]);
  });
  const char* which[3] = {"_Min", "_Mid", "_Max"};
  for (int k = 0; k < 3; ++k) {
    out[k]->time = d.time;
    addNamedView(host, out[k], d.name + which[k] + what);
  }
}

// The view `index` as list data when it is list-based; otherwise an error saying that
// plugin `plugin` (executed in place) does not work on mesh-based views yet: nullptr.
ListData* inPlaceList(PluginHost& host, int index, const char* plugin);

}  // namespace geovm::post
