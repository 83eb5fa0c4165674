// The 3D Delaunay kernel's mesh and its point insertion (see tet_kernel.h).
#include "mesh/delaunay3d/tet_kernel.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "common/numerics/predicates.h"

namespace geovm::mesh::d3 {
namespace {

// The signed volume sign of tetrahedron t with corner i replaced by p: > 0 when p is on
// the inner side of face i (or at corner i), < 0 beyond it.
double orientWith(const TetMesh& m, int t, int i, const double* p) {
  const int* v = &m.tets[4 * size_t(t)];
  const double* q[4] = {m.point(v[0]), m.point(v[1]), m.point(v[2]), m.point(v[3])};
  q[i] = p;
  return -numerics::orient3d(q[0], q[1], q[2], q[3]);
}

// > 0 when p lies strictly inside the circumsphere of tetrahedron t.
double inSphere(const TetMesh& m, int t, const double* p) {
  const int* v = &m.tets[4 * size_t(t)];
  // insphere wants orient3d(a, b, c, d) > 0: the corners of a positive tet, two swapped.
  return numerics::insphere(m.point(v[1]), m.point(v[0]), m.point(v[2]), m.point(v[3]), p);
}

double dist2(const double* a, const double* b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

uint64_t nextRandom(uint64_t& s) {
  s ^= s << 13, s ^= s >> 7, s ^= s << 17;
  return s;
}

// A face as its sorted corners, with where it comes from (4*t+i, or -1 for a face of
// the constrained list).
struct FaceEntry {
  std::array<int, 3> v;
  int code;
  bool operator<(const FaceEntry& o) const { return v < o.v || (v == o.v && code < o.code); }
};

FaceEntry faceEntry(int a, int b, int c, int code) {
  std::array<int, 3> k{a, b, c};
  std::sort(k.begin(), k.end());
  return {k, code};
}

// Starts a new insertion's marks: every mark older than the new stamp is clear.
void newStamp(InsertWork& w, const TetMesh& m) {
  if (++w.stamp == 0) {
    std::fill(w.tetMark.begin(), w.tetMark.end(), 0);
    std::fill(w.pointMark.begin(), w.pointMark.end(), 0);
    w.stamp = 1;
  }
  if (w.tetMark.size() < m.numSlots()) w.tetMark.resize(m.numSlots() + m.numSlots() / 2 + 64, 0);
  if (w.pointMark.size() < m.numPoints() + 1)
    w.pointMark.resize(m.numPoints() + m.numPoints() / 2 + 64, 0);
}

// The cavity's boundary faces into w.shell (faces whose other side is not in the cavity).
void collectShell(const TetMesh& m, InsertWork& w) {
  w.shell.clear();
  for (int c : w.cavity)
    for (int i = 0; i < 4; ++i) {
      const int code = m.nb[4 * size_t(c) + i];
      if (code < 0 || m.constrained[4 * size_t(c) + i] || w.tetMark[size_t(code >> 2)] != w.stamp)
        w.shell.push_back(4 * c + i);
    }
}

// Shrinks the cavity until every shell face sees p on its inner side; false when the
// tetrahedron holding p itself would have to go.
bool makeStarShaped(const TetMesh& m, int t, const double* p, InsertWork& w) {
  for (;;) {
    collectShell(m, w);
    bool removed = false;
    for (int f : w.shell) {
      const int c = f >> 2;
      if (w.tetMark[size_t(c)] != w.stamp) continue;  // already removed in this pass
      if (orientWith(m, c, f & 3, p) > 0) continue;
      if (c == t) return false;
      w.tetMark[size_t(c)] = 0;
      removed = true;
    }
    if (!removed) return true;
    w.cavity.erase(std::remove_if(w.cavity.begin(), w.cavity.end(),
                                  [&](int c) { return w.tetMark[size_t(c)] != w.stamp; }),
                   w.cavity.end());
  }
}

// Empties the edge table for an insertion whose shell has `faces` faces (3 edges each,
// about half as many distinct edges): at least four slots per distinct edge.
void resetEdges(InsertWork& w, size_t faces) {
  int bits = 6;
  while ((size_t(1) << bits) < 2 * 3 * faces) ++bits;
  if (w.edges.size() < (size_t(1) << bits)) w.edges.resize(size_t(1) << bits);
  w.edgeShift = 64 - bits;
  if (++w.edgeStamp == 0) {
    for (InsertWork::EdgeSlot& e : w.edges) e.stamp = 0;
    w.edgeStamp = 1;
  }
}

// The table's slot of edge `key`: a new empty one (count 0, value -1) when it is not
// there, unless `insert` is false (then nullptr).
InsertWork::EdgeSlot* edgeSlot(InsertWork& w, uint64_t key, bool insert = true) {
  const size_t mask = (size_t(1) << (64 - w.edgeShift)) - 1;
  for (size_t h = size_t((key * 0x9E3779B97F4A7C15ull) >> w.edgeShift);; h = (h + 1) & mask) {
    InsertWork::EdgeSlot& e = w.edges[h];
    if (e.stamp != w.edgeStamp) {
      if (!insert) return nullptr;
      e.stamp = w.edgeStamp, e.key = key, e.value = -1, e.count = 0;
      return &e;
    }
    if (e.key == key) return &e;
  }
}

// Checks the shell before the cavity is replaced: it is a closed surface (each of its
// edges on exactly two shell faces), every corner of the cavity is on it, no corner is
// closer than minDistance to p, and no constrained edge is inside the cavity.
Insert checkShell(const TetMesh& m, const double* p, double minDistance, InsertWork& w) {
  resetEdges(w, w.shell.size());
  int open = 0;  // edges on one shell face only
  for (int f : w.shell) {
    const int* v = &m.tets[4 * size_t(f >> 2)];
    const int i = f & 3;
    const int a = v[(i + 1) & 3], b = v[(i + 2) & 3], c = v[(i + 3) & 3];
    for (int k : {a, b, c}) {
      if (w.pointMark[size_t(k)] == w.stamp) continue;
      w.pointMark[size_t(k)] = w.stamp;
      if (dist2(m.point(k), p) < minDistance * minDistance) return Insert::TooClose;
    }
    for (const uint64_t e : {edgeKey(a, b), edgeKey(b, c), edgeKey(c, a)}) {
      const int n = ++edgeSlot(w, e)->count;
      if (n > 2) return Insert::NotStarShaped;
      open += n == 1 ? 1 : -1;
    }
  }
  if (open != 0) return Insert::NotStarShaped;
  for (int c : w.cavity) {
    const int* v = &m.tets[4 * size_t(c)];
    for (int k = 0; k < 4; ++k)
      if (w.pointMark[size_t(v[k])] != w.stamp) return Insert::Lost;
    if (m.constrainedEdges.empty()) continue;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        const uint64_t e = edgeKey(v[a], v[b]);
        if (!m.constrainedEdges.count(e)) continue;
        if (!edgeSlot(w, e, false)) return Insert::Lost;
      }
  }
  return Insert::Ok;
}

int allocateSlot(TetMesh& m) {
  if (!m.freeSlots.empty()) {
    const int s = m.freeSlots.back();
    m.freeSlots.pop_back();
    return s;
  }
  const int s = int(m.numSlots());
  m.tets.insert(m.tets.end(), 4, -1);
  m.nb.insert(m.nb.end(), 4, -1);
  m.constrained.insert(m.constrained.end(), 4, 0);
  return s;
}

}  // namespace

uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (uint64_t(uint32_t(a)) << 32) | uint32_t(b);
}

