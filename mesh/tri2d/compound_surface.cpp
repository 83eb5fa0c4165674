// Meshing of compound surfaces (see compound_surface.h): the patch of the members'
// triangles, the discrete surface's boundary and embedded constraints in the patch's
// disk, the kernel run with the map's metric, and the new mesh classified on the members.
#include "mesh/tri2d/compound_surface.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <unordered_map>

#include "common/source_loc.h"
#include "mesh/mesh_ops.h"
#include "mesh/tri2d/compound_param.h"
#include "mesh/tri2d/surface_param.h"

namespace geovm::mesh {
namespace {

constexpr int kLine = 1;      // MSH type: 2-node line
constexpr int kTriangle = 2;  // MSH type: 3-node triangle
constexpr int kCompoundOffset = 100000;

// The members of a compound that are surfaces of kernel k, in the order given.
std::vector<int> members(const geo::Kernel& k, const geo::Compound& c) {
  std::vector<int> out;
  for (int t : c.tags)
    if (k.hasEntity(2, std::abs(t)) && std::find(out.begin(), out.end(), std::abs(t)) == out.end())
      out.push_back(std::abs(t));
  return out;
}

// Curve -> the discrete curve of its `Compound Curve` (100000 + the smallest member).
std::map<int, int> compoundCurveOf(const geo::Kernel& k, const geo::MeshAttributes& attrs) {
  std::map<int, int> out;
  for (const geo::Compound& c : attrs.compounds()) {
    if (c.dim != 1) continue;
    std::vector<int> curves;
    for (int t : c.tags)
      if (k.hasEntity(1, std::abs(t))) curves.push_back(std::abs(t));
    if (curves.empty()) continue;
    const int tag = kCompoundOffset + *std::min_element(curves.begin(), curves.end());
    for (int t : curves) out[t] = tag;
  }
  return out;
}

// The union of the members' triangles: nodes (mesh tags and coordinates) and triangles
// with the member each comes from.
struct Patch {
  std::vector<Tag> tags;
  std::unordered_map<Tag, int> index;
  std::vector<double> xyz;
  std::vector<int> tris, owner;

  int node(Tag t, const double* x) {
    auto [it, fresh] = index.try_emplace(t, int(tags.size()));
    if (fresh) tags.push_back(t), xyz.insert(xyz.end(), x, x + 3);
    return it->second;
  }
};

Patch gatherPatch(const SurfaceMeshContext& ctx, const std::vector<int>& ms) {
  Patch p;
  for (int m : ms) {
    const MeshEntity* e = ctx.mesh.find(2, m);
    if (!e) continue;
    std::unordered_map<Tag, const double*> own;
    for (size_t i = 0; i < e->numNodes(); ++i) own[e->nodeTags[i]] = &e->xyz[3 * i];
    for (const ElementBlock& b : e->blocks) {
      if (b.size() == 0) continue;
      if (b.type != kTriangle)
        throw ScriptError(
            fmt::format("Compound Surface: meshing a compound whose member {} has elements of MSH "
                        "type {} (not triangles) "
                        "is not implemented yet",
                        m, b.type));
      for (size_t k = 0; k < b.nodes.size(); ++k) {
        const Tag t = b.nodes[k];
        auto it = own.find(t);
        const double* x = it != own.end()       ? it->second
                          : ctx.boundary.has(t) ? ctx.boundary.xyz(t)
                                                : nullptr;
        if (!x)
          throw ScriptError(
              fmt::format("Compound Surface: node {} of surface {} has no coordinates", t, m));
        p.tris.push_back(p.node(t, x));
      }
      p.owner.insert(p.owner.end(), b.size(), m);
    }
  }
  return p;
}

// The kernel's input for the discrete surface: its boundary curves' segments and the
// members' embedded points and curves, in the patch's disk.
class DiscreteDomain {
 public:
  DiscreteDomain(const SurfaceMeshContext& ctx, const Patch& patch, const CompoundParam& param)
      : ctx_(ctx), patch_(patch), param_(param) {}

  Tri2DInput in;
  std::vector<Tag> tags;  // input point -> mesh node

  void addCurve(int curve, bool boundary) {
    const MeshEntity* e = ctx_.mesh.find(1, curve);
    if (!e) return;
    for (const ElementBlock& b : e->blocks) {
      if (b.type != kLine) continue;
      for (size_t i = 0; i + 1 < b.nodes.size(); i += 2) {
        const int a = point(b.nodes[i], boundary), c = point(b.nodes[i + 1], boundary);
        if (a == c) continue;
        std::vector<int>& segs = boundary ? in.segments : in.embeddedSegments;
        segs.push_back(a), segs.push_back(c);
        const double l = std::sqrt(dist2(xyz(b.nodes[i]), xyz(b.nodes[i + 1])));
        len_[a] += l, len_[c] += l, cnt_[a] += 1, cnt_[c] += 1;
      }
    }
  }
  void addPoint(int pointTag, double lc) {
    const MeshEntity* e = ctx_.mesh.find(0, pointTag);
    if (!e || e->nodeTags.empty()) return;
    const int p = point(e->nodeTags[0], false);
    if (lc > 0) lc_[p] = lc;
  }
  // 3D sizes: the mean length of a point's segments, else its prescribed size.
  void setPointSizes(double factor) {
    in.pointSize.assign(tags.size(), 0.);
    for (size_t p = 0; p < tags.size(); ++p) {
      if (cnt_[p] > 0)
        in.pointSize[p] = len_[p] / cnt_[p];
      else if (lc_.count(int(p)))
        in.pointSize[p] = lc_.at(int(p)) * factor;
    }
  }

