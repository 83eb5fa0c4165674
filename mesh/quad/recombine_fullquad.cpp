// Full-quad recombination (Mesh.RecombinationAlgorithm 2 and 3), as Gmsh does it: the
// surface is triangulated on every other node of its boundary mesh, recombined (simple
// or blossom), then every element is split into quadrangles (a quadrangle into 4, a
// triangle into 3) with the boundary's removed nodes as the edge nodes, so the result is
// all quadrangles of about the requested size and the curves keep their mesh. The curves
// therefore need an even number of elements (the 1D mesher gives them one, see
// mesher1d.h recombineParity, unless they are transfinite).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <unordered_map>

#include "common/source_loc.h"
#include "mesh/high_order.h"
#include "mesh/quad/recombine.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {
namespace {

constexpr int kLine = 1;

// Halves the line meshes of the surface's curves for the time of the triangulation, and
// puts them back (also on errors).
class HalvedBoundary {
 public:
  HalvedBoundary(Mesh& mesh, const std::set<int>& curves, int surface, EdgeNodes& mids)
      : mesh_(mesh) {
    for (int c : curves) {
      MeshEntity* ce = mesh.find(1, c);
      if (!ce) continue;
      for (ElementBlock& b : ce->blocks) {
        if (b.type != kLine || b.size() == 0) continue;
        if (b.size() % 2 != 0) {
          restore();
          throw ScriptError(
              fmt::format("Surface {}: full-quad recombination needs an even number of elements on "
                          "curve {} (it has {})",
                          surface, c, b.size()));
        }
        saved_.push_back({c, b});
        ElementBlock half{kLine, {}, {}};
        for (size_t i = 0; i + 1 < b.size(); i += 2) {
          half.nodes.insert(half.nodes.end(), {b.nodes[2 * i], b.nodes[2 * i + 3]});
          half.tags.push_back(b.tags[i]);
          mids.add(b.nodes[2 * i], b.nodes[2 * i + 3], b.nodes[2 * i + 1]);
        }
        b = std::move(half);
      }
    }
  }
  ~HalvedBoundary() { restore(); }
  void restore() {
    for (auto& [c, b] : saved_)
      for (ElementBlock& cur : mesh_.find(1, c)->blocks)
        if (cur.type == kLine) cur = b;
    saved_.clear();
  }

 private:
  Mesh& mesh_;
  std::vector<std::pair<int, ElementBlock>> saved_;
};

}  // namespace

size_t meshFullQuadSurface(SurfaceMeshContext& ctx, int s) {
  std::set<int> curves;
  for (int c : surfaceCurves(ctx.kernel, s)) curves.insert(std::abs(c));
  EdgeNodes mids;
  const Tag firstElement = ctx.nextElement;
  {
    HalvedBoundary halved(ctx.mesh, curves, s, mids);
    meshUnstructuredSurface(ctx, s);
  }
  MeshEntity& e = ctx.mesh.entity(2, s);
  auto pointers = [&]() {
    auto own = std::make_shared<std::unordered_map<Tag, const double*>>();
    for (size_t i = 0; i < e.nodeTags.size(); ++i) (*own)[e.nodeTags[i]] = &e.xyz[3 * i];
    return NodeCoords([own, &ctx, s](Tag t) -> const double* {
      auto it = own->find(t);
      if (it != own->end()) return it->second;
      if (!ctx.boundary.has(t))
        throw ScriptError(fmt::format("Surface {}: node {} has no coordinates", s, t));
      return ctx.boundary.xyz(t);
    });
  };
  const int algo = ctx.settings.recombinationAlgorithm;
  RecombineStats st = recombineTriangles(e, pointers(), nullptr, algo == 3 ? 1 : 0,
                                         ctx.attrs.surface(s).recombineAngle, ctx.nextElement);
  quadStatistics(e, pointers(), st);
  if (algo == 3) ctx.log.info(ctx.progress + blossomReport(st));
  ctx.log.info(ctx.progress + recombineReport(st, algo == 3));
  // Split, with positions by value (the split adds nodes to e).
  std::unordered_map<Tag, geo::Vec3> own;
  for (size_t i = 0; i < e.nodeTags.size(); ++i)
    own[e.nodeTags[i]] = geo::Vec3(e.xyz[3 * i], e.xyz[3 * i + 1], e.xyz[3 * i + 2]);
  NodePos pos = [&](Tag t) {
    auto it = own.find(t);
    if (it != own.end()) return it->second;
    const double* p = ctx.boundary.xyz(t);
    return geo::Vec3(p[0], p[1], p[2]);
  };
  Tag next = firstElement;
  splitSurfaceElements(e, mids, true, surfaceNodeMaker(&ctx.kernel, e, false, pos, ctx.nextNode),
                       next);
  ctx.nextElement = next;
  const std::unique_ptr<geo::SurfaceShape> g = ctx.kernel.surfaceShape(s);
  NodeCoords after = pointers();
  smoothSurface(e, after, g.get(), kQuadSmoothingSweeps * ctx.settings.smoothing,
                ctx.kernel.surfaceForm(s));
  quadStatistics(e, after, st);
  ctx.log.info(ctx.progress + recombineReport(st, algo == 3));
  return e.numElements();
}

}  // namespace geovm::mesh
