// Transfinite (structured) meshing of volumes (see transfinite_volume.h), Gmsh's rules:
// - the block's corners s0..s7 (s0 s1 s2 s3 the bottom, s4..s7 above them) are the given
//   points, or found from the volume's first surface (for 5 surfaces: its first 3-sided
//   one) by its transfinite corners, each followed along the volume's curve that leaves
//   it off that surface; a prismatic block (6 corners) is degenerate along s0-s4;
// - each bounding surface's grid is mapped onto its face of the reference block
//   (faces j = 0, i = N, j = N, i = 0, k = 0, k = N), whatever its own orientation;
// - the interior nodes come from the transfinite (trilinear Coons) interpolation of the
//   faces' nodes at the normalised arc lengths of the block's first edges, created i by
//   i, j by j, k by k;
// - the cells give hexahedra when all the faces are quadrangles, prisms when two
//   opposite faces are triangles, six tetrahedra when none is (as Gmsh, the triangles of
//   the faces are assumed to follow the volume's cell diagonals);
// - elements of negative volume are reversed, as Gmsh makes every volume element positive
//   after meshing (whatever the corners' order or the faces' orientation).
#include "mesh/structured/transfinite_volume.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdlib>

#include "common/source_loc.h"
#include "mesh/element_types.h"
#include "mesh/structured/transfinite_grid.h"

