// Tetrahedral meshing of one volume (see tet_mesher.h). Three steps:
//   1. the constrained tetrahedralisation of the complex, without new points (-pYM):
//      its tetrahedra, grouped into regions separated by shell faces, tell the volume
//      (regions reached from the outside through an even number of shells) from the
//      cavities of its inner shells (a hole point in each), and on which side of each
//      boundary quadrangle the volume lies (its pyramid's apex goes there);
//   2. the same with the holes carved and the pyramids' sides: the boundary-conforming
//      initial mesh (TetGen adds no point but what the boundary recovery needs); without
//      quadrangles the complex is step 1's, so step 1's tetrahedra of the volume are
//      that mesh and TetGen runs once;
//   3. our Delaunay refinement kernel (mesh/delaunay3d) places the interior points at
//      Gmsh 4.8.4's density; then the optimisation (tet_optimize.cpp).
// TetGen gets the points inside curved surfaces moved off them by a billionth of their
// edge (runTetgen: its exact arithmetic on cospherical points), its output the original
// coordinates back. Tetrahedra are stored positively oriented (MSH convention), pyramids
// over quadrangles.
#define TETLIBRARY
#include <tetgen.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

#include "common/numerics/predicates.h"
#include "common/source_loc.h"
#include "mesh/delaunay3d/refine3d.h"
#include "mesh/tet/tet_mesher.h"
#include "mesh/tet/tetgen_child.h"

