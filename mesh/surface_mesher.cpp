// The 2D meshing driver (see surface_mesher.h); the unstructured path (plane and curved
// surfaces) is in surface_param.cpp, the other kinds in the files named in surface_parts.h.
#include "mesh/surface_mesher.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "common/source_loc.h"

#include "mesh/boundary_layer/boundary_layer_extrude.h"
#include "mesh/tri2d/compound_surface.h"
#include "mesh/tri2d/surface_param.h"

namespace geovm::mesh {

std::vector<Tag> curveChain(const geo::Kernel& k, const Mesh& mesh, int signedCurve) {
  const int tag = std::abs(signedCurve);
  const auto [beg, end] = k.curveEndPoints(tag);
  const MeshEntity* ce = mesh.find(1, tag);
  const MeshEntity* pb = mesh.find(0, beg);
  const MeshEntity* pe = mesh.find(0, end);
  if (!ce || !pb || !pe || pb->nodeTags.empty() || pe->nodeTags.empty())
    throw ScriptError(fmt::format("Curve {} has no mesh", tag));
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

std::vector<int> surfaceCurves(const geo::Kernel& k, int surface) {
  std::vector<int> out;
  for (const std::vector<int>& wire : k.surfaceWires(surface))
    out.insert(out.end(), wire.begin(), wire.end());
  return out;
}

const geo::ExtrusionInfo* layeredExtrusion(const geo::Kernel& k, int surface) {
  const geo::ExtrusionInfo* x = k.extrusion(2, surface);
  return x && x->layers.enabled ? x : nullptr;
}

size_t meshUnstructuredSurface(SurfaceMeshContext& ctx, int s) {
  return meshParametricSurface(ctx, s);
}

namespace {

// Warns once per run about each algorithm value some surface asks for that is not
// implemented (those surfaces are meshed with Frontal-Delaunay).
void warnAlgorithmFallbacks(const geo::Kernel& k, const geo::MeshAttributes& attrs,
                            const SurfaceMeshSettings& settings, Log& log) {
  std::set<std::string> warned;
  for (int tag : k.entityTags(2)) {
    const geo::SurfaceAttributes& a = attrs.surface(tag);
    if (layeredExtrusion(k, tag) || a.transfinite) continue;
    const int requested = requestedAlgorithm(a, settings);
    if (requested == 5 || requested == 6 || requested == 3) continue;  // (most surfaces)
    if (requested == 7 && settings.metric) continue;  // anisotropic: metric_surface.cpp
    const bool plane = k.surfaceForm(tag) == geo::SurfaceForm::Plane;
    const AlgorithmChoice c = surfaceAlgorithm(requested, plane);
    if (!c.fallback.empty() && warned.insert(c.fallback).second)
      log.warningf(
          "Mesh algorithm {}: surfaces that ask for it are meshed with Frontal-Delaunay (6)",
          c.fallback);
  }
}

}  // namespace

void meshSurfaces(const geo::Kernel& k, const geo::MeshAttributes& attrs, Mesh& mesh,
                  const SurfaceMeshSettings& settings, Log& log) {
  Tag nextNode = mesh.maxNodeTag() + 1, nextElement = mesh.maxElementTag() + 1;
  const std::vector<int> surfaces = k.entityTags(2);
  for (int tag : surfaces) mesh.entity(2, tag);  // no insertion below
  warnAlgorithmFallbacks(k, attrs, settings, log);
  const auto start = std::chrono::steady_clock::now();
  size_t index = 0;
  std::set<int> meshed;
  // Meshes the surfaces of `only` (all when null) not meshed yet. As Gmsh, passes over
  // them until none is pending: the top of a layered extrusion waits for its source.
  auto meshSet = [&](const std::set<int>* only, const BoundaryLayerNormals* normals) {
    const NodeIndex boundary(mesh);  // points' and curves' nodes do not move while meshing
    SurfaceMeshContext ctx{k, attrs, mesh, boundary, settings, log, nextNode, nextElement};
    ctx.normals = normals;
    for (bool progress = true; progress && meshed.size() < surfaces.size();) {
      progress = false;
      for (int tag : surfaces) {
        if (meshed.count(tag) || (only && !only->count(tag))) continue;
        const bool layered = layeredExtrusion(k, tag) != nullptr;
        if (layered && !extrudedSurfaceReady(k, tag, meshed)) continue;
        ctx.progress = progressPrefix(index, surfaces.size());
        const geo::SurfaceAttributes& a = attrs.surface(tag);
        log.info(surfaceProgress(k, tag, a, settings, index++, surfaces.size()));
        const bool recombine = a.recombine || settings.recombineAll;
        const bool builtIn = !k.meshedInOwnParameters(tag);
        if (layered) {
          meshExtrudedSurface(ctx, tag);
        } else if (a.transfinite && builtIn) {
          meshTransfiniteSurface(ctx, tag);
        } else if (a.transfinite) {
          meshCurveImageTransfinite(ctx, tag);
        } else if (recombine && settings.recombinationAlgorithm >= 2 && builtIn) {
          meshFullQuadSurface(ctx, tag);
        } else {
          // Either kernel's triangles go through the same recombination and clean-up.
          if (builtIn)
            meshUnstructuredSurface(ctx, tag);
          else
            meshCurveImageSurface(ctx, tag);
          if (recombine) recombineSurface(ctx, tag);
        }
        meshed.insert(tag);
        progress = true;
      }
    }
  };
  if (hasBoundaryLayers(k))
    meshSurfacesWithBoundaryLayers(
        k, mesh,
        [&](const std::set<int>& only, const BoundaryLayerNormals* n) { meshSet(&only, n); },
        settings.remeshCurves, nextNode, nextElement, log, settings.views, settings.backgroundSize);
  else
    meshSet(nullptr, nullptr);
  for (int tag : surfaces)
    if (!meshed.count(tag)) {
      const geo::ExtrusionInfo* x = k.extrusion(2, tag);
      throw ScriptError(fmt::format("Surface {}: its extrusion source {} cannot be meshed", tag,
                                    x ? x->source : 0));
    }
  {
    const NodeIndex boundary(mesh);
    SurfaceMeshContext ctx{k, attrs, mesh, boundary, settings, log, nextNode, nextElement};
    meshCompoundSurfaces(ctx);  // after their members
  }
  log.info(meshReport(
      mesh, 2, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()));
}

}  // namespace geovm::mesh
