// A structured mesh of the unit cube for tests and benchmarks: n^3 hexahedra on volume
// 1, the boundary quadrangles on surfaces 1..6, physical groups "solid" (3, 10) and
// "walls" (2, 1), and optionally an unsaved curve with line elements.
#pragma once
#include "mesh/mesh_data.h"

namespace geovm::mesh::test {

inline Mesh boxHexMesh(int n, bool extraCurve = false) {
  Mesh m;
  const size_t p = size_t(n) + 1;
  auto id = [&](size_t i, size_t j, size_t k) { return Tag(1 + i + p * (j + p * k)); };
  for (int s = 1; s <= 6; s++) m.entity(2, s);
  MeshEntity& vol = m.entity(3, 1);
  vol.nodeTags.reserve(p * p * p);
  for (size_t k = 0; k < p; k++)
    for (size_t j = 0; j < p; j++)
      for (size_t i = 0; i < p; i++) vol.addNode(id(i, j, k), double(i) / n, double(j) / n, double(k) / n);
  ElementBlock& hex = vol.block(5);
  Tag e = 1;
  for (size_t k = 0; k < size_t(n); k++)
    for (size_t j = 0; j < size_t(n); j++)
      for (size_t i = 0; i < size_t(n); i++) {
        hex.tags.push_back(e++);
        Tag v[8] = {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                    id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        hex.nodes.insert(hex.nodes.end(), v, v + 8);
      }
  // faces: z=0, z=1, y=0, y=1, x=0, x=1
  for (int s = 0; s < 6; s++) {
    ElementBlock& q = m.entity(2, s + 1).block(3);
    for (size_t a = 0; a < size_t(n); a++)
      for (size_t b = 0; b < size_t(n); b++) {
        size_t c = (s % 2) ? size_t(n) : 0;
        auto at = [&](size_t u, size_t v) {
          if (s < 2) return id(u, v, c);
          if (s < 4) return id(u, c, v);
          return id(c, u, v);
        };
        q.tags.push_back(e++);
        Tag v[4] = {at(a, b), at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)};
        q.nodes.insert(q.nodes.end(), v, v + 4);
      }
  }
  m.entity(3, 1).boundary = {1, 2, 3, 4, 5, 6};
  if (extraCurve) {
    MeshEntity& c = m.entity(1, 1);
    ElementBlock& l = c.block(1);
    for (size_t i = 0; i < size_t(n); i++) {
      l.tags.push_back(e++);
      l.nodes.insert(l.nodes.end(), {id(i, 0, 0), id(i + 1, 0, 0)});
    }
  }
  m.addPhysical(3, 10, {1}, "solid");
  m.addPhysical(2, 1, {1, 2, 3, 4, 5, 6}, "walls");
  m.updateBoundingBoxes();
  return m;
}

}  // namespace geovm::mesh::test
