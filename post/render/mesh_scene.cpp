// The mesh as scene primitives (mesh_scene.h): per entity and element block, corner
// nodes only (high-order elements are drawn straight), faces and edges of the volume
// elements from Gmsh's node numbering.
#include <algorithm>
#include <cmath>

#include "mesh/element_types.h"
#include "post/render/mesh_scene.h"

namespace geovm::post::render {
namespace {

struct Faces {
  int count;
  int n[6][4];  // -1 ends a triangle
};
// Faces of the volume families (tetrahedron, hexahedron, prism, pyramid), outward.
const Faces kTetFaces = {4, {{0, 2, 1, -1}, {0, 1, 3, -1}, {0, 3, 2, -1}, {1, 2, 3, -1}}};
const Faces kHexFaces = {
    6, {{0, 3, 2, 1}, {0, 1, 5, 4}, {0, 4, 7, 3}, {1, 2, 6, 5}, {2, 3, 7, 6}, {4, 5, 6, 7}}};
const Faces kPrismFaces = {
    5, {{0, 2, 1, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {0, 3, 5, 2}, {1, 2, 5, 4}}};
const Faces kPyramidFaces = {
    5, {{0, 3, 2, 1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}}};

struct Edges {
  int count;
  int n[12][2];
};
const Edges kTetEdges = {6, {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}}};
const Edges kHexEdges = {12,
                         {{0, 1},
                          {0, 3},
                          {0, 4},
                          {1, 2},
                          {1, 5},
                          {2, 3},
                          {2, 6},
                          {3, 7},
                          {4, 5},
                          {4, 7},
                          {5, 6},
                          {6, 7}}};
const Edges kPrismEdges = {
    9, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 4}, {2, 5}, {3, 4}, {3, 5}, {4, 5}}};
const Edges kPyramidEdges = {8, {{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 3}, {2, 4}, {3, 4}}};

const Faces* facesOf(mesh::Family f) {
  switch (f) {
    case mesh::Family::Tetrahedron: return &kTetFaces;
    case mesh::Family::Hexahedron: return &kHexFaces;
    case mesh::Family::Prism: return &kPrismFaces;
    case mesh::Family::Pyramid: return &kPyramidFaces;
    default: return nullptr;
  }
}
const Edges* edgesOf(mesh::Family f) {
  switch (f) {
    case mesh::Family::Tetrahedron: return &kTetEdges;
    case mesh::Family::Hexahedron: return &kHexEdges;
    case mesh::Family::Prism: return &kPrismEdges;
    case mesh::Family::Pyramid: return &kPyramidEdges;
    default: return nullptr;
  }
}

void copy3(float* d, const double* p) {
  d[0] = float(p[0]), d[1] = float(p[1]), d[2] = float(p[2]);
}

// Gmsh's colour of an entity's elements (getColorByEntity / getColorByElement).
uint32_t entityColor(const mesh::MeshEntity& e, mesh::Family fam, const MeshDrawSettings& s) {
  uint32_t forced;
  if (s.entityColor && s.entityColor(e.dim, e.tag, forced)) return forced;
  switch (s.colorCarousel) {
    case 0: return s.typeColor[int(fam)];
    case 1: return s.carousel[std::abs(e.tag % 20)];
    case 2: return s.carousel[e.physicals.empty() ? 0 : std::abs(e.physicals.back() % 20)];
    case 3:  // the element's partition: its entity's (an entity between parts holds the
             // new boundary elements, of partition 0, as Gmsh's)
      return s.carousel[e.partitions.size() == 1 ? std::abs(e.partitions[0] % 20) : 0];
    default: return s.foreground;
  }
}

}  // namespace

void addPolygon(Scene& sc, const mesh::NodeIndex& nodes, const mesh::Tag* n, const int* idx, int k,
                uint32_t c, bool faces, bool edges, uint32_t edgeColor, bool lit) {
  if (!faces && !edges) return;
  auto corner = [&](int i) { return nodes.xyz(n[idx ? idx[i] : i]); };
  const int group = k == 4 ? int(sc.tris.size()) : -1;  // unique: the first triangle's index
  for (int t = 0; t + 2 < k; ++t) {
    Tri tri;
    copy3(tri.p[0], corner(0)), copy3(tri.p[1], corner(t + 1)), copy3(tri.p[2], corner(t + 2));
    tri.c[0] = tri.c[1] = tri.c[2] = c;
    tri.lit = lit;
    tri.filled = faces;
    tri.group = group;
    tri.edgeColor = edgeColor;
    if (edges) tri.edges = k == 3 ? 7 : t == 0 ? 3 : 6;  // not the diagonal 0-2
    sc.tris.push_back(tri);
  }
}

