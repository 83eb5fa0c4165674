// The mesh and the model's geometry as scene primitives, with Gmsh's display options
// and colours: mesh nodes, 1D elements, surface faces and edges, volume faces and edges
// (Mesh.*), coloured by element type, entity, physical group or partition
// (Mesh.ColorCarousel); geometry points, curves and surfaces (Geometry.*).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include "geometry/kernel.h"
#include "mesh/element_types.h"
#include "mesh/mesh_data.h"
#include "post/render/scene.h"

namespace geovm::post::render {

// Whether entity (dim, tag) is hidden (Hide, Show); empty: every entity shown.
using HiddenFn = std::function<bool(int dim, int tag)>;
// The colour given to entity (dim, tag) by a script (`Color c {..}`), if any.
using ColorFn = std::function<bool(int dim, int tag, uint32_t& color)>;

struct MeshDrawSettings {
  bool nodes = false, lines = false;  // Mesh.Nodes, Mesh.Lines
  bool surfaceFaces = false, surfaceEdges = true;
  bool volumeFaces = false, volumeEdges = true;
  int colorCarousel = 1;  // 0 element type, 1 entity, 2 physical group, 3 partition
  uint32_t carousel[20] = {};
  uint32_t nodeColor = pack(0, 0, 255), lineColor = pack(0, 0, 0);
  uint32_t typeColor[8] = {};  // by mesh::Family: point, line, triangle, quadrangle, ...
  uint32_t foreground = pack(85, 85, 85);
  bool light = true;
  float nodeSize = 4, lineWidth = 1;
  // Clipping planes (General.Clip0..5 with Mesh.Clip's bits): a*x + b*y + c*z + d >= 0
  // keeps an element (all of its nodes, General.ClipWholeElements-like).
  std::vector<std::array<double, 4>> clip;
  HiddenFn hidden;
  ColorFn entityColor;
};

// Adds the mesh's elements; extends the scene's box by every node.
void addMesh(Scene& scene, const mesh::Mesh& m, const MeshDrawSettings& s);

// One polygon (3 or 4 corners: n[idx[i]], or n[i] without idx) as one or two
// triangles of one group, filled or not, with its outline edges or not.
void addPolygon(Scene& sc, const mesh::NodeIndex& nodes, const mesh::Tag* n, const int* idx, int k,
                uint32_t c, bool faces, bool edges, uint32_t edgeColor, bool lit);
// A surface element, or a volume element's faces, filled with c, outlined in s.lineColor.
void addElementFaces(Scene& sc, const mesh::NodeIndex& nodes, const mesh::Tag* n,
                     const mesh::ElementType& t, uint32_t c, const MeshDrawSettings& s);

struct GeometryDrawSettings {
  bool points = true, curves = true, surfaces = false;
  uint32_t pointColor = pack(90, 90, 90), curveColor = pack(0, 0, 255);
  uint32_t surfaceColor = pack(128, 128, 128);
  float pointSize = 4, curveWidth = 2;
  bool light = true;
  int curveSamples = 20;  // segments per curve (Geometry.NumSubEdges)
  HiddenFn hidden;
  ColorFn entityColor;
};

// Adds the kernel's points, curves (sampled) and surfaces (sampled in their parameter
// plane, plane ones from their boundary); extends the scene's box by their boxes.
void addGeometry(Scene& scene, const geo::Kernel& k, const GeometryDrawSettings& s);

}  // namespace geovm::post::render
