// Benchmark of the 2D triangulation kernel (mesh/tri2d/delaunay2d.h), one core:
//   - Delaunay triangulation of N random points in the unit square (points per second);
//   - the unit square of /work/shared/bench/square2d.geo (4 lines of 500 segments, size
//     0.002, about 580,000 triangles) meshed with Frontal-Delaunay and with Delaunay
//     refinement: triangles per second, min and mean gamma.
// Each case runs `repeat` times and the best wall and CPU times are kept (the machine is
// shared: CPU time is the fairer measure under load).
// Build and run: cmake --build build --target bench_tri2d &&
//   build/bin/bench_tri2d [N=1000000] [segs=500] [repeat=3] [case]
// (case: a substring of square-frontal, square-delaunay, square-meshadapt, plate-frontal,
// plate-delaunay, plate-meshadapt; default: all but MeshAdapt; N=0 skips the point set.)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>

#include "mesh/tri2d/delaunay2d.h"

using namespace geovm::mesh;

namespace {

double now() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// Process CPU time: the machine is shared, so rates are also given per CPU second.
double cpu() { return double(std::clock()) / CLOCKS_PER_SEC; }

// The unit square's boundary with `n` equal segments per side, counter-clockwise.
Tri2DInput square(int n) {
  Tri2DInput in;
  const double c[5][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < n; ++i) {
      const double t = double(i) / n;
      in.xy.push_back(c[s][0] + t * (c[s + 1][0] - c[s][0]));
      in.xy.push_back(c[s][1] + t * (c[s + 1][1] - c[s][1]));
    }
  const int m = 4 * n;
  for (int i = 0; i < m; ++i) {
    in.segments.push_back(i);
    in.segments.push_back((i + 1) % m);
  }
  return in;
}

// The domain of /work/shared/bench/plate_holes.geo as its 1D mesh makes it: a 7 x 7 square
// with 70 segments per side (size 0.1) and 49 holes of radius 0.25 with 64 segments each
// (size 0.025); the interior size is interpolated from the boundary.
Tri2DInput plateHoles() {
  Tri2DInput in = square(70);
  for (double& c : in.xy) c *= 7.0;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 7; ++j) {
      const int base = int(in.xy.size() / 2), m = 64;
      for (int k = 0; k < m; ++k) {
        const double a = 2.0 * 3.14159265358979323846 * k / m;
        in.xy.push_back(i + 0.5 + 0.25 * std::cos(a));
        in.xy.push_back(j + 0.5 + 0.25 * std::sin(a));
        in.segments.push_back(base + k);
        in.segments.push_back(base + (k + 1) % m);
      }
    }
  return in;
}

const char* algoName(Tri2DAlgorithm a) {
  switch (a) {
    case Tri2DAlgorithm::Frontal: return "frontal";
    case Tri2DAlgorithm::Delaunay: return "delaunay";
    default: return "meshadapt";
  }
}

// Meshes `in` `repeat` times with `algo` and prints the rate, quality and phase times.
void run(const char* name, const Tri2DInput& in, Tri2DAlgorithm algo, int repeat) {
  Tri2DOptions opt;
  opt.algorithm = algo;
  Tri2DMesh m;
  double dt = 1e300, dc = 1e300;
  for (int r = 0; r < repeat; ++r) {
    const double t0 = now(), c0 = cpu();
    m = triangulate2D(in, opt);
    dt = std::min(dt, now() - t0);
    dc = std::min(dc, cpu() - c0);
  }
  const QualityStats q = qualityStats(m.xy, m.tris);
  std::printf(
      "%-6s %-9s %8zu nodes %8lld triangles  wall %.3f s %8.0f tris/s  cpu %.3f s %8.0f "
      "tris/s  gamma min %.4f mean %.4f\n",
      name, algoName(algo), m.xy.size() / 2, (long long)q.count, dt, q.count / dt, dc, q.count / dc,
      q.minGamma, q.meanGamma);
  std::printf(
      "       phases (wall s): constrained triangulation %.3f, refinement %.3f, optimisation "
      "%.3f; %lld points refused\n",
      m.seconds[0], m.seconds[1], m.seconds[2], (long long)m.rejectedPoints);
}

}  // namespace

int main(int argc, char** argv) {
  const int npts = argc > 1 ? std::atoi(argv[1]) : 1000000;
  const int segs = argc > 2 ? std::atoi(argv[2]) : 500;
  const int repeat = argc > 3 ? std::max(1, std::atoi(argv[3])) : 3;
  if (npts > 0) {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<double> xy(2 * size_t(npts));
    for (double& v : xy) v = u(rng);
    Tri2DMesh m;
    double dt = 1e300, dc = 1e300;
    for (int r = 0; r < repeat; ++r) {
      const double t0 = now(), c0 = cpu();
      m = delaunay2D(xy);
      dt = std::min(dt, now() - t0);
      dc = std::min(dc, cpu() - c0);
    }
    std::printf(
        "delaunay2D %9d points  %9zu triangles  wall %.3f s %9.0f points/s  cpu %.3f s %9.0f "
        "points/s\n",
        npts, m.tris.size() / 3, dt, npts / dt, dc, npts / dc);
  }
  const Tri2DInput sq = square(segs), plate = plateHoles();
  const std::string only = argc > 4 ? argv[4] : "";  // e.g. "plate-frontal"
  for (const Tri2DInput* in : {&sq, &plate})
    for (Tri2DAlgorithm algo :
         {Tri2DAlgorithm::Frontal, Tri2DAlgorithm::Delaunay, Tri2DAlgorithm::MeshAdapt}) {
      const std::string name = std::string(in == &sq ? "square" : "plate") + "-" + algoName(algo);
      if (only.empty() ? algo != Tri2DAlgorithm::MeshAdapt : name.find(only) != std::string::npos)
        run(in == &sq ? "square" : "plate", *in, algo, repeat);
    }
  return 0;
}