namespace geovm::mesh {

// See tet_mesher.h: an edge is a fold when its two triangles' unit normals have a cross
// product above 1e-4 (squared 1e-8); any other edge, and a segment, pins its ends.
std::vector<char> curvedSurfacePoints(const std::vector<double>& xyz,
                                      const std::vector<int>& triangles,
                                      const std::vector<int>& segments) {
  const size_t np = xyz.size() / 3, nt = triangles.size() / 3;
  std::vector<char> curved(np, 0), flat(np, 0);
  std::unordered_map<uint64_t, std::array<int, 3>> edges;  // edge -> first two triangles, count
  edges.reserve(3 * nt);
  for (size_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      const int a = triangles[3 * t + size_t(k)], b = triangles[3 * t + size_t(k + 1) % 3];
      curved[size_t(a)] = 1;
      auto& e = edges
                    .try_emplace((uint64_t(std::min(a, b)) << 32) | uint64_t(std::max(a, b)),
                                 std::array<int, 3>{-1, -1, 0})
                    .first->second;
      if (e[2] < 2) e[size_t(e[2])] = int(t);
      ++e[2];
    }
  auto normal = [&](int t, double* n) {
    const double* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &xyz[3 * size_t(triangles[3 * size_t(t) + size_t(k)])];
    const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double v[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    n[0] = u[1] * v[2] - u[2] * v[1], n[1] = u[2] * v[0] - u[0] * v[2],
    n[2] = u[0] * v[1] - u[1] * v[0];
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for (int d = 0; d < 3; ++d) n[d] /= l > 0 ? l : 1;
  };
  for (const auto& [key, e] : edges) {
    double n1[3], n2[3];
    bool fold = e[2] == 2;
    if (fold) {
      normal(e[0], n1), normal(e[1], n2);
      const double c[3] = {n1[1] * n2[2] - n1[2] * n2[1], n1[2] * n2[0] - n1[0] * n2[2],
                           n1[0] * n2[1] - n1[1] * n2[0]};
      fold = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] > 1e-8;  // more than 1e-4 rad apart
    }
    if (!fold) flat[size_t(key >> 32)] = flat[size_t(key & 0xffffffffu)] = 1;
  }
  for (int i : segments) flat[size_t(i)] = 1;
  for (size_t i = 0; i < np; ++i) curved[i] = curved[i] && !flat[i];
  return curved;
}

namespace {

constexpr int kTetType = 4, kPyramidType = 7;
// A tetrahedron is refined while its circumradius exceeds this times the mean of its
// corners' sizes (Gmsh 4.8.4: 1); points nearer than kKernelMinDistance times their
// size to a corner of their cavity are refused (Gmsh: 0.05).
constexpr double kKernelRadiusFactor = 1.0;
constexpr double kKernelMinDistance = 0.05;

// A face's key: its three (sorted) point indices packed into 63 bits.
uint64_t faceKey(int a, int b, int c) {
  std::array<uint64_t, 3> k{uint64_t(a), uint64_t(b), uint64_t(c)};
  std::sort(k.begin(), k.end());
  return (k[0] << 42) | (k[1] << 21) | k[2];
}

// Copies a vector into a new[] array TetGen owns (it frees with delete[]).
template <class T, class U>
T* tetgenArray(const std::vector<U>& v) {
  T* a = new T[std::max<size_t>(v.size(), 1)];
  std::copy(v.begin(), v.end(), a);
  return a;
}

// TetGen's input: the points, one facet per triangle and one per segment (a polygon of
// two corners), the hole points and the sizes at the points.
struct Input {
  std::vector<double> xyz, size, holes;
  std::vector<int> triangles, segments;
};

void fillTetgenio(const Input& in, tetgenio& io) {
  io.firstnumber = 0;
  io.numberofpoints = int(in.xyz.size() / 3);
  io.pointlist = tetgenArray<REAL>(in.xyz);
  if (!in.size.empty()) {
    io.numberofpointmtrs = 1;
    io.pointmtrlist = tetgenArray<REAL>(in.size);
  }
  const size_t nt = in.triangles.size() / 3, ns = in.segments.size() / 2;
  io.numberoffacets = int(nt + ns);
  io.facetlist = new tetgenio::facet[std::max<size_t>(nt + ns, 1)];
  io.facetmarkerlist = new int[std::max<size_t>(nt + ns, 1)];
  for (size_t f = 0; f < nt + ns; ++f) {
    tetgenio::facet& fc = io.facetlist[f];
    tetgenio::init(&fc);
    fc.numberofpolygons = 1;
    fc.polygonlist = new tetgenio::polygon[1];
    tetgenio::polygon& p = fc.polygonlist[0];
    const bool tri = f < nt;
    p.numberofvertices = tri ? 3 : 2;
    p.vertexlist = new int[3];
    const int* src = tri ? &in.triangles[3 * f] : &in.segments[2 * (f - nt)];
    std::copy(src, src + p.numberofvertices, p.vertexlist);
    io.facetmarkerlist[f] = tri ? 1 : 2;
  }
  io.numberofholes = int(in.holes.size() / 3);
  if (io.numberofholes) io.holelist = tetgenArray<REAL>(in.holes);
}

// Swaps two corners of each negatively oriented tetrahedron (MSH: orient3d < 0).
void orientPositively(const std::vector<double>& xyz, std::vector<int>& tets) {
  for (size_t t = 0; t < tets.size(); t += 4)
    if (numerics::orient3d(&xyz[3 * size_t(tets[t])], &xyz[3 * size_t(tets[t + 1])],
                           &xyz[3 * size_t(tets[t + 2])], &xyz[3 * size_t(tets[t + 3])]) > 0)
      std::swap(tets[t], tets[t + 1]);
}

double dist(const double* p, const double* q) {
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                   (p[2] - q[2]) * (p[2] - q[2]));
}

// TetGen's constrained Delaunay tetrahedralisation of `in` with switches `sw`. On a
// finely meshed sphere every insphere test of five of its points is nearly zero, and
// TetGen's exact arithmetic took half of sphere_box's run; so the points of curved
// surfaces (curvedSurfacePoints) are first moved along their normal by a billionth of their
// mean edge, a different amount each, in TetGen's input only. The output keeps the
// original coordinates, and is kept only when each tetrahedron has the same nonzero
// orientation with them (exact orient3d); otherwise TetGen runs again unmoved. Both
// runs go through `tetgen`, the meshing run's helper process (null: one of its own).
void runTetgen(const char* sw, const Input& in, int volume, tetgenio& out, TetgenRunner* tetgen) {
  const size_t np = in.xyz.size() / 3;
  const std::vector<char> curved = curvedSurfacePoints(in.xyz, in.triangles, in.segments);
  std::vector<double> normal(3 * np, 0.0), edge(np, 0.0);
  std::vector<int> degree(np, 0);
  for (size_t t = 0; t < in.triangles.size(); t += 3) {
    const double* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &in.xyz[3 * size_t(in.triangles[t + size_t(k)])];
    const double u[3] = {p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]};
    const double v[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
    for (int k = 0; k < 3; ++k) {
      const size_t i = size_t(in.triangles[t + size_t(k)]);
      for (int d = 0; d < 3; ++d) normal[3 * i + size_t(d)] += n[d];
      edge[i] += dist(p[k], p[(k + 1) % 3]), ++degree[i];
    }
  }
  Input moved = in;
  size_t count = 0;
  for (size_t i = 0; i < np; ++i) {
    const double* n = &normal[3 * i];
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!curved[i] || l == 0) continue;
    uint64_t h = (uint64_t(i) + 1) * 0x9E3779B97F4A7C15ull;  // a fixed amount per point
    h ^= h >> 31, h *= 0xBF58476D1CE4E5B9ull, h ^= h >> 29;
    const double amount = 1e-9 * (edge[i] / degree[i]) * (double(h >> 11) * 0x1p-53 * 2 - 1);
    for (int d = 0; d < 3; ++d) moved.xyz[3 * i + size_t(d)] += amount * n[d] / l;
    ++count;
  }
  if (count) {
    tetgenio tin;
    fillTetgenio(moved, tin);
    bool same = true;
    try {
      tetrahedralizeInChild(sw, tin, out, volume, tetgen);
    } catch (const ScriptError&) {
      same = false;  // the unmoved input decides whether this is the volume's error
    }
    same = same && out.numberofpoints >= int(np);
    for (int t = 0; same && t < out.numberoftetrahedra; ++t) {
      const int* v = &out.tetrahedronlist[4 * t];
      const double* q[4];
      const double* o[4];
      for (int k = 0; k < 4; ++k) {
        q[k] = &out.pointlist[3 * v[k]];
        o[k] = size_t(v[k]) < np ? &in.xyz[3 * size_t(v[k])] : q[k];
      }
      const double a = numerics::orient3d(q[0], q[1], q[2], q[3]);
      const double b = numerics::orient3d(o[0], o[1], o[2], o[3]);
      same = a != 0 && (a > 0) == (b > 0) && b != 0;
    }
    if (same) {
      std::copy(in.xyz.begin(), in.xyz.end(), out.pointlist);
      return;
    }
    out.deinitialize(), out.initialize();
  }
  tetgenio tin;
  fillTetgenio(in, tin);
  tetrahedralizeInChild(sw, tin, out, volume, tetgen);
}

