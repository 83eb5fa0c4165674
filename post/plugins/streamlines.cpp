// Plugins StreamLines and Particles, as Gmsh 4.8.4's. StreamLines: points of the grid (X0,Y0,Z0) +
// u (X1-X0, ...)
// + v (X2-X0, ...) (NumPointsU x NumPointsV, u and v from 0 to 1) carried through the
// vector view `View` by MaxIter steps of the classical Runge-Kutta scheme of step DT,
// the velocity interpolated at each stage where Probe finds it (zero outside the view).
// Without OtherView the new view "<name>_StreamLines" holds one vector point per start
// point whose steps are the displacements from the start (shown as displacements,
// View.VectorType 5); with OtherView, one scalar line per iteration carrying OtherView's
// values (all its steps) at both ends. TimeStep < 0 follows an unsteady flow: the step
// nearest the current time T0 + DT * iteration, whose times become the new view's.
// Particles: the same grid's points moved by A2 x'' + A1 x' + A0 x = F (F the vector
// view at step TimeStep, x' = 0 at the start) with Newmark's constant-acceleration
// scheme of step DT, MaxIter steps: "<name>_Particles", one vector point per particle
// whose steps are the displacements, shown as displacements.
#include <fmt/format.h>

#include <algorithm>

#include "post/plugins/numerical.h"
#include "post/plugins/probe.h"

namespace geovm::post {

namespace {

// The grid point (iu, iv).
void gridPoint(const PluginValues& v, int iu, int iv, double X[3]) {
  int nu = v.integer("NumPointsU"), nv = v.integer("NumPointsV");
  double u = nu > 1 ? double(iu) / (nu - 1.) : 0., w = nv > 1 ? double(iv) / (nv - 1.) : 0.;
  const char* names[3][3] = {{"X0", "Y0", "Z0"}, {"X1", "Y1", "Z1"}, {"X2", "Y2", "Z2"}};
  for (int k = 0; k < 3; ++k) {
    double p0 = v.number(names[0][k]);
    X[k] = p0 + u * (v.number(names[1][k]) - p0) + w * (v.number(names[2][k]) - p0);
  }
}

// One Runge-Kutta step of X through the velocity of step `step`.
void rungeKutta(const ViewProbe& probe, int step, double dt, double X[3]) {
  std::vector<double> vals;
  auto velocity = [&](const double* p, double* out) {
    probe.search(3, p, vals);
    for (int k = 0; k < 3; ++k) out[k] = vals.empty() ? 0. : vals[size_t(step) * 3 + size_t(k)];
  };
  const double a[4] = {0.5, 0.5, 1., 1.}, b[4] = {1. / 3, 2. / 3, 1. / 3, 1. / 6};
  double stages[4][3], vel[3];
  const double* from = X;
  for (int s = 0; s < 4; ++s) {
    velocity(from, vel);
    for (int k = 0; k < 3; ++k) stages[s][k] = X[k] + dt * vel[k] * a[s];
    from = stages[s];
  }
  for (int k = 0; k < 3; ++k) {
    double sum = 0;  // the stages' weighted sum first, as Gmsh adds it
    for (int s = 0; s < 4; ++s) sum += b[s] * (stages[s][k] - X[k]);
    X[k] += sum;
  }
}

}  // namespace

void runStreamLines(const PluginValues& v, PluginHost& host) {
  double dt = v.number("DT");
  int maxIter = v.integer("MaxIter"), timeStep = v.integer("TimeStep");
  int nu = v.integer("NumPointsU"), nv = v.integer("NumPointsV");
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  int otherIndex = v.integer("OtherView");
  if (otherIndex >= 0 && (otherIndex = pluginView(host, otherIndex)) < 0) return;
  std::shared_ptr<const ListData> d = host.listData(index);
  std::shared_ptr<const ListData> o = otherIndex >= 0 ? host.listData(otherIndex) : nullptr;
  if (timeStep > d->numTimeSteps - 1)
    return host.error(fmt::format("Invalid time step ({}) in view[{}]", index, index));  // as 4.8.4
  ViewProbe probe(*d);
  std::unique_ptr<ViewProbe> otherProbe = o ? std::make_unique<ViewProbe>(*o) : nullptr;
  auto out = std::make_shared<ListData>();
  std::vector<double> vals, other, otherNext;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      double start[3], X[3];
      gridPoint(v, i, j, start);
      gridPoint(v, i, j, X);
      if (otherProbe) otherProbe->search(1, X, other);
      vals.clear();
      int step = 0;
      for (int iter = 0; iter < maxIter; ++iter) {
        double prev[3] = {X[0], X[1], X[2]};
        if (timeStep < 0) {
          double t = d->time[0] + dt * iter;
          out->time.push_back(t);
          while (step < d->numTimeSteps - 1 &&
                 t > 0.5 * (d->time[size_t(step)] + d->time[size_t(step) + 1]))
            ++step;
        } else {
          step = timeStep;
        }
        rungeKutta(probe, step, dt, X);
        if (otherProbe) {
          otherProbe->search(1, X, otherNext);
          std::vector<double> line = {prev[0], prev[1], prev[2], X[0], X[1], X[2]};
          std::vector<double> lineVals = other;
          lineVals.insert(lineVals.end(), otherNext.begin(), otherNext.end());
          out->addElement(3 * kLine, false, line, lineVals);
          other = otherNext;
        } else {
          vals.insert(vals.end(), {X[0] - start[0], X[1] - start[1], X[2] - start[2]});
        }
      }
      if (!otherProbe && maxIter > 0) out->addElement(3 * kPoint + 1, false, start, vals);
    }
  int i = addNamedView(host, out, d->name + "_StreamLines");
  if (!otherProbe) host.setViewOption(i, "VectorType", 5);  // Displacement
}

}  // namespace geovm::post

