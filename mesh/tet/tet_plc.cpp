// The piecewise linear complex of one volume for the tetrahedral mesher (see
// tet_mesher.h): the nodes, triangles and quadrangles of its bounding surfaces, the
// meshes of what is embedded in it, and the size wanted at each point.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "common/source_loc.h"
#include "mesh/tet/tet_mesher.h"

namespace geovm::mesh {
namespace {

constexpr int kLineType = 1, kTriangleType = 2, kQuadType = 3;

class PLCBuilder {
 public:
  PLCBuilder(const Mesh& mesh, VolumePLC& plc, bool shortest)
      : nodes_(mesh), plc_(plc), shortest_(shortest) {}

  // The local index of node tag t (added on first use).
  int point(Tag t, int volume) {
    auto [it, fresh] = local_.try_emplace(t, int(plc_.tags.size()));
    if (fresh) {
      if (!nodes_.has(t))
        throw ScriptError(
            fmt::format("Volume {}: node {} of its boundary mesh has no coordinates", volume, t));
      const double* x = nodes_.xyz(t);
      plc_.tags.push_back(t);
      plc_.xyz.insert(plc_.xyz.end(), x, x + 3);
      edgeLength_.push_back(-1.0);
    }
    return it->second;
  }

  // The elements of one surface: shell faces or embedded ones.
  void addSurface(const MeshEntity& e, bool shell, int volume) {
    for (const ElementBlock& b : e.blocks) {
      if (b.type == kTriangleType) {
        for (size_t i = 0; i < b.size(); ++i) {
          const int a = point(b.nodes[3 * i], volume), c = point(b.nodes[3 * i + 1], volume),
                    d = point(b.nodes[3 * i + 2], volume);
          plc_.triangles.insert(plc_.triangles.end(), {a, c, d});
          plc_.shellTriangle.push_back(shell ? 1 : 0);
          edge(a, c), edge(c, d), edge(d, a);
        }
      } else if (b.type == kQuadType) {
        if (!shell)
          throw ScriptError(
              fmt::format("Quadrangles of surface {} embedded in volume {}: not implemented yet "
                          "(only triangles)",
                          e.tag, volume));
        for (size_t i = 0; i < b.size(); ++i) {
          int q[4];
          for (int k = 0; k < 4; ++k) q[k] = point(b.nodes[4 * i + k], volume);
          plc_.quads.insert(plc_.quads.end(), q, q + 4);
          for (int k = 0; k < 4; ++k) edge(q[k], q[(k + 1) % 4]);
        }
      } else if (b.size() > 0) {
        throw ScriptError(
            fmt::format("Volume {}: elements of type {} on surface {} are not supported", volume,
                        b.type, e.tag));
      }
    }
  }

  void addCurve(const MeshEntity& e, int volume) {
    for (const ElementBlock& b : e.blocks) {
      if (b.type != kLineType) continue;
      for (size_t i = 0; i < b.size(); ++i) {
        const int a = point(b.nodes[2 * i], volume), c = point(b.nodes[2 * i + 1], volume);
        plc_.segments.insert(plc_.segments.end(), {a, c});
        edge(a, c);
      }
    }
  }

  // An embedded point: its own size `lc` (if > 0) when it has no edges.
  void addPoint(const MeshEntity& e, double lc, int volume) {
    for (Tag t : e.nodeTags) {
      const int i = point(t, volume);
      if (lc > 0 && edgeLength_[size_t(i)] < 0) edgeLength_[size_t(i)] = lc;
    }
  }

  double boundarySize(size_t i) const { return edgeLength_[i]; }

 private:
  // Gmsh's boundary sizes in 3D: the longest mesh edge at each node (the shortest with
  // Mesh.MeshSizeExtendFromBoundary = 2).
  void edge(int a, int b) {
    const double* p = &plc_.xyz[3 * size_t(a)];
    const double* q = &plc_.xyz[3 * size_t(b)];
    const double l = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                               (p[2] - q[2]) * (p[2] - q[2]));
    for (int i : {a, b}) {
      double& h = edgeLength_[size_t(i)];
      h = h < 0 ? l : shortest_ ? std::min(h, l) : std::max(h, l);
    }
  }