// What the first step finds: a point inside each cavity, and for each quadrangle the
// apex of its pyramid (inside the volume).
struct Topology {
  std::vector<double> holes;
  std::vector<double> apexes;
  // Without quadrangles, this run is already the initial mesh of step 2: its points
  // (those of the volume's tetrahedra) and the volume's tetrahedra (`initial` is set).
  bool initial = false;
  std::vector<double> xyz;
  std::vector<int> tets;
};

// The initial mesh of a complex without quadrangles from step 1's run `out`: its
// tetrahedra flagged `material` (the volume's), positively oriented, over the complex's
// `numInput` points and the Steiner points they use (renumbered in order).
void keepMaterial(const tetgenio& out, const std::vector<char>& material, size_t numInput,
                  int volume, Topology& topo) {
  if (out.numberoftetrahedra == 0)
    throw ScriptError(fmt::format(
        "3D meshing of volume {} made no tetrahedra (is its boundary closed?)", volume));
  if (out.numberofpoints < int(numInput))
    throw ScriptError(fmt::format("3D meshing of volume {}: TetGen merged boundary nodes", volume));
  std::vector<int> index(size_t(out.numberofpoints), -1);
  for (size_t i = 0; i < numInput; ++i) index[i] = int(i);
  int next = int(numInput);
  for (size_t t = 0; t < material.size(); ++t) {
    if (!material[t]) continue;
    for (int k = 0; k < 4; ++k) {
      int& j = index[size_t(out.tetrahedronlist[4 * t + size_t(k)])];
      if (j < 0) j = next++;
      topo.tets.push_back(j);
    }
  }
  if (topo.tets.empty())
    throw ScriptError(fmt::format(
        "3D meshing of volume {} made no tetrahedra (is its boundary closed?)", volume));
  topo.xyz.resize(3 * size_t(next));
  for (size_t i = 0; i < index.size(); ++i)
    if (index[i] >= 0)
      std::copy(&out.pointlist[3 * i], &out.pointlist[3 * i] + 3, &topo.xyz[3 * size_t(index[i])]);
  orientPositively(topo.xyz, topo.tets);
  topo.initial = true;
}