TetMesh buildTetMesh(std::vector<double> xyz, std::vector<double> size, std::vector<double> sizeBgm,
                     const std::vector<int>& tets, const std::vector<int>& constrainedFaces,
                     const std::vector<int>& constrainedEdges) {
  TetMesh m;
  m.xyz = std::move(xyz);
  m.size = std::move(size);
  m.sizeBgm = std::move(sizeBgm);
  m.tets = tets;
  m.nb.assign(tets.size(), -1);
  m.constrained.assign(tets.size(), 0);
  std::vector<FaceEntry> faces;
  faces.reserve(tets.size() + constrainedFaces.size() / 3);
  for (size_t t = 0; t < tets.size() / 4; ++t) {
    const int* v = &tets[4 * t];
    for (int i = 0; i < 4; ++i)
      faces.push_back(faceEntry(v[(i + 1) & 3], v[(i + 2) & 3], v[(i + 3) & 3], int(4 * t) + i));
  }
  for (size_t f = 0; f + 2 < constrainedFaces.size(); f += 3)
    faces.push_back(
        faceEntry(constrainedFaces[f], constrainedFaces[f + 1], constrainedFaces[f + 2], -1));
  std::sort(faces.begin(), faces.end());
  for (size_t a = 0; a < faces.size();) {
    size_t b = a;
    while (b < faces.size() && faces[b].v == faces[a].v) ++b;
    bool isConstrained = false;
    std::array<int, 2> side{-1, -1};
    int n = 0;
    for (size_t k = a; k < b; ++k) {
      if (faces[k].code < 0)
        isConstrained = true;
      else if (n < 2)
        side[size_t(n++)] = faces[k].code;
    }
    if (n == 2) m.nb[size_t(side[0])] = side[1], m.nb[size_t(side[1])] = side[0];
    for (int k = 0; k < n; ++k) m.constrained[size_t(side[size_t(k)])] = isConstrained || n == 1;
    a = b;
  }
  for (size_t e = 0; e + 1 < constrainedEdges.size(); e += 2)
    m.constrainedEdges.insert(edgeKey(constrainedEdges[e], constrainedEdges[e + 1]));
  return m;
}

