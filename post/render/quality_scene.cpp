// The quality picture (geovm's, not Gmsh's; Print.Quality = 1): the elements of the
// mesh's highest dimension filled with the colour of their gamma (0 blue to 1 red, the
// jet map), edges in the line colour, a colour bar under the mesh and the histogram of
// gamma in 20 bins at the top right.
#include <algorithm>
#include <cstdio>

#include "mesh/element_types.h"
#include "mesh/quality.h"
#include "post/render/quality_scene.h"
#include "post/render/view_scene.h"

namespace geovm::post::render {

void addQualityMesh(Scene& scene, const mesh::Mesh& m, const MeshDrawSettings& s, int width,
                    int height) {
  const int dim = m.meshDim();
  const std::vector<uint32_t> table = colorMap(2);
  const int bins = 20;
  std::vector<double> counts(bins, 0.);
  mesh::NodeIndex nodes(m);
  MeshDrawSettings faces = s;
  faces.surfaceFaces = faces.volumeFaces = true;
  for (const mesh::MeshEntity& e : m.entities()) {
    for (size_t i = 0; i < e.numNodes(); ++i) scene.extend(&e.xyz[3 * i]);
    if (e.dim != dim || dim < 2 || (s.hidden && s.hidden(e.dim, e.tag))) continue;
    for (const mesh::ElementBlock& b : e.blocks) {
      const mesh::ElementType& t = mesh::elementType(b.type);
      if (t.dim != dim) continue;
      for (size_t i = 0; i < b.size(); ++i) {
        const mesh::Tag* n = &b.nodes[i * size_t(t.numNodes)];
        double xyz[24];
        for (int k = 0; k < t.numCorners && k < 8; ++k)
          for (int d = 0; d < 3; ++d) xyz[3 * k + d] = nodes.xyz(n[k])[d];
        double g = std::clamp(mesh::elementGamma(t.family, xyz), 0., 1.);
        counts[size_t(std::min(bins - 1, int(g * bins)))] += 1;
        uint32_t c = table[size_t(g * double(table.size() - 1) + 0.5)];
        addElementFaces(scene, nodes, n, t, c, faces);
      }
    }
  }
  Histogram h;
  h.w = std::min(220., width * 0.3), h.h = std::min(140., height * 0.25);
  h.x = width - h.w - 20, h.y = 40;
  h.counts = counts;
  for (int i = 0; i < bins; ++i)
    h.colors.push_back(table[size_t((i + 0.5) / bins * double(table.size() - 1))]);
  h.title = "gamma";
  scene.histograms.push_back(h);
  ColorBar bar;
  bar.w = width / 2., bar.h = 16, bar.x = width / 4., bar.y = height - 36;
  bar.colors = table;
  for (int i = 0; i <= 4; ++i) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%g", i / 4.);
    bar.ticks.push_back({i / 4., buf});
  }
  bar.title = "Element quality (gamma)";
  scene.bars.push_back(bar);
}

}  // namespace geovm::post::render