void addElementFaces(Scene& sc, const mesh::NodeIndex& nodes, const mesh::Tag* n,
                     const mesh::ElementType& t, uint32_t c, const MeshDrawSettings& s) {
  if (t.dim == 2) {
    addPolygon(sc, nodes, n, nullptr, t.numCorners, c, true, true, s.lineColor, s.light);
    return;
  }
  const Faces* f = facesOf(t.family);
  for (int j = 0; f && j < f->count; ++j)
    addPolygon(sc, nodes, n, f->n[j], f->n[j][3] < 0 ? 3 : 4, c, true, true, s.lineColor, s.light);
}

namespace {

class Builder {
 public:
  Builder(Scene& sc, const mesh::Mesh& m, const MeshDrawSettings& s) : sc_(sc), s_(s), nodes_(m) {}

  bool clipped(const mesh::Tag* n, int k) const {
    for (const auto& c : s_.clip)
      for (int i = 0; i < k; ++i) {
        const double* p = nodes_.xyz(n[i]);
        if (c[0] * p[0] + c[1] * p[1] + c[2] * p[2] + c[3] < 0) return true;
      }
    return false;
  }

  void polygon(const mesh::Tag* n, const int* idx, int k, uint32_t c, bool faces, bool edges,
               uint32_t edgeColor) {
    addPolygon(sc_, nodes_, n, idx, k, c, faces, edges, edgeColor, s_.light);
  }

  void segment(const double* a, const double* b, uint32_t c) {
    Seg g;
    copy3(g.p[0], a), copy3(g.p[1], b);
    g.c[0] = g.c[1] = c;
    g.width = s_.lineWidth;
    sc_.segs.push_back(g);
  }

  void block(const mesh::MeshEntity& e, const mesh::ElementBlock& b) {
    const mesh::ElementType& t = mesh::elementType(b.type);
    const int nn = t.numNodes, nc = t.numCorners;
    const uint32_t c = entityColor(e, t.family, s_);
    for (size_t i = 0; i < b.size(); ++i) {
      const mesh::Tag* n = &b.nodes[i * size_t(nn)];
      if (!s_.clip.empty() && clipped(n, nc)) continue;
      if (t.dim == 1 && s_.lines) {
        segment(nodes_.xyz(n[0]), nodes_.xyz(n[1]), c);
      } else if (t.dim == 2) {
        bool faces = s_.surfaceFaces;
        polygon(n, nullptr, nc, c, faces, s_.surfaceEdges, faces ? s_.lineColor : c);
      } else if (t.dim == 3) {
        volume(n, t.family, c);
      }
    }
  }

  void volume(const mesh::Tag* n, mesh::Family fam, uint32_t c) {
    if (s_.volumeFaces) {
      const Faces* f = facesOf(fam);
      for (int j = 0; f && j < f->count; ++j)
        polygon(n, f->n[j], f->n[j][3] < 0 ? 3 : 4, c, true, s_.volumeEdges, s_.lineColor);
    } else if (s_.volumeEdges) {
      const Edges* g = edgesOf(fam);
      for (int j = 0; g && j < g->count; ++j)
        segment(nodes_.xyz(n[g->n[j][0]]), nodes_.xyz(n[g->n[j][1]]), c);
    }
  }

  void nodes(const mesh::MeshEntity& e) {
    // Gmsh's getColorByEntity: the foreground colour when colouring by partition
    uint32_t c = s_.colorCarousel == 0 || s_.surfaceFaces || s_.volumeFaces
                     ? s_.nodeColor
                     : entityColor(e, mesh::Family::Point, s_);
    if (s_.colorCarousel == 3 && !(s_.entityColor && s_.entityColor(e.dim, e.tag, c)))
      c = s_.foreground;
    for (size_t i = 0; i < e.numNodes(); ++i) {
      Dot d;
      copy3(d.p, &e.xyz[3 * i]);
      d.c = c;
      d.size = s_.nodeSize;
      sc_.dots.push_back(d);
    }
  }

 private:
  Scene& sc_;
  const MeshDrawSettings& s_;
  mesh::NodeIndex nodes_;
};

}  // namespace

void addMesh(Scene& scene, const mesh::Mesh& m, const MeshDrawSettings& s) {
  Builder b(scene, m, s);
  for (const mesh::MeshEntity& e : m.entities()) {
    for (size_t i = 0; i < e.numNodes(); ++i) scene.extend(&e.xyz[3 * i]);
    if (s.hidden && s.hidden(e.dim, e.tag)) continue;
    if (s.nodes) b.nodes(e);
    for (const mesh::ElementBlock& blk : e.blocks) b.block(e, blk);
  }
}

}  // namespace geovm::post::render