double circumcentre(const TetMesh& m, int t, double* c) {
  const int* v = &m.tets[4 * size_t(t)];
  const double* a = m.point(v[0]);
  double d[3][3];
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) d[k][j] = m.point(v[k + 1])[j] - a[j];
  auto cross = [](const double* x, const double* y, double* r) {
    r[0] = x[1] * y[2] - x[2] * y[1], r[1] = x[2] * y[0] - x[0] * y[2],
    r[2] = x[0] * y[1] - x[1] * y[0];
  };
  double c12[3], c20[3], c01[3];
  cross(d[1], d[2], c12), cross(d[2], d[0], c20), cross(d[0], d[1], c01);
  const double det = d[0][0] * c12[0] + d[0][1] * c12[1] + d[0][2] * c12[2];
  const double l0 = d[0][0] * d[0][0] + d[0][1] * d[0][1] + d[0][2] * d[0][2];
  const double l1 = d[1][0] * d[1][0] + d[1][1] * d[1][1] + d[1][2] * d[1][2];
  const double l2 = d[2][0] * d[2][0] + d[2][1] * d[2][1] + d[2][2] * d[2][2];
  if (det == 0) {
    for (int j = 0; j < 3; ++j) c[j] = a[j];
    return 0;
  }
  double r2 = 0;
  for (int j = 0; j < 3; ++j) {
    const double o = (l0 * c12[j] + l1 * c20[j] + l2 * c01[j]) / (2 * det);
    c[j] = a[j] + o;
    r2 += o * o;
  }
  return std::sqrt(r2);
}

int locate(const TetMesh& m, int start, const double* p, InsertWork& w) {
  int t = start;
  const size_t limit = 64 + 4 * size_t(std::cbrt(double(m.numSlots()))) * 16;
  for (size_t step = 0; step < limit; ++step) {
    const int r = int(nextRandom(w.rng) & 3);
    bool moved = false;
    for (int k = 0; k < 4 && !moved; ++k) {
      const int i = (r + k) & 3;
      if (orientWith(m, t, i, p) >= 0) continue;
      const int code = m.nb[4 * size_t(t) + i];
      if (code < 0 || m.constrained[4 * size_t(t) + i]) return -1;
      t = code >> 2;
      moved = true;
    }
    if (!moved) return t;
  }
  return -1;
}