  NodeIndex nodes_;
  VolumePLC& plc_;
  std::unordered_map<Tag, int> local_;
  bool shortest_;
  std::vector<double> edgeLength_;  // -1 while the node has no edge
};

}  // namespace

double volumeSize(const VolumeMeshSettings& settings, int volume, const double* p,
                  double boundarySize) {
  const double f = settings.sizeFactor;
  double s = std::numeric_limits<double>::infinity();
  if (settings.extendFromBoundary && boundarySize > 0) s = boundarySize / f;
  if (settings.field) {
    const double u = settings.field(volume, p[0], p[1], p[2]);
    if (u > 0) s = std::min(s, u);
  }
  if (!std::isfinite(s)) s = settings.sizeMax < 1e22 ? settings.sizeMax : 1e22;
  return f * std::clamp(s, settings.sizeMin, settings.sizeMax);
}

VolumeBoundary volumeBoundary(const geo::Kernel& k, const geo::MeshAttributes& attrs, int volume) {
  VolumeBoundary vb;
  vb.volume = volume;
  for (const std::vector<int>& shell : k.volumeShells(volume))
    vb.surfaces.insert(vb.surfaces.end(), shell.begin(), shell.end());
  vb.embedded = k.internalEntities(3, volume);
  // A surface of the volume's own boundary named as embedded changes nothing (as Gmsh).
  const auto bounds = [&vb](const geo::DimTag& e) {
    return e.dim == 2 && std::any_of(vb.surfaces.begin(), vb.surfaces.end(),
                                     [&e](int s) { return std::abs(s) == e.tag; });
  };
  for (const geo::DimTag& e : attrs.embeddedIn(3, volume))
    if (!bounds(e) && std::find(vb.embedded.begin(), vb.embedded.end(), e) == vb.embedded.end())
      vb.embedded.push_back(e);
  vb.pointSize = [&k](int p) { return k.hasEntity(0, p) ? k.pointSize(p) : 0.; };
  return vb;
}

VolumePLC volumePLC(const Mesh& mesh, const VolumeBoundary& vb,
                    const VolumeMeshSettings& settings) {
  VolumePLC plc;
  plc.volume = vb.volume;
  PLCBuilder b(mesh, plc, settings.shortestBoundaryEdge);
  // A surface listed twice in the volume's shells has the volume on both sides: it is
  // meshed as an embedded one.
  std::unordered_map<int, int> uses;
  for (int s : vb.surfaces) ++uses[std::abs(s)];
  for (int s : vb.surfaces) {
    const int tag = std::abs(s);
    if (uses[tag] == 0) continue;
    const MeshEntity* e = mesh.find(2, tag);
    if (!e || e->numElements() == 0)
      throw ScriptError(fmt::format("Volume {}: its surface {} has no mesh", vb.volume, tag));
    b.addSurface(*e, uses[tag] == 1, vb.volume);
    uses[tag] = 0;
  }
  for (const geo::DimTag& d : vb.embedded) {
    const MeshEntity* e = mesh.find(d.dim, d.tag);
    if (!e) continue;
    if (d.dim == 2)
      b.addSurface(*e, false, vb.volume);
    else if (d.dim == 1)
      b.addCurve(*e, vb.volume);
    else if (d.dim == 0)
      b.addPoint(*e, (vb.pointSize ? vb.pointSize(d.tag) : 0.) * settings.sizeFactor, vb.volume);
  }
  plc.size.resize(plc.numPoints());
  for (size_t i = 0; i < plc.numPoints(); ++i)
    plc.size[i] = volumeSize(settings, vb.volume, &plc.xyz[3 * i], b.boundarySize(i));
  return plc;
}

}  // namespace geovm::mesh
