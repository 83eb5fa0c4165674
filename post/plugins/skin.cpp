// Plugin(Skin), as Gmsh 4.8.4's: the boundary of a view's elements in a new list-based
// view (the faces of 3D elements, the edges of 2D elements that belong to one element
// only, with the values of their nodes at every step). Faces are told apart by their
// barycenter within 1e-12 of the view's size, and the new elements come in decreasing
// order of those barycenters (x, then y, then z), as in Gmsh. `Visible` leaves out the hidden
// entities of a mesh-based view. With FromMesh, the boundary of the session's mesh
// itself: the faces (edges) of the elements of the model's highest dimension that
// belong to one element only (corners only: first-order triangles, quadrangles or
// lines) become the elements of a new discrete surface (curve), tagged one above the
// largest of its dimension, as Gmsh does; `Visible` leaves out hidden entities.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "mesh/element_types.h"
#include "post/views/model_data.h"

#include "post/plugins/list_elements.h"
#include "post/plugins/plugin.h"

namespace geovm::post {

namespace {

// The boundary faces (or edges) of each shape, by node index (-1: none).
struct Boundary {
  int count;
  int n[6][4];
};
constexpr Boundary kBoundaries[kNumShapes] = {
    {0, {}},
    {0, {}},
    {3, {{0, 1, -1, -1}, {1, 2, -1, -1}, {2, 0, -1, -1}}},
    {4, {{0, 1, -1, -1}, {1, 2, -1, -1}, {2, 3, -1, -1}, {3, 0, -1, -1}}},
    {4, {{0, 1, 3, -1}, {0, 2, 1, -1}, {0, 3, 2, -1}, {1, 2, 3, -1}}},
    {6, {{0, 1, 5, 4}, {0, 3, 2, 1}, {0, 4, 7, 3}, {1, 2, 6, 5}, {2, 3, 7, 6}, {4, 5, 6, 7}}},
    {5, {{0, 1, 4, 3}, {0, 3, 5, 2}, {1, 2, 5, 4}, {0, 2, 1, -1}, {3, 4, 5, -1}}},
    {5, {{0, 3, 2, 1}, {0, 1, 4, -1}, {0, 4, 3, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}}}};

struct Face {
  int numComp = 1;
  std::vector<double> x, y, z, v;
  double c[3] = {0, 0, 0};  // barycenter
};

struct FaceLess {
  double tol;
  bool operator()(const Face& a, const Face& b) const {
    for (int k = 0; k < 3; ++k) {
      if (a.c[k] - b.c[k] > tol) return true;
      if (a.c[k] - b.c[k] < -tol) return false;
    }
    return false;
  }
};

// Skin FromMesh: the boundary of the mesh's elements of the model's dimension.
void skinOfMesh(PluginHost& host, bool visible) {
  mesh::Mesh& m = host.editMesh();
  int dim = 0, maxTag = 0;
  for (const mesh::MeshEntity& e : m.entities()) dim = std::max(dim, e.dim);
  if (dim < 2) return;
  // sorted corner tags -> the face (edge) as its element orders it; found twice: inside
  std::map<std::vector<mesh::Tag>, std::vector<mesh::Tag>> faces;
  for (const mesh::MeshEntity& e : m.entities()) {
    if (e.dim == dim - 1) maxTag = std::max(maxTag, e.tag);
    if (e.dim != dim || (visible && !host.entityVisible(e.dim, e.tag))) continue;
    for (const mesh::ElementBlock& b : e.blocks) {
      const mesh::ElementType& t = mesh::elementType(b.type);
      const Boundary& bd = kBoundaries[shapeOf(t.family)];
      for (size_t el = 0; el < b.size(); ++el) {
        const mesh::Tag* n = &b.nodes[el * size_t(t.numNodes)];
        for (int i = 0; i < bd.count; ++i) {
          std::vector<mesh::Tag> f;
          for (int nod : bd.n[i])
            if (nod >= 0) f.push_back(n[nod]);
          std::vector<mesh::Tag> key = f;
          std::sort(key.begin(), key.end());
          auto [it, added] = faces.try_emplace(std::move(key), std::move(f));
          if (!added) faces.erase(it);
        }
      }
    }
  }
  mesh::Tag next = m.maxElementTag() + 1;
  mesh::MeshEntity& skin = m.entity(dim - 1, maxTag + 1);
  skin.discrete = true;
  for (const auto& [key, f] : faces) {
    int type = f.size() == 2 ? 1 : f.size() == 3 ? 2 : 3;  // line, triangle, quadrangle
    mesh::ElementBlock& b = skin.block(type);
    b.tags.push_back(next++);
    b.nodes.insert(b.nodes.end(), f.begin(), f.end());
  }
}

}  // namespace

void runSkin(const PluginValues& v, PluginHost& host) {
  if (v.number("FromMesh") != 0) return skinOfMesh(host, v.number("Visible") != 0);
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  bool visible = v.number("Visible") != 0;
  std::shared_ptr<const ListData> d = shownListData(host, index, visible);
  host.info(fmt::format("Extracting boundary from View[{}]", index));
  const BBox& b = d->bbox;
  double size =
      b.empty() ? 1.
                : std::sqrt(std::pow(b.max[0] - b.min[0], 2) + std::pow(b.max[1] - b.min[1], 2) +
                            std::pow(b.max[2] - b.min[2], 2));
  std::set<Face, FaceLess> skin(FaceLess{1e-12 * (size > 0 ? size : 1.)});
  forEachListElement(*d, [&](const ConstListElement& e) {
    const Boundary& bd = kBoundaries[e.shape];
    for (int i = 0; i < bd.count; ++i) {
      Face f;
      f.numComp = e.numComp;
      for (int nod : bd.n[i]) {
        if (nod < 0) continue;
        f.x.push_back(e.x(nod));
        f.y.push_back(e.y(nod));
        f.z.push_back(e.z(nod));
      }
      double nn = double(f.x.size());
      for (size_t j = 0; j < f.x.size(); ++j)
        f.c[0] += f.x[j] / nn, f.c[1] += f.y[j] / nn, f.c[2] += f.z[j] / nn;
      auto it = skin.find(f);
      if (it != skin.end()) {
        skin.erase(it);
        continue;
      }
      for (int s = 0; s < e.steps; ++s)
        for (int nod : bd.n[i])
          if (nod >= 0) f.v.insert(f.v.end(), e.value(s, nod), e.value(s, nod) + e.numComp);
      skin.insert(std::move(f));
    }
  });
  auto out = std::make_shared<ListData>();
  std::vector<double> coords;
  for (const Face& f : skin) {
    coords.clear();
    for (size_t j = 0; j < f.x.size(); ++j) coords.insert(coords.end(), {f.x[j], f.y[j], f.z[j]});
    Shape s = f.x.size() == 2 ? kLine : f.x.size() == 3 ? kTriangle : kQuadrangle;
    int field = f.numComp == 1 ? 0 : f.numComp == 3 ? 1 : 2;
    out->addElement(3 * s + field, false, coords, f.v);
  }
  out->time = d->time;
  out->name = d->name + "_Skin";
  out->finalize();
  host.addView(out, d->name + "_Skin.pos");
}

}  // namespace geovm::post