// Step 1 (see the file comment), TetGen run by `tetgen` (its own when null).
// `shellFaces` are the faces bounding the volume (the quadrangles split along their
// first diagonal).
Topology findTopology(const VolumePLC& plc, TetgenRunner* tetgen) {
  Input in;
  in.xyz = plc.xyz;
  in.triangles = plc.triangles;
  in.segments = plc.segments;
  std::unordered_map<uint64_t, int> shell;  // shell face -> first tet seen on it (-1)
  for (size_t t = 0; t < plc.numTriangles(); ++t)
    if (plc.shellTriangle[t])
      shell[faceKey(plc.triangles[3 * t], plc.triangles[3 * t + 1], plc.triangles[3 * t + 2])] = -1;
  for (size_t q = 0; q < plc.quads.size() / 4; ++q) {
    const int* v = &plc.quads[4 * q];
    in.triangles.insert(in.triangles.end(), {v[0], v[1], v[2], v[0], v[2], v[3]});
    shell[faceKey(v[0], v[1], v[2])] = -1;
    shell[faceKey(v[0], v[2], v[3])] = -1;
  }
  tetgenio out;
  runTetgen("pYMQzn", in, plc.volume, out, tetgen);
  const int nt = out.numberoftetrahedra;
  const int* tets = out.tetrahedronlist;
  const int* nb = out.neighborlist;
  // Regions: tetrahedra connected through faces that are not shell faces.
  auto face = [&](int t, int i) {
    const int* v = &tets[4 * t];
    return faceKey(v[(i + 1) % 4], v[(i + 2) % 4], v[(i + 3) % 4]);
  };
  std::vector<int> region(size_t(nt), -1), stack;
  int regions = 0;
  for (int s = 0; s < nt; ++s) {
    if (region[size_t(s)] >= 0) continue;
    region[size_t(s)] = regions;
    stack.push_back(s);
    while (!stack.empty()) {
      const int t = stack.back();
      stack.pop_back();
      for (int i = 0; i < 4; ++i) {
        const int n = nb[4 * t + i];
        if (n < 0 || region[size_t(n)] >= 0 || shell.count(face(t, i))) continue;
        region[size_t(n)] = regions;
        stack.push_back(n);
      }
    }
    ++regions;
  }
  // Depth of each region: 0 when it touches the outside, +1 across each shell face.
  std::vector<std::vector<int>> next(static_cast<size_t>(regions));
  std::vector<int> depth(size_t(regions), -1), queue;
  for (int t = 0; t < nt; ++t)
    for (int i = 0; i < 4; ++i) {
      const int n = nb[4 * t + i];
      if (n < 0) {
        if (depth[size_t(region[size_t(t)])] < 0) queue.push_back(region[size_t(t)]);
        depth[size_t(region[size_t(t)])] = 0;
      } else if (region[size_t(n)] != region[size_t(t)]) {
        next[size_t(region[size_t(t)])].push_back(region[size_t(n)]);
      }
    }
  for (size_t k = 0; k < queue.size(); ++k)
    for (int r : next[size_t(queue[k])])
      if (depth[size_t(r)] < 0) depth[size_t(r)] = depth[size_t(queue[k])] + 1, queue.push_back(r);
  Topology topo;
  std::vector<char> holeDone(size_t(regions), 0);
  std::vector<char> material(size_t(nt), 0);
  for (int t = 0; t < nt; ++t) {
    const int r = region[size_t(t)];
    material[size_t(t)] = depth[size_t(r)] >= 0 && depth[size_t(r)] % 2 == 0;
    if (!material[size_t(t)]) {
      if (holeDone[size_t(r)]) continue;
      holeDone[size_t(r)] = 1;
      double c[3] = {0, 0, 0};
      for (int k = 0; k < 4; ++k)
        for (int d = 0; d < 3; ++d) c[d] += 0.25 * out.pointlist[3 * tets[4 * t + k] + d];
      topo.holes.insert(topo.holes.end(), c, c + 3);
      continue;
    }
    for (int i = 0; i < 4; ++i) {
      auto it = shell.find(face(t, i));
      if (it != shell.end()) it->second = tets[4 * t + i];  // the opposite vertex, inside
    }
  }
  if (plc.quads.empty()) keepMaterial(out, material, in.xyz.size() / 3, plc.volume, topo);
  // Apexes: above the quadrangle's centre, on the volume's side, at 0.3 times its mean
  // side (the ideal pyramid's 0.71 would make the pyramids on two faces meeting at a
  // right angle overlap; this keeps them apart down to 62 degrees), and at most half as
  // high as the corners of the tetrahedra on its two halves (where the volume is thin
  // or its faces meet at a sharp angle).
  for (size_t q = 0; q < plc.quads.size() / 4; ++q) {
    const int* v = &plc.quads[4 * q];
    const int inside = shell[faceKey(v[0], v[1], v[2])], inside2 = shell[faceKey(v[0], v[2], v[3])];
    if (inside < 0 || inside2 < 0)
      throw ScriptError(
          fmt::format("3D meshing of volume {}: a quadrangle of its boundary faces no tetrahedron",
                      plc.volume));
    const double* p[4];
    for (int k = 0; k < 4; ++k) p[k] = &plc.xyz[3 * size_t(v[k])];
    double c[3], n[3], side = 0;
    for (int d = 0; d < 3; ++d) c[d] = 0.25 * (p[0][d] + p[1][d] + p[2][d] + p[3][d]);
    const double e1[3] = {p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]};
    const double e2[3] = {p[3][0] - p[1][0], p[3][1] - p[1][1], p[3][2] - p[1][2]};
    n[0] = e1[1] * e2[2] - e1[2] * e2[1], n[1] = e1[2] * e2[0] - e1[0] * e2[2],
    n[2] = e1[0] * e2[1] - e1[1] * e2[0];
    for (int k = 0; k < 4; ++k) side += 0.25 * dist(p[k], p[(k + 1) % 4]);
    const double* x = &out.pointlist[3 * inside];
    const double toward = (x[0] - c[0]) * n[0] + (x[1] - c[1]) * n[1] + (x[2] - c[2]) * n[2];
    const double* x2 = &out.pointlist[3 * inside2];
    const double toward2 = (x2[0] - c[0]) * n[0] + (x2[1] - c[1]) * n[1] + (x2[2] - c[2]) * n[2];
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    const double room = 0.5 * std::min(std::fabs(toward), std::fabs(toward2)) / len;
    const double h = (toward < 0 ? -1 : 1) * std::min(0.3 * side, room) / len;
    for (int d = 0; d < 3; ++d) topo.apexes.push_back(c[d] + h * n[d]);
  }
  return topo;
}

