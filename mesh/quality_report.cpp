// The 2D driver's log lines: Gmsh-like progress before each surface and the summary
// (element counts, quality, time) at the end of meshing; see surface_parts.h.
#include <fmt/format.h>

#include "mesh/quality.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {

std::string progressPrefix(size_t index, size_t count) {
  return count > 1 ? fmt::format("[{:3d}%] ", int(100 * index / count)) : std::string();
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
    const geo::SurfaceForm f = k.surfaceForm(s);
    const bool plane = f == geo::SurfaceForm::Plane || f == geo::SurfaceForm::OnSphere;
    what = fmt::format("{}, {}", plane ? "Plane" : "Surface", name);
  }
  return progressPrefix(index, count) + fmt::format("Meshing surface {} ({})", s, what);
}

std::string meshReport(const Mesh& mesh, int dim, double seconds) {
  const QualityReport q = meshQuality(mesh, dim);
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