namespace geovm::mesh {
namespace {

constexpr int kTetrahedron = 4, kHexahedron = 5, kPrism = 6;

// The reference block's faces by their corners: (origin, end of the first axis, opposite,
// end of the second axis); the first axis is i for faces 0, 2, 4, 5 and j for 1, 3.
constexpr int kFaceCorners[6][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {3, 2, 6, 7},
                                    {0, 3, 7, 4}, {0, 1, 2, 3}, {4, 5, 6, 7}};

// A surface grid seen as a face of the reference block: node (a, b) of the face is the
// grid's node origin + a * da + b * db.
struct OrientedFace {
  int surface = 0;
  Grid grid;
  bool recombined = false;
  std::array<int, 2> origin{0, 0}, da{0, 0}, db{0, 0};
  int A = 0, B = 0;  // the face's cell counts along its two axes
  Tag node(int a, int b) const {
    return grid.tag[grid.at(origin[0] + a * da[0] + b * db[0], origin[1] + a * da[1] + b * db[1])];
  }
};

Tag pointNode(const Mesh& mesh, int point) {
  const MeshEntity* e = mesh.find(0, point);
  if (!e || e->nodeTags.empty()) throw ScriptError(fmt::format("Point {} has no mesh", point));
  return e->nodeTags[0];
}

// The grid's corners (0,0), (L,0), (L,H), (0,H) as grid positions and node tags.
std::array<std::array<int, 2>, 4> gridCornerPositions(const Grid& g) {
  return {{{0, 0}, {g.L, 0}, {g.L, g.H}, {0, g.H}}};
}

// Finds which reference face the grid is (-1 if none) and sets its orientation.
int placeFace(OrientedFace& f, const std::array<Tag, 8>& s) {
  const auto P = gridCornerPositions(f.grid);
  std::array<Tag, 4> c;
  for (int m = 0; m < 4; ++m) c[m] = f.grid.tag[f.grid.at(P[m][0], P[m][1])];
  for (int face = 0; face < 6; ++face)
    for (int r = 0; r < 4; ++r)
      for (int dir : {1, 3}) {
        bool match = true;
        for (int m = 0; m < 4 && match; ++m)
          match = c[(r + dir * m) % 4] == s[kFaceCorners[face][m]];
        if (!match) continue;
        const auto p0 = P[r], pa = P[(r + dir) % 4], pb = P[(r + 3 * dir) % 4];
        auto sign = [](int x) { return (x > 0) - (x < 0); };
        f.origin = p0;
        f.da = {sign(pa[0] - p0[0]), sign(pa[1] - p0[1])};
        f.db = {sign(pb[0] - p0[0]), sign(pb[1] - p0[1])};
        f.A = std::abs(pa[0] - p0[0]) + std::abs(pa[1] - p0[1]);
        f.B = std::abs(pb[0] - p0[0]) + std::abs(pb[1] - p0[1]);
        return face;
      }
  return -1;
}

// The signed curves of a surface's wires, in order.
std::vector<int> surfaceCurves(const geo::Kernel& k, int surface) {
  std::vector<int> out;
  for (const std::vector<int>& w : k.surfaceWires(surface))
    out.insert(out.end(), w.begin(), w.end());
  return out;
}

// The corner points' nodes of the block: given, or Gmsh's automatic ones.
std::vector<Tag> blockCorners(const geo::Kernel& k, const geo::MeshAttributes& attrs,
                              const Mesh& mesh, int volume, const std::vector<int>& surfaces,
                              const std::vector<OrientedFace>& faces) {
  std::vector<Tag> corners;
  for (int p : *attrs.volume(volume).transfinite) corners.push_back(pointNode(mesh, p));
  if (!corners.empty()) return corners;
  const OrientedFace* first = nullptr;
  for (const auto& f : faces)
    if (!first &&
        (faces.size() == 6 || f.grid.tag[f.grid.at(0, 0)] == f.grid.tag[f.grid.at(0, f.grid.H)]))
      first = &f;
  if (!first) return corners;
  const auto P = gridCornerPositions(first->grid);
  for (int m = 0; m < (faces.size() == 6 ? 4 : 3); ++m)
    corners.push_back(first->grid.tag[first->grid.at(P[m][0], P[m][1])]);
  // The volume's curves that are not on the first face.
  std::vector<int> curves;
  const std::vector<int> s0 = surfaceCurves(k, first->surface);
  for (int s : surfaces)
    for (int c : surfaceCurves(k, s)) {
      const int a = std::abs(c);
      auto onFirst = [&](int t) { return std::abs(t) == a; };
      if (std::none_of(s0.begin(), s0.end(), onFirst) &&
          std::find(curves.begin(), curves.end(), a) == curves.end())
        curves.push_back(a);
    }
  const size_t n = corners.size();
  for (size_t i = 0; i < n; ++i)
    for (int c : curves) {
      const auto [beg, end] = k.curveEndPoints(c);
      const Tag b = pointNode(mesh, beg), e = pointNode(mesh, end);
      if (b == corners[i] || e == corners[i]) {
        corners.push_back(b == corners[i] ? e : b);
        break;
      }
    }
  return corners;
}

// A surface is recombined when its mesh has quadrangles (the 3-sided grids of
// recombined surfaces keep a fan of triangles at their degenerate corner).
bool recombinedMesh(const Mesh& mesh, int surface) {
  const MeshEntity* e = mesh.find(2, surface);
  if (!e) return false;
  for (const auto& b : e->blocks)
    if (b.type == 3 && b.size()) return true;
  return false;
}

// The transfinite interpolation of one interior node (u, v, w in [0, 1]) from the faces
// F[6], the twelve edge points E (four along i, along j, along k) and the corners S.
geo::Vec3 coons(const std::array<geo::Vec3, 6>& F, const std::array<geo::Vec3, 12>& E,
                const std::array<geo::Vec3, 8>& S, double u, double v, double w) {
  const double U[2] = {1 - u, u}, V[2] = {1 - v, v}, W[2] = {1 - w, w};
  geo::Vec3 p = U[0] * F[3] + U[1] * F[1] + V[0] * F[0] + V[1] * F[2] + W[0] * F[4] + W[1] * F[5];
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      p -= V[a] * W[b] * E[2 * b + a] + U[a] * W[b] * E[4 + 2 * b + a] +
           U[a] * V[b] * E[8 + 2 * b + a];
  const int corner[2][2] = {{0, 3}, {1, 2}};  // (di, dj) -> bottom corner
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int c = 0; c < 2; ++c) p += U[a] * V[b] * W[c] * S[corner[a][b] + 4 * c];
  return p;
}

// The cells' element shapes as lists of cell corners (di + 2 dj + 4 dk).
struct Shape {
  int type, count;
  std::vector<int> corners;
};
const Shape kHex{kHexahedron, 1, {0, 1, 3, 2, 4, 5, 7, 6}};
const Shape kSixTets{
    kTetrahedron, 6, {0, 1, 2, 4, 1, 2, 4, 5, 4, 5, 2, 6, 1, 2, 5, 3, 2, 6, 5, 3, 5, 6, 7, 3}};
// Two prisms whose triangles are in the faces k = 0, N (faces 4, 5 triangles), j = 0, N
// (faces 0, 2) or i = 0, N (faces 1, 3).
const Shape kPrismsK{kPrism, 2, {0, 1, 2, 4, 5, 6, 3, 2, 1, 7, 6, 5}};
const Shape kPrismsJ{kPrism, 2, {0, 1, 4, 2, 3, 6, 5, 4, 1, 7, 6, 3}};
const Shape kPrismsI{kPrism, 2, {1, 3, 5, 0, 2, 4, 7, 5, 3, 6, 4, 2}};
// The degenerate cells (i = 0) of a prismatic block: corners 0 and 2, 4 and 6 coincide.
const Shape kWedge{kPrism, 1, {0, 1, 3, 4, 5, 7}};
const Shape kThreeTets{kTetrahedron, 3, {0, 1, 3, 4, 1, 3, 4, 5, 4, 7, 5, 3}};

// The shape of the cells from the faces' recombination (nullptr: not allowed); in a
// prismatic block (no face 3), `degenerate` for its first column.
const Shape* cellShape(const std::vector<const OrientedFace*>& ref, bool degenerate) {
  const bool prismatic = !ref[3];
  auto q = [&](int f) { return ref[f] ? ref[f]->recombined : true; };
  const bool sides[4] = {q(0), q(1), q(2), q(3)}, caps = q(4) && q(5), noCaps = !q(4) && !q(5);
  const bool allSides = sides[0] && sides[1] && sides[2] && sides[3];
  const bool noSides = !sides[0] && !sides[1] && !sides[2] && (!sides[3] || !ref[3]);
  if (degenerate) {
    if (allSides && (caps || noCaps)) return &kWedge;
    if (noSides && noCaps) return &kThreeTets;
    return nullptr;
  }
  if (allSides && caps) return &kHex;
  if (allSides && noCaps) return &kPrismsK;
  if (noSides && noCaps) return &kSixTets;
  if (prismatic) return nullptr;
  if (caps && !sides[0] && !sides[2] && sides[1] && sides[3]) return &kPrismsJ;
  if (caps && sides[0] && sides[2] && !sides[1] && !sides[3]) return &kPrismsI;
  return nullptr;
}

// Gmsh's sign of an element's volume (GModel::setAllVolumesPositive after meshing): the
// frame of its first node's edges to nodes 1, 2, 3 (tetrahedra, prisms) or 1, 3, 4
// (hexahedra); v indexes x.
bool negativeVolume(int type, const std::array<size_t, 8>& v, const std::vector<geo::Vec3>& x) {
  const geo::Vec3 o = x[v[0]];
  const geo::Vec3 a = x[v[1]] - o, b = x[v[type == kHexahedron ? 3 : 2]] - o,
                  c = x[v[type == kHexahedron ? 4 : 3]] - o;
  return a.dot(b.cross(c)) < 0;
}

// Gmsh's reversal of an element (MElement::reverse): nodes 0 and 1 swapped (and 3, 4 on
// prisms), or 0 and 2, 4 and 6 on hexahedra.
void reverseElement(int type, std::array<size_t, 8>& v) {
  if (type == kHexahedron) {
    std::swap(v[0], v[2]), std::swap(v[4], v[6]);
    return;
  }
  std::swap(v[0], v[1]);
  if (type == kPrism) std::swap(v[3], v[4]);
}

}  // namespace