// Stores the mesh in the volume's entity: the points from n0 on (the apexes, then
// TetGen's) as new nodes, the tetrahedra, a pyramid on each quadrangle (its apex is
// point n0 + q, n0 the number of boundary points). Returns the elements made.
size_t storeMesh(const VolumePLC& plc, const std::vector<double>& xyz, const std::vector<int>& tets,
                 MeshEntity& e, Tag& nextNode, Tag& nextElement) {
  const size_t nq = plc.quads.size() / 4, n0 = plc.numPoints() - nq;
  std::vector<Tag> tag(xyz.size() / 3, 0);
  std::copy(plc.tags.begin(), plc.tags.begin() + long(n0), tag.begin());
  for (size_t i = n0; i < tag.size(); ++i) {
    tag[i] = nextNode;
    e.addNode(nextNode++, xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  }
  ElementBlock& tb = e.block(kTetType);
  tb.tags.reserve(tets.size() / 4);
  tb.nodes.reserve(tets.size());
  for (size_t t = 0; t < tets.size() / 4; ++t) {
    tb.tags.push_back(nextElement++);
    for (int k = 0; k < 4; ++k) tb.nodes.push_back(tag[size_t(tets[4 * t + k])]);
  }
  if (nq) {
    ElementBlock& pb = e.block(kPyramidType);
    for (size_t q = 0; q < nq; ++q) {
      int v[5] = {plc.quads[4 * q], plc.quads[4 * q + 1], plc.quads[4 * q + 2],
                  plc.quads[4 * q + 3], int(n0 + q)};
      // The base turns counter-clockwise seen from the apex.
      if (numerics::orient3d(&xyz[3 * v[0]], &xyz[3 * v[1]], &xyz[3 * v[2]], &xyz[3 * v[4]]) > 0)
        std::swap(v[1], v[3]);
      pb.tags.push_back(nextElement++);
      for (int k = 0; k < 5; ++k) pb.nodes.push_back(tag[size_t(v[k])]);
    }
  }
  return tets.size() / 4 + nq;
}

// TetGen's points and tetrahedra, positively oriented (MSH convention); throws when it
// made no tetrahedra or merged some of the complex's `numInput` points.
void takeTetgenMesh(const tetgenio& out, int volume, size_t numInput, std::vector<double>& xyz,
                    std::vector<int>& tets) {
  if (out.numberoftetrahedra == 0)
    throw ScriptError(fmt::format(
        "3D meshing of volume {} made no tetrahedra (is its boundary closed?)", volume));
  if (out.numberofpoints < int(numInput))
    throw ScriptError(fmt::format("3D meshing of volume {}: TetGen merged boundary nodes", volume));
  xyz.assign(out.pointlist, out.pointlist + 3 * out.numberofpoints);
  tets.assign(out.tetrahedronlist, out.tetrahedronlist + 4 * out.numberoftetrahedra);
  orientPositively(xyz, tets);
}

// Our kernel (mesh/delaunay3d): TetGen's constrained tetrahedralisation of the complex
// `in` without quality points, then Delaunay refinement to the sizes at the complex's
// points (interpolated inside) and the background field's, as Gmsh 4.8.4 does.
// Steiner points of the recovery take their shortest edge as size, as in Gmsh.
// `xyz` and `tets` may hold the initial mesh already (step 1's, `initial`).
void meshWithKernel(const Input& in, const VolumeMeshSettings& settings, int volume, Log& log,
                    bool initial, std::vector<double>& xyz, std::vector<int>& tets) {
  const size_t n0 = in.xyz.size() / 3;
  if (!initial) {
    tetgenio out;
    runTetgen("pYMQz", in, volume, out, settings.tetgen);
    takeTetgenMesh(out, volume, n0, xyz, tets);
  }
  std::vector<double> size(xyz.size() / 3, 0.0);
  std::copy(in.size.begin(), in.size.end(), size.begin());
  for (size_t t = 0; t < tets.size(); t += 4)
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const size_t i = size_t(tets[t + size_t(a)]);
        if (a == b || i < n0) continue;
        const double l = dist(&xyz[3 * i], &xyz[3 * size_t(tets[t + size_t(b)])]);
        if (size[i] == 0 || l < size[i]) size[i] = l;
      }
  for (size_t i = n0; i < size.size(); ++i)
    size[i] = std::min(size[i], volumeSize(settings, volume, &xyz[3 * i], -1.0));
  std::vector<double> sizeBgm = size;
  d3::TetMesh m = d3::buildTetMesh(std::move(xyz), std::move(size), std::move(sizeBgm), tets,
                                   in.triangles, in.segments);
  const d3::SizeAt bgmAt = [&](const double* p) { return volumeSize(settings, volume, p, -1.0); };
  const d3::RefineStats st = d3::refineMesh(
      m, bgmAt, settings.extendFromBoundary, kKernelRadiusFactor, kKernelMinDistance,
      [&](const d3::RefineStats& s, size_t candidates) {
        if (s.rounds % 10 == 1)  // Gmsh-style progress, every 10 rounds
          log.infof("Volume {}: round {} - {} nodes created - radius/size {:.3g} ({} candidates)",
                    volume, s.rounds, s.inserted, s.level, candidates);
      },
      settings.threads);
  log.infof(
      "3D refinement of volume {}: {} nodes inserted in {} rounds, {} refused ({} nodes total)",
      volume, st.inserted, st.rounds, st.refused, m.numPoints());
  tets = d3::liveTets(m);
  xyz = std::move(m.xyz);
}

}  // namespace