Insert insertPoint(TetMesh& m, int t, const double* p, double h, double hBgm, double minDistance,
                   InsertWork& w) {
  newStamp(w, m);
  w.cavity.assign(1, t);
  w.tetMark[size_t(t)] = w.stamp;
  for (size_t k = 0; k < w.cavity.size(); ++k) {
    const int c = w.cavity[k];
    for (int i = 0; i < 4; ++i) {
      const int code = m.nb[4 * size_t(c) + i];
      if (code < 0 || m.constrained[4 * size_t(c) + i]) continue;
      const int u = code >> 2;
      if (w.tetMark[size_t(u)] == w.stamp) continue;
      if (inSphere(m, u, p) > 0) {
        w.tetMark[size_t(u)] = w.stamp;
        w.cavity.push_back(u);
      }
    }
  }
  if (!makeStarShaped(m, t, p, w)) return Insert::NotStarShaped;
  const Insert check = checkShell(m, p, minDistance, w);
  if (check != Insert::Ok) return check;

  // Replace the cavity: one new tetrahedron per shell face, p in place of the corner
  // opposite the face; the outer neighbour and constraint carry over.
  const int np = int(m.numPoints());
  m.xyz.insert(m.xyz.end(), p, p + 3);
  m.size.push_back(h);
  m.sizeBgm.push_back(hBgm);
  struct NewTet {
    std::array<int, 4> v;
    int face, outer;
    char constrained;
  };
  thread_local std::vector<NewTet> made;
  made.clear();
  for (int f : w.shell) {
    const int c = f >> 2, i = f & 3;
    NewTet n{};
    std::copy(&m.tets[4 * size_t(c)], &m.tets[4 * size_t(c)] + 4, n.v.begin());
    n.v[size_t(i)] = np;
    n.face = i;
    n.outer = m.nb[size_t(f)];
    n.constrained = m.constrained[size_t(f)];
    made.push_back(n);
  }
  for (int c : w.cavity) {
    m.tets[4 * size_t(c)] = -1;
    m.freeSlots.push_back(c);
  }
  w.created.clear();
  resetEdges(w, made.size());
  for (const NewTet& n : made) {
    const int s = allocateSlot(m);
    std::copy(n.v.begin(), n.v.end(), &m.tets[4 * size_t(s)]);
    m.nb[4 * size_t(s) + n.face] = n.outer;
    m.constrained[4 * size_t(s) + n.face] = n.constrained;
    if (n.outer >= 0) m.nb[size_t(n.outer)] = 4 * s + n.face;  // never a cavity tet (star-shaped)
    for (int k = 0; k < 4; ++k) {
      if (k == n.face) continue;
      m.constrained[4 * size_t(s) + k] = 0;
      // Face k holds p and the two old corners other than the face's and k's.
      int e[2], j = 0;
      for (int q = 0; q < 4; ++q)
        if (q != k && q != n.face) e[j++] = n.v[size_t(q)];
      InsertWork::EdgeSlot* slot = edgeSlot(w, edgeKey(e[0], e[1]));
      if (slot->value < 0) {
        slot->value = 4 * s + k;
      } else {
        m.nb[size_t(slot->value)] = 4 * s + k, m.nb[4 * size_t(s) + size_t(k)] = slot->value;
      }
    }
    w.created.push_back(s);
  }
  return Insert::Ok;
}

std::vector<int> liveTets(const TetMesh& m) {
  std::vector<int> out;
  out.reserve(m.tets.size() - 4 * m.freeSlots.size());
  for (size_t t = 0; t < m.numSlots(); ++t)
    if (m.tets[4 * t] >= 0) out.insert(out.end(), &m.tets[4 * t], &m.tets[4 * t] + 4);
  return out;
}

}  // namespace geovm::mesh::d3
