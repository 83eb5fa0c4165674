// The 2D meshing driver (see surface_mesher.h) and the unstructured mesher of plane
// surfaces; the other kinds live in the files named in surface_parts.h.
#include "mesh/surface_mesher.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <unordered_map>

#include "common/source_loc.h"
#include "mesh/delaunay2d.h"
#include "mesh/surface_parts.h"

namespace geovm::mesh {
namespace {
constexpr int kTriangle = 2;  // MSH type: 3-node triangle
}  // namespace

std::vector<Tag> curveChain(const geo::Model& model, const Mesh& mesh, int signedCurve) {
  const geo::Curve& c = model.curve(std::abs(signedCurve));
  const MeshEntity* ce = mesh.find(1, c.tag);
  const MeshEntity* pb = mesh.find(0, c.beg);
  const MeshEntity* pe = mesh.find(0, c.end);
  if (!ce || !pb || !pe || pb->nodeTags.empty() || pe->nodeTags.empty())
    throw ScriptError(fmt::format("Curve {} has no mesh", c.tag));
  std::vector<Tag> chain;
  chain.push_back(pb->nodeTags[0]);
  if (!ce->blocks.empty() && ce->numElements() > 0) {
    // The curve's elements run from begin to end (or reversed with ReverseMesh).
    const ElementBlock& b = ce->blocks[0];
    std::vector<Tag> nodes{b.nodes[0]};
    for (size_t i = 0; i < b.size(); ++i) nodes.push_back(b.nodes[2 * i + 1]);
    if (nodes.front() != chain.front()) std::reverse(nodes.begin(), nodes.end());
    chain = nodes;
  } else {
    chain.push_back(pe->nodeTags[0]);
  }
  if (signedCurve < 0) std::reverse(chain.begin(), chain.end());
  return chain;
}

namespace {

// Meshes one plane surface; returns the number of triangles.
// `boundary` locates the nodes of points and curves (whose arrays meshing a surface
// does not touch).
size_t meshPlaneSurface(SurfaceMeshContext& ctx, const geo::Surface& s) {
  const geo::Model& model = ctx.model;
  Mesh& mesh = ctx.mesh;
  const NodeIndex& boundary = ctx.boundary;
  const SurfaceMeshSettings& settings = ctx.settings;
  Tag& nextNode = ctx.nextNode;
  Tag& nextElement = ctx.nextElement;
  geo::SurfaceGeom g = model.surfaceGeom(s.tag);
  Tri2DInput in;
  std::vector<Tag> tags;               // input point -> mesh node
  std::unordered_map<Tag, int> index;  // mesh node -> input point
  auto pointOf = [&](Tag t) {
    auto [it, fresh] = index.try_emplace(t, int(tags.size()));
    if (fresh) {
      if (!boundary.has(t))
        throw ScriptError(fmt::format("Surface {}: boundary node {} has no coordinates", s.tag, t));
      const double* x = boundary.xyz(t);
      geo::Vec3 d = geo::Vec3(x[0], x[1], x[2]) - g.origin;
      in.xy.push_back(d.dot(g.axisU));
      in.xy.push_back(d.dot(g.axisV));
      tags.push_back(t);
    }
    return it->second;
  };
  // Twice the signed area of the outer loop in (u, v): Gmsh orients a plane surface's
  // triangles like its outer curve loop (counter-clockwise seen from the loop's normal).
  double outerArea2 = 0;
  auto loops = model.surfaceBoundaryLoops(s.tag);
  for (size_t l = 0; l < loops.size(); ++l)
    for (int c : loops[l]) {
      std::vector<Tag> chain = curveChain(model, mesh, c);
      for (size_t i = 0; i + 1 < chain.size(); ++i) {
        if (chain[i] == chain[i + 1]) continue;
        int a = pointOf(chain[i]), b = pointOf(chain[i + 1]);
        in.segments.push_back(a);
        in.segments.push_back(b);
        if (l == 0) outerArea2 += in.xy[2 * a] * in.xy[2 * b + 1] - in.xy[2 * b] * in.xy[2 * a + 1];
      }
    }
  Tri2DOptions opt;
  opt.algorithm = settings.algorithm == 5 ? Tri2DAlgorithm::Delaunay : Tri2DAlgorithm::Frontal;
  opt.extendFromBoundary = settings.extendFromBoundary;
  opt.sizeFactor = settings.sizeFactor;
  opt.minSize = settings.sizeMin;
  opt.maxSize = settings.sizeMax;
  opt.smoothingSteps = std::max(1, settings.smoothing);
  if (settings.field)
    opt.size = [&](double u, double v) {
      geo::Vec3 p = g.origin + u * g.axisU + v * g.axisV;
      return settings.field(p.x(), p.y(), p.z());
    };
  Tri2DMesh out;
  try {
    out = triangulate2D(in, opt);
  } catch (const Tri2DError& e) {
    throw ScriptError(fmt::format("Surface {}: {}", s.tag, e.what()));
  }
  MeshEntity& e = mesh.entity(2, s.tag);
  e.hasParams = true;
  std::vector<Tag> node(out.xy.size() / 2);
  for (size_t i = 0; i < node.size(); ++i) {
    if (i < tags.size()) {
      node[i] = tags[i];
      continue;
    }
    double uv[2] = {out.xy[2 * i], out.xy[2 * i + 1]};
    geo::Vec3 p = g.origin + uv[0] * g.axisU + uv[1] * g.axisV;
    e.addNode(nextNode, p.x(), p.y(), p.z(), uv);
    node[i] = nextNode++;
  }
  ElementBlock& b = e.block(kTriangle);
  const bool flip = (outerArea2 < 0) != s.reverseMesh;
  for (size_t t = 0; t + 2 < out.tris.size(); t += 3) {
    b.tags.push_back(nextElement++);
    b.nodes.push_back(node[out.tris[t]]);
    b.nodes.push_back(node[out.tris[t + (flip ? 2 : 1)]]);
    b.nodes.push_back(node[out.tris[t + (flip ? 1 : 2)]]);
  }
  return b.size();
}

}  // namespace

size_t meshUnstructuredSurface(SurfaceMeshContext& ctx, const geo::Surface& s) {
  std::string why;
  if (s.type != geo::SurfaceType::Plane)
    why = "filled (Surface) surfaces";
  else if (ctx.model.embedded().count({2, s.tag}))
    why = "surfaces with embedded entities";
  if (!why.empty())
    throw ScriptError(
        fmt::format("2D meshing of {} is not implemented yet (surface {})", why, s.tag));
  return meshPlaneSurface(ctx, s);
}

void meshSurfaces(const geo::Model& model, Mesh& mesh, const SurfaceMeshSettings& settings,
                  Log& log) {
  Tag nextNode = mesh.maxNodeTag() + 1, nextElement = mesh.maxElementTag() + 1;
  for (const auto& [tag, s] : model.surfaces()) mesh.entity(2, tag);  // no insertion below
  const NodeIndex boundary(mesh);  // built once: points' and curves' nodes do not move
  SurfaceMeshContext ctx{model, mesh, boundary, settings, log, nextNode, nextElement};
  const auto start = std::chrono::steady_clock::now();
  size_t index = 0;
  for (const auto& [tag, s] : model.surfaces()) {
    ctx.progress = progressPrefix(index, model.surfaces().size());
    log.info(surfaceProgress(s, settings, index++, model.surfaces().size()));
    const bool recombine = s.recombine || settings.recombineAll;
    if (s.extrude && s.extrude->layers.enabled) {
      meshExtrudedSurface(ctx, s);
    } else if (s.transfinite) {
      meshTransfiniteSurface(ctx, s);
    } else if (recombine && settings.recombinationAlgorithm >= 2) {
      meshFullQuadSurface(ctx, s);
    } else {
      meshUnstructuredSurface(ctx, s);
      if (recombine) recombineSurface(ctx, s);
    }
  }
  log.info(meshReport(mesh, 2, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()));
}

}  // namespace geovm::mesh