size_t meshTransfiniteVolume(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                             int volume, Tag& nextNode, Tag& nextElement) {
  std::vector<int> surfaces;
  for (const std::vector<int>& shell : k.volumeShells(volume))
    for (int s : shell) surfaces.push_back(std::abs(s));
  if (surfaces.size() != 5 && surfaces.size() != 6)
    throw ScriptError(
        fmt::format("Volume {}: the transfinite algorithm is only available for volumes "
                    "bounded by 5 or 6 surfaces (it has {})",
                    volume, surfaces.size()));
  std::vector<OrientedFace> faces;
  for (int s : surfaces) {
    if (!attrs.surface(s).transfinite)
      throw ScriptError(
          fmt::format("Surface {} of transfinite volume {} is not transfinite", s, volume));
    OrientedFace f;
    f.surface = s;
    bool fourSided = true;
    f.grid = transfiniteSurfaceGrid(k, attrs, mesh, s, fourSided);
    f.recombined = recombinedMesh(mesh, s);
    faces.push_back(std::move(f));
  }
  const std::vector<Tag> corners = blockCorners(k, attrs, mesh, volume, surfaces, faces);
  if (corners.size() != 6 && corners.size() != 8)
    throw ScriptError(
        fmt::format("Volume {} is transfinite but has {} corners", volume, corners.size()));
  const bool prismatic = corners.size() == 6;
  std::array<Tag, 8> s;
  if (prismatic)
    s = {corners[0], corners[1], corners[2], corners[0],
         corners[3], corners[4], corners[5], corners[3]};
  else
    std::copy(corners.begin(), corners.end(), s.begin());

  std::vector<const OrientedFace*> ref(6, nullptr);
  for (auto& f : faces) {
    const int index = placeFace(f, s);
    if (index < 0)
      throw ScriptError(
          fmt::format("Incompatible surface {} in transfinite volume {}", f.surface, volume));
    if (ref[index])
      throw ScriptError(
          fmt::format("Surfaces {} and {} mapped to the same index in transfinite volume {}",
                      ref[index]->surface, f.surface, volume));
    ref[index] = &f;
  }
  if (!ref[4] || !ref[5] || !ref[0] || !ref[1] || !ref[2] || (!prismatic && !ref[3]))
    throw ScriptError(
        fmt::format("Volume {}: its surfaces do not form a transfinite block", volume));
  const int Ni = ref[4]->A, Nj = ref[4]->B, Nk = ref[1]->B;
  auto fits = [&](int f, int a, int b) { return !ref[f] || (ref[f]->A == a && ref[f]->B == b); };
  if (!fits(0, Ni, Nk) || !fits(1, Nj, Nk) || !fits(2, Ni, Nk) || !fits(3, Nj, Nk) ||
      !fits(5, Ni, Nj))
    throw ScriptError(
        fmt::format("Volume {} cannot be meshed using the transfinite algorithm "
                    "(non-matching number of nodes on opposite surfaces)",
                    volume));

  const NodeIndex index(mesh);
  auto X = [&](Tag t) {
    const double* p = index.xyz(t);
    return geo::Vec3(p[0], p[1], p[2]);
  };
  // Face f's node (a, b); the missing face i = 0 of a prismatic block is the s0-s4 edge.
  auto face = [&](int f, int a, int b) { return ref[f] ? ref[f]->node(a, b) : ref[0]->node(0, b); };
  auto fractions = [&](int n, auto node) {
    std::vector<geo::Vec3> x;
    for (int m = 0; m <= n; ++m) x.push_back(X(node(m)));
    return arcFractions(x, 0, n);
  };
  const auto fu = fractions(Ni, [&](int m) { return face(4, m, 0); });
  const auto fv = fractions(Nj, [&](int m) { return face(1, m, 0); });
  const auto fw = fractions(Nk, [&](int m) { return face(1, 0, m); });
  std::array<geo::Vec3, 8> S;
  for (int m = 0; m < 8; ++m) S[m] = X(s[m]);

  MeshEntity& e = mesh.entity(3, volume);
  std::vector<Tag> tab(size_t(Ni + 1) * (Nj + 1) * (Nk + 1));
  std::vector<geo::Vec3> xyz(tab.size());
  auto cell = [&](int i, int j, int k) { return (size_t(i) * (Nj + 1) + j) * (Nk + 1) + k; };
  auto at = [&](int i, int j, int k) -> Tag& { return tab[cell(i, j, k)]; };
  for (int i = 0; i <= Ni; ++i)
    for (int j = 0; j <= Nj; ++j)
      for (int k = 0; k <= Nk; ++k) {
        Tag& t = at(i, j, k);
        geo::Vec3& x = xyz[cell(i, j, k)];
        if (i == 0)
          t = face(3, j, k);
        else if (j == 0)
          t = face(0, i, k);
        else if (k == 0)
          t = face(4, i, j);
        else if (i == Ni)
          t = face(1, j, k);
        else if (j == Nj)
          t = face(2, i, k);
        else if (k == Nk)
          t = face(5, i, j);
        if (t) {
          x = X(t);
          continue;
        }
        const std::array<geo::Vec3, 6> F = {X(face(0, i, k)), X(face(1, j, k)), X(face(2, i, k)),
                                            X(face(3, j, k)), X(face(4, i, j)), X(face(5, i, j))};
        const std::array<geo::Vec3, 12> E = {
            X(face(4, i, 0)), X(face(4, i, Nj)), X(face(5, i, 0)), X(face(5, i, Nj)),
            X(face(4, 0, j)), X(face(4, Ni, j)), X(face(5, 0, j)), X(face(5, Ni, j)),
            X(face(0, 0, k)), X(face(0, Ni, k)), X(face(2, 0, k)), X(face(2, Ni, k))};
        const geo::Vec3 p = coons(F, E, S, fu[i], fv[j], fw[k]);
        e.addNode(nextNode, p.x(), p.y(), p.z());
        x = p;
        t = nextNode++;
      }

  const Shape* bulk = cellShape(ref, false);
  const Shape* first = prismatic ? cellShape(ref, true) : bulk;
  if (!bulk || !first)
    throw ScriptError(fmt::format("Wrong surface recombination in transfinite volume {}", volume));
  size_t made = 0;
  for (int i = 0; i < Ni; ++i) {
    const Shape& shape = i == 0 ? *first : *bulk;
    ElementBlock& b = e.block(shape.type);
    const size_t n = shape.corners.size() / shape.count;
    for (int j = 0; j < Nj; ++j)
      for (int k = 0; k < Nk; ++k)
        for (int m = 0; m < shape.count; ++m) {
          b.tags.push_back(nextElement++);
          std::array<size_t, 8> v;
          for (size_t c = 0; c < n; ++c) {
            const int corner = shape.corners[m * n + c];
            v[c] = cell(i + (corner & 1), j + ((corner >> 1) & 1), k + (corner >> 2));
          }
          if (negativeVolume(shape.type, v, xyz)) reverseElement(shape.type, v);
          for (size_t c = 0; c < n; ++c) b.nodes.push_back(tab[v[c]]);
          ++made;
        }
  }
  return made;
}

}  // namespace geovm::mesh