namespace geovm::post {

void runParticles(const PluginValues& v, PluginHost& host) {
  double a2 = v.number("A2"), a1 = v.number("A1"), a0 = v.number("A0"), dt = v.number("DT");
  int maxIter = v.integer("MaxIter"), timeStep = v.integer("TimeStep");
  int nu = v.integer("NumPointsU"), nv = v.integer("NumPointsV");
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  std::shared_ptr<const ListData> d = host.listData(index);
  if (timeStep > d->numTimeSteps - 1) {
    // Gmsh 4.8.4's line passes the view's index where the step is expected (and nothing
    // for the view): "time step (<index>)".
    host.error(fmt::format("Invalid time step ({}) in view[{}]: using 0", index, index));
    timeStep = 0;
  }
  timeStep = std::max(timeStep, 0);
  ViewProbe probe(*d);
  // x^{n+1} = (c2 x^n + c3 x^{n-1} + c4 F) / c1 (Newmark, gamma 1/2, beta 1/4).
  const double gamma = 0.5, beta = 0.25;
  double c1 = a2 + gamma * dt * a1 + beta * dt * dt * a0;
  double c2 = 2 * a2 - (1 - 2 * gamma) * dt * a1 - (0.5 + gamma - 2 * beta) * dt * dt * a0;
  double c3 = -a2 - (gamma - 1) * dt * a1 - (0.5 - gamma + beta) * dt * dt * a0;
  double c4 = dt * dt * (beta + (0.5 + gamma - 2 * beta) + (0.5 - gamma + beta));
  auto out = std::make_shared<ListData>();
  std::vector<double> vals, force;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      double start[3], prev[3], cur[3];
      gridPoint(v, i, j, start);
      std::copy(start, start + 3, prev);
      std::copy(start, start + 3, cur);
      vals.clear();
      for (int iter = 0; iter < maxIter; ++iter) {
        probe.search(3, cur, force);
        double next[3];
        for (int k = 0; k < 3; ++k)
          next[k] =
              (c2 * cur[k] + c3 * prev[k] + c4 * force[size_t(timeStep) * 3 + size_t(k)]) / c1;
        vals.insert(vals.end(), {next[0] - start[0], next[1] - start[1], next[2] - start[2]});
        std::copy(cur, cur + 3, prev);
        std::copy(next, next + 3, cur);
      }
      if (maxIter > 0) out->addElement(3 * kPoint + 1, false, start, vals);
    }
  int k = addNamedView(host, out, d->name + "_Particles");
  host.setViewOption(k, "VectorType", 5);  // Displacement
}

}  // namespace geovm::post
