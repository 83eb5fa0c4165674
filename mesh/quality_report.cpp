// The 2D driver's log lines: Gmsh-like progress before each surface and the summary
// (element counts, quality, time) at the end of meshing; see surface_parts.h.
#include <fmt/format.h>

#include <algorithm>

#include "mesh/quality.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {

// Gmsh's progress meter (Msg::ProgressMeter with its default step of 10): after each
// entity meshed, the percentage shown rises by steps of 10 until it reaches the share
// of entities done (it stays when the share is still below it), 100 at most; lines
// printed while `index` of `count` entities are done carry it, when count > 1.
std::string progressPrefix(size_t index, size_t count) {
  if (count <= 1) return std::string();
  int shown = 0;
  for (size_t done = 1; done <= index; done++) {
    const double percent = 100. * double(done) / double(count);
    if (percent < shown && done < count) continue;
    while (shown < percent) shown += 10;
    shown = std::min(shown, 100);
  }
  return fmt::format("[{:3d}%] ", shown);
}

std::string surfaceProgress(const geo::Kernel& k, int s, const geo::SurfaceAttributes& a,
                            const SurfaceMeshSettings& settings, size_t index, size_t count) {
  std::string what;
  if (layeredExtrusion(k, s)) {
    what = "Extruded";
  } else if (a.transfinite) {
    what = "Transfinite";
  } else {
    const int algo = a.meshAlgorithm > 0 ? a.meshAlgorithm : settings.algorithm;
    const char* name = algo == 5   ? "Delaunay"
                       : algo == 1 ? "MeshAdapt"
                       : algo == 8 ? "Frontal-Delaunay for Quads"
                                   : "Frontal-Delaunay";
    what = fmt::format("{}, {}", k.surfaceTypeName(s), name);
  }
  return progressPrefix(index, count) + fmt::format("Meshing surface {} ({})", s, what);
}

std::string meshReport(const Mesh& mesh, int dim, double seconds, int threads) {
  const QualityReport q = meshQuality(mesh, dim, threads);
  std::string counts;
  const std::pair<Family, const char*> names[] = {
      {Family::Triangle, "triangles"},     {Family::Quadrangle, "quadrangles"},
      {Family::Tetrahedron, "tetrahedra"}, {Family::Hexahedron, "hexahedra"},
      {Family::Prism, "prisms"},           {Family::Pyramid, "pyramids"}};
  for (const auto& [f, name] : names) {
    auto it = q.counts.find(f);
    if (it != q.counts.end() && it->second) counts += fmt::format(", {} {}", it->second, name);
  }
  if (q.gamma.count == 0)
    return fmt::format("{}D mesh: {} nodes, no elements (Wall {:g}s)", dim, mesh.numNodes(),
                       seconds);
  return fmt::format(
      "{}D mesh: {} nodes{}; quality gamma min {:.4g} mean {:.4g}, SICN min {:.4g} mean {:.4g} "
      "(Wall {:g}s)",
      dim, mesh.numNodes(), counts, q.gamma.min, q.gamma.mean(), q.sicn.min, q.sicn.mean(),
      seconds);
}

}  // namespace geovm::mesh