 private:
  const SurfaceMeshContext& ctx_;
  const Patch& patch_;
  const CompoundParam& param_;
  std::unordered_map<Tag, int> index_;
  std::vector<double> len_, cnt_;
  std::map<int, double> lc_;

  static double dist2(const double* a, const double* b) {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
           (a[2] - b[2]) * (a[2] - b[2]);
  }
  const double* xyz(Tag t) const {
    if (!ctx_.boundary.has(t))
      throw ScriptError(fmt::format("Compound Surface: node {} has no coordinates", t));
    return ctx_.boundary.xyz(t);
  }
  // The input point of node t: (u, v) from the patch when the node is one of its nodes,
  // else from the closest point of the patch's boundary (or of the patch, inside).
  int point(Tag t, bool boundary) {
    auto [it, fresh] = index_.try_emplace(t, int(tags.size()));
    if (!fresh) return it->second;
    std::array<double, 2> uv;
    auto own = patch_.index.find(t);
    if (own != patch_.index.end())
      uv = param_.nodeParam(own->second);
    else
      uv = boundary ? param_.boundaryParam(xyz(t)) : param_.projectParam(xyz(t));
    in.xy.push_back(uv[0]);
    in.xy.push_back(uv[1]);
    tags.push_back(t);
    len_.push_back(0.), cnt_.push_back(0.);
    return it->second;
  }
};

// The discrete surface's boundary: the members' curves used by one member only, each
// replaced by its compound curve if it has one (sorted tags, as Gmsh lists them).
std::vector<int> compoundBoundary(const geo::Kernel& k, const geo::MeshAttributes& attrs,
                                  const std::vector<int>& ms) {
  std::map<int, int> uses;
  for (int m : ms)
    for (int c : surfaceCurves(k, m)) uses[std::abs(c)]++;
  const std::map<int, int> replaced = compoundCurveOf(k, attrs);
  std::set<int> out;
  for (const auto& [c, n] : uses)
    if (n == 1) {
      auto it = replaced.find(c);
      out.insert(it != replaced.end() ? it->second : c);
    }
  return {out.begin(), out.end()};
}

// Meshes one compound; returns the number of triangles made.
size_t meshCompound(SurfaceMeshContext& ctx, const std::vector<int>& ms, size_t index,
                    size_t count) {
  const SurfaceMeshSettings& settings = ctx.settings;
  const int tag = kCompoundOffset + ms.front();
  const int requested = settings.algorithm;
  const AlgorithmChoice choice = surfaceAlgorithm(requested, false);
  const char* algoName = requested == 5                     ? "Delaunay"
                         : requested == 1 || requested == 2 ? "MeshAdapt"
                                                            : "Frontal-Delaunay";

  Patch patch = gatherPatch(ctx, ms);
  if (patch.tris.empty())
    throw ScriptError(fmt::format("Compound Surface {}: its members have no mesh", ms.front()));
  std::unique_ptr<CompoundParam> param;
  try {
    param = std::make_unique<CompoundParam>(patch.xyz, patch.tris);
  } catch (const CompoundParam::ParamError& e) {
    throw ScriptError(
        fmt::format("Compound Surface {}: cannot parametrise the union of its members' meshes: {} "
                    "(splitting it into parametrisable parts is not implemented yet)",
                    ms.front(), e.what()));
  }

  if (param->planar())
    ctx.log.infof("{}Discrete surface {} is planar, simplifying parametrization",
                  progressPrefix(index, count), tag);
  ctx.log.info(progressPrefix(index, count) +
               fmt::format("Meshing surface {} (Discrete surface, {})", tag, algoName));
  const std::vector<int> boundary = compoundBoundary(ctx.kernel, ctx.attrs, ms);
  DiscreteDomain dom(ctx, patch, *param);
  for (int c : boundary) dom.addCurve(c, true);
  for (int m : ms) {
    for (const geo::DimTag& e : ctx.attrs.embeddedIn(2, m)) {
      if (e.dim == 0) dom.addPoint(std::abs(e.tag), ctx.kernel.pointSize(std::abs(e.tag)));
      if (e.dim == 1) dom.addCurve(std::abs(e.tag), false);
    }
  }
  dom.setPointSizes(settings.sizeFactor);

  Tri2DOptions opt = surfaceKernelOptions(settings, requested, false, -1);
  opt.refine = choice.refine;
  const CompoundParam& P = *param;
  if (settings.field)
    opt.size = [&](double u, double v) {
      const std::array<double, 3> x = P.point(P.locate(u, v));
      return settings.field(tag, x[0], x[1], x[2]);
    };
  // The sizes at the boundary nodes are the mean lengths of their segments: Gmsh's
  // compound meshes show it (benchmarks/2d/compound_with_physicals.geo: 6 triangles, none
  // inside), not the shortest edges of the initial triangulation as on other surfaces.
  opt.sizeFromInitialMesh = false;
  opt.firstForm = [&P](double u, double v, double g[3]) {
    const double* f = P.firstForm(P.locate(u, v).tri);
    std::copy(f, f + 3, g);
  };
  Tri2DMesh out;
  try {
    out = triangulate2D(dom.in, opt);
  } catch (const Tri2DError& e) {
    throw ScriptError(fmt::format("Surface {}: {}", tag, e.what()));
  }

  // Where the new mesh goes: the members (classified) or the discrete surface.
  ctx.mesh.entity(2, tag);  // created before references to entities are taken
  if (settings.compoundClassify)
    for (int m : ms) {
      MeshEntity& e = ctx.mesh.entity(2, m);
      e.clearMesh();
      e.hasParams = false;
    }
  std::vector<Tag> node(out.xy.size() / 2);
  std::vector<int> on(node.size(), 0);  // the member holding each new node (0: input point)
  for (size_t i = 0; i < node.size(); ++i) {
    if (i < dom.tags.size()) {
      node[i] = dom.tags[i];
      continue;
    }
    const CompoundParam::Location l = P.locate(out.xy[2 * i], out.xy[2 * i + 1]);
    const std::array<double, 3> x = P.point(l);
    on[i] = patch.owner[l.tri];
    node[i] = ctx.nextNode++;
    ctx.mesh.entity(2, settings.compoundClassify ? on[i] : tag).addNode(node[i], x[0], x[1], x[2]);
  }
  size_t made = 0;
  for (size_t t = 0; t + 2 < out.tris.size(); t += 3) {
    const int* v = &out.tris[t];
    if (node[v[0]] == node[v[1]] || node[v[1]] == node[v[2]] || node[v[0]] == node[v[2]]) continue;
    int target = tag;
    if (settings.compoundClassify) {
      target = ms.front();
      for (int k = 0; k < 3; ++k)
        if (on[v[k]]) {
          target = on[v[k]];
          break;
        }
    }
    ElementBlock& b = ctx.mesh.entity(2, target).block(kTriangle);
    b.tags.push_back(ctx.nextElement++);
    for (int k = 0; k < 3; ++k) b.nodes.push_back(node[v[k]]);
    ++made;
  }

  MeshEntity& df = ctx.mesh.entity(2, tag);
  df.boundary = boundary;
  if (!settings.compoundClassify) {
    // As Gmsh, the members' physical groups go to the discrete surface.
    std::set<int> phys;
    for (int m : ms) {
      MeshEntity& e = ctx.mesh.entity(2, m);
      phys.insert(e.physicals.begin(), e.physicals.end());
      e.physicals.clear();
    }
    ctx.mesh.entity(2, tag).physicals.assign(phys.begin(), phys.end());
  }
  return made;
}

}  // namespace

bool isCompoundMember(const geo::Kernel& k, const geo::MeshAttributes& attrs, int tag) {
  for (const geo::Compound& c : attrs.compounds())
    if (c.dim == 2 && members(k, c).size() > 0 &&
        std::find_if(c.tags.begin(), c.tags.end(), [tag](int t) { return std::abs(t) == tag; }) !=
            c.tags.end())
      return true;
  return false;
}

size_t meshCompoundSurfaces(SurfaceMeshContext& ctx) {
  std::vector<std::vector<int>> todo;
  for (const geo::Compound& c : ctx.attrs.compounds())
    if (c.dim == 2) {
      std::vector<int> ms = members(ctx.kernel, c);
      if (!ms.empty()) todo.push_back(std::move(ms));
    }
  const size_t count = ctx.kernel.entityTags(2).size();
  for (size_t i = 0; i < todo.size(); ++i) meshCompound(ctx, todo[i], count, count);
  if (!todo.empty() && ctx.settings.compoundClassify) {
    // The members' first meshes are gone: as Gmsh, tags are dense again.
    renumberNodes(ctx.mesh);
    renumberElements(ctx.mesh);
    ctx.nextNode = ctx.mesh.maxNodeTag() + 1;
    ctx.nextElement = ctx.mesh.maxElementTag() + 1;
  }
  return todo.size();
}

}  // namespace geovm::mesh
