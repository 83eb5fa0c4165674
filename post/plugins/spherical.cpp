// Plugins SphericalRaise and LongitudeLatitude, as Gmsh 4.8.4's, in place on list-based
// views. SphericalRaise moves each node along the radius from (Xc, Yc, Zc) by
// Offset + Raise * value (the scalar of the node's value: vector norm, von Mises);
// LongitudeLatitude maps each node (x, y, z) to (longitude, latitude, 0) in degrees,
// turns vectors into the local (east, north, up) frame, shifts elements straddling the
// date line by 360 degrees and sets the view's box to the longitudes and latitudes
// met. As in Gmsh, both visit the elements once per time step but a list-based view's
// nodes move only at step 0 (Gmsh's setNode ignores the others): SphericalRaise raises
// by the values of step 0 whatever TimeStep (only checked); LongitudeLatitude turns the
// vectors of step s > 0 by the angles of the nodes already mapped, and widens the box
// with them, as Gmsh does.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "post/plugins/numerical.h"

namespace geovm::post {

void runSphericalRaise(const PluginValues& v, PluginHost& host) {
  double c[3] = {v.number("Xc"), v.number("Yc"), v.number("Zc")};
  double raise = v.number("Raise"), offset = v.number("Offset");
  int timeStep = v.integer("TimeStep");
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  if (timeStep < 0 || timeStep > host.view(index).data->numTimeSteps - 1)
    return host.error(fmt::format("Invalid TimeStep ({}) in view", timeStep));
  ListData* d = inPlaceList(host, index, "SphericalRaise");
  if (!d) return;
  if (d->numTimeSteps > 0)
    forEachListElement(*d, [&](const ListElement& e) {
      for (int n = 0; n < e.nodes; ++n) {
        double r[3] = {e.x(n) - c[0], e.y(n) - c[1], e.z(n) - c[2]};
        double len = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        if (len > 0)
          for (double& a : r) a /= len;
        double coef = offset + raise * scalarOf(e.numComp, e.value(0, n));
        e.x(n) += coef * r[0];
        e.y(n) += coef * r[1];
        e.z(n) += coef * r[2];
      }
    });
  d->finalize();
}

namespace {

// One pass of LongitudeLatitude over the elements at step `step` (the nodes move at
// step 0 only); widens the box (degrees) with the nodes' longitudes and latitudes.
void projectStep(ListData& d, int step, double box[4]) {
  forEachListElement(d, [&](const ListElement& e) {
    if (step >= e.steps) return;
    double lonMin = M_PI, lonMax = -M_PI;
    for (int n = 0; n < e.nodes; ++n) {
      double x = e.x(n), y = e.y(n), z = e.z(n);
      double lat = std::asin(z / std::sqrt(x * x + y * y + z * z)), lon = std::atan2(y, x);
      lonMin = std::min(lon, lonMin);
      lonMax = std::max(lon, lonMax);
      box[0] = std::min(lon * 180 / M_PI, box[0]);
      box[1] = std::max(lon * 180 / M_PI, box[1]);
      box[2] = std::min(lat * 180 / M_PI, box[2]);
      box[3] = std::max(lat * 180 / M_PI, box[3]);
      if (step == 0) e.x(n) = lon * 180 / M_PI, e.y(n) = lat * 180 / M_PI, e.z(n) = 0;
      if (e.numComp == 3) {
        double* val = e.value(step, n);
        double a = val[0], b = val[1], c = val[2];
        double h = std::cos(lon) * a + std::sin(lon) * b;
        val[0] = -std::sin(lon) * a + std::cos(lon) * b;
        val[1] = -std::sin(lat) * h + std::cos(lat) * c;
        val[2] = std::cos(lat) * h + std::sin(lat) * c;
      }
    }
    if (step == 0 && lonMax - lonMin > M_PI)  // across the date line
      for (int n = 0; n < e.nodes; ++n)
        if (lonMax * 180 / M_PI - e.x(n) > 180) e.x(n) += 360;
  });
}

}  // namespace

void runLongitudeLatitude(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  ListData* d = inPlaceList(host, index, "LongitudeLatitude");
  if (!d) return;
  double box[4] = {180, -180, 90, -90};  // longitudes, then latitudes
  for (int s = 0; s < d->numTimeSteps; ++s) projectStep(*d, s, box);
  d->finalize();
  d->bbox = BBox();
  d->bbox.add(box[0], box[2], 0);
  d->bbox.add(box[1], box[3], 0);
}

}  // namespace geovm::post