size_t meshUnstructuredVolume(const VolumeBoundary& vb, Mesh& mesh,
                              const VolumeMeshSettings& settings, Tag& nextNode, Tag& nextElement,
                              Log& log) {
  VolumePLC plc = volumePLC(mesh, vb, settings);
  Topology topo = findTopology(plc, settings.tetgen);

  // The complex of step 2: the pyramids' apexes are points (tag 0 until stored) and
  // their sides replace the quadrangles.
  Input in;
  in.xyz = plc.xyz;
  in.triangles = plc.triangles;
  in.segments = plc.segments;
  in.holes = topo.holes;
  const size_t nq = plc.quads.size() / 4;
  for (size_t q = 0; q < nq; ++q) {
    const int apex = int(plc.numPoints());
    const int* c = &plc.quads[4 * q];
    double h = 0;
    for (int k = 0; k < 4; ++k) {
      in.triangles.insert(in.triangles.end(), {c[k], c[(k + 1) % 4], apex});
      h += 0.25 * plc.size[size_t(c[k])];
    }
    plc.tags.push_back(0);
    plc.xyz.insert(plc.xyz.end(), &topo.apexes[3 * q], &topo.apexes[3 * q] + 3);
    plc.size.push_back(h);
    in.xyz.insert(in.xyz.end(), &topo.apexes[3 * q], &topo.apexes[3 * q] + 3);
  }
  std::vector<double> xyz = std::move(topo.xyz);
  std::vector<int> tets = std::move(topo.tets);
  in.size = plc.size;
  meshWithKernel(in, settings, vb.volume, log, topo.initial, xyz, tets);
  if (settings.optimize) {
    const OptimizeStats st = optimizeTets(xyz, tets, plc.numPoints(), in.triangles, in.segments,
                                          settings.optimizeThreshold);
    log.infof(
        "Optimizing volume {}: {} flips, {} node relocations: worst gamma {:.4g}, mean {:.4g}",
        vb.volume, st.flips, st.relocations, st.worst, st.mean);
  }
  MeshEntity& e = mesh.entity(3, vb.volume);
  e.clearMesh();
  return storeMesh(plc, xyz, tets, e, nextNode, nextElement);
}

}  // namespace geovm::mesh
