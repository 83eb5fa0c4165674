// The meshing-attribute commands of manual §2.3 that record data on the model
// (Transfinite Curve/Surface/Volume, Recombine, MeshAlgorithm, MeshSizeFromBoundary,
// Smoother, Periodic, Point/Curve/Surface In Surface/Volume, Compound, ReverseMesh,
// ReorientMesh Volume, MeshSize / Characteristic Length, SetMaxTag), and `Mesh N;` /
// `Save "file";`.
#include <fmt/format.h>

#include <cmath>

#include "common/paths.h"
#include "stdlib/model_binding.h"
#include "stdlib/print.h"

namespace geovm::stdlib {

using vm::Value;
using Args = std::span<Value>;

namespace {

// The tags of `Cmd{tags}` ({:} gives every entity of `dim`: the attribute kernel's, or
// with `bothKernels` those of both kernels, for commands taking built-in volumes or
// surfaces on OpenCASCADE entities).
std::vector<int> argTags(Session& s, const CommandArgs& c, int dim, const char* what,
                         bool bothKernels = false) {
  if (c.args.all) return bothKernels ? allTags(s, dim) : attributeKernel(s).entityTags(dim);
  return c.args.ints(what);
}

// One number on the right-hand side (`= value`), or `def` without one.
double rhsNumber(const CommandArgs& c, double def, const char* what) {
  if (!c.rhs.present) return def;
  std::vector<double> v = c.rhs.nums(what);
  if (v.size() != 1)
    throw ScriptError(fmt::format("{}: expected one value after '=', got {}", what, v.size()));
  return v[0];
}

void warnMissing(Session& s, const std::vector<int>& missing, const char* word) {
  for (int t : missing) s.log.warningf("Unknown {} {}", word, t);
}

Value TransfiniteCurve(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  const char* what = "Transfinite Curve";
  int n = toInt(rhsNumber(c, 0, what), what);
  if (!c.rhs.present) throw ScriptError("Transfinite Curve needs '= number of nodes'");
  int dist = 1;
  double coef = 1.;
  for (const ClausePart& k : c.clauses) {
    if (k.name == "Using Progression" || k.name == "Using Power")
      dist = 1;
    else if (k.name == "Using Bump")
      dist = 2;
    else if (k.name == "Using Beta")
      dist = 3;
    else
      throw ScriptError(fmt::format("Transfinite Curve: unknown clause '{}'", k.name));
    std::vector<double> v = k.args.nums(what);
    if (v.size() != 1)
      throw ScriptError(fmt::format("Transfinite Curve: {} needs one number", k.name));
    coef = v[0];
  }
  warnMissing(
      s,
      s.tables.mesh.setTransfiniteCurve(attributeKernel(s), argTags(s, c, 1, what), n, dist, coef),
      "curve");
  return {};
}

Value TransfiniteSurface(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  const char* what = "Transfinite Surface";
  std::string arrangement = "Left";
  for (const ClausePart& k : c.clauses) {
    if (k.name == "Left" || k.name == "Right" || k.name == "Alternate" ||
        k.name == "AlternateRight" || k.name == "AlternateLeft")
      arrangement = std::string(k.name);
    else
      throw ScriptError(fmt::format("Transfinite Surface: unknown clause '{}'", k.name));
  }
  std::vector<int> corners = c.rhs.present ? c.rhs.ints(what) : std::vector<int>{};
  if (!corners.empty() && corners.size() != 3 && corners.size() != 4)
    throw ScriptError(
        fmt::format("Transfinite Surface needs 3 or 4 corners, not {}", corners.size()));
  const std::vector<int> tags = argTags(s, c, 2, what, true);
  const geo::Kernel& k = attributeKernel(s);  // synchronised once per command
  for (int t : tags) {
    if (!k.hasEntity(2, t)) {
      s.log.warningf("Unknown surface {}", t);
      continue;
    }
    s.tables.mesh.setTransfiniteSurface(k, t, arrangement, corners);
  }
  return {};
}

Value TransfiniteVolume(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  const char* what = "Transfinite Volume";
  std::vector<int> corners = c.rhs.present ? c.rhs.ints(what) : std::vector<int>{};
  if (!corners.empty() && corners.size() != 6 && corners.size() != 8)
    throw ScriptError(
        fmt::format("Transfinite Volume needs 6 or 8 corners, not {}", corners.size()));
  const std::vector<int> tags = argTags(s, c, 3, what, true);
  const geo::Kernel& k = attributeKernel(s);  // synchronised once per command
  for (int t : tags) {
    if (!k.hasEntity(3, t)) {
      s.log.warningf("Unknown volume {}", t);
      continue;
    }
    s.tables.mesh.setTransfiniteVolume(k, t, corners);
  }
  return {};
}

// Commands `Cmd Surface{tags} [= value];` setting one number per entity.
Value perEntity(vm::VM& vm, Args a, int dim, const char* what) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  std::string_view p = c.phrase;
  const std::vector<int> tags = argTags(s, c, dim, what, dim >= 2);
  const geo::Kernel& k = attributeKernel(s);  // synchronised once per command
  for (int t : tags) {
    if (!k.hasEntity(dim, std::abs(t))) {
      s.log.warningf("Unknown {} {}", dim == 1 ? "curve" : dim == 2 ? "surface" : "volume", t);
      continue;
    }
    if (p.starts_with("Recombine"))
      s.tables.mesh.setRecombine(k, dim, t, true, rhsNumber(c, 45., what));
    else if (p == "MeshAlgorithm Surface")
      s.tables.mesh.setMeshAlgorithm(k, t, int(rhsNumber(c, 0, what)));
    else if (p == "MeshSizeFromBoundary Surface")
      s.tables.mesh.setMeshSizeFromBoundary(k, t, int(rhsNumber(c, 0, what)));
    else if (p == "Smoother Surface")
      s.tables.mesh.setSmoothing(k, t, int(rhsNumber(c, 0, what)));
    else if (p.starts_with("ReverseMesh"))
      s.tables.mesh.setReverseMesh(k, dim, std::abs(t), true);
  }
  return {};
}

Value RecombineSurface(vm::VM& vm, Args a) { return perEntity(vm, a, 2, "Recombine Surface"); }
Value RecombineVolume(vm::VM& vm, Args a) { return perEntity(vm, a, 3, "Recombine Volume"); }
Value MeshAlgorithmSurface(vm::VM& vm, Args a) {
  return perEntity(vm, a, 2, "MeshAlgorithm Surface");
}
Value MeshSizeFromBoundary(vm::VM& vm, Args a) {
  return perEntity(vm, a, 2, "MeshSizeFromBoundary Surface");
}
Value SmootherSurface(vm::VM& vm, Args a) { return perEntity(vm, a, 2, "Smoother Surface"); }
Value ReverseMeshCurve(vm::VM& vm, Args a) { return perEntity(vm, a, 1, "ReverseMesh Curve"); }
Value ReverseMeshSurface(vm::VM& vm, Args a) { return perEntity(vm, a, 2, "ReverseMesh Surface"); }

// ReorientMesh Volume{tags}: Gmsh orients the surfaces bounding each volume outward by
// casting rays through their CAD triangulations, which only OpenCASCADE surfaces have
// before meshing: for a built-in volume it warns, naming the volume's first surface,
// and does nothing (gmsh 4.8.4). The OpenCASCADE case needs each face's orientation in
// the solid against its own, which geometry/occ does not expose yet.
Value ReorientMeshVolume(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  for (int t : argTags(s, c, 3, "ReorientMesh Volume")) {
    if (s.occ.hasEntity(3, t))
      throw ScriptError("ReorientMesh Volume on OpenCASCADE volumes is not implemented yet");
    if (!s.model.exists(3, t)) continue;  // Gmsh skips unknown volumes silently
    const std::vector<std::vector<int>> shells = s.model.volumeShells(t);
    if (shells.empty() || shells[0].empty()) continue;
    s.log.warningf(
        "No valid STL triangulation found for surface {} - skipping outward orientation "
        "constraint for volume {}",
        std::abs(shells[0][0]), t);
  }
  return {};
}

Value MeshSize(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  double lc = rhsNumber(c, 0, "MeshSize");
  if (!c.rhs.present) throw ScriptError("MeshSize needs '= size'");
  // Points the built-in kernel does not have may be OpenCASCADE points.
  warnMissing(s, s.occ.setMeshSize(s.model.setMeshSize(argTags(s, c, 0, "MeshSize"), lc), lc),
              "point");
  return {};
}

// The 4x4 row-major matrix of a Periodic clause (Affine, Translate or Rotate), empty if none.
std::vector<double> periodicAffine(const CommandArgs& c, const char* what) {
  if (const ClausePart* k = c.clause("Affine")) {
    std::vector<double> v = k->args.nums(what);
    if (v.size() != 16 && v.size() != 12) throw ScriptError("Periodic ... Affine needs 16 numbers");
    if (v.size() == 12) v.insert(v.end(), {0, 0, 0, 1});
    return v;
  }
  if (const ClausePart* k = c.clause("Translate")) {
    std::vector<double> t = k->args.nums(what);
    if (t.size() != 3) throw ScriptError("Periodic ... Translate needs {dx, dy, dz}");
    return {1, 0, 0, t[0], 0, 1, 0, t[1], 0, 0, 1, t[2], 0, 0, 0, 1};
  }
  if (const ClausePart* k = c.clause("Rotate")) {
    std::vector<std::vector<double>> items;
    if (k->args.flat)
      throw ScriptError("Periodic ... Rotate needs {ax, ay, az}, {px, py, pz}, angle");
    for (const auto& v : k->args.values)
      items.push_back(vm::flattenNumbers(std::span<const Value>(&v, 1), what));
    if (items.size() != 3 || items[0].size() != 3 || items[1].size() != 3 || items[2].size() != 1)
      throw ScriptError("Periodic ... Rotate needs {ax, ay, az}, {px, py, pz}, angle");
    geo::Vec3 axis(items[0][0], items[0][1], items[0][2]), p(items[1][0], items[1][1], items[1][2]);
    geo::AffineMap r = geo::Affine::rotation(axis, items[2][0]);
    // x -> R (x - p) + p
    std::vector<double> m(16, 0.);
    for (int i = 0; i < 3; ++i) {
      double rp = 0;
      for (int j = 0; j < 3; ++j) {
        m[4 * i + j] = r[4 * i + j];
        rp += r[4 * i + j] * p[j];
      }
      m[4 * i + 3] = r[4 * i + 3] + p[i] - rp;
    }
    m[15] = 1;
    return m;
  }
  return {};
}

Value periodic(vm::VM& vm, Args a, int dim, const char* what) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  if (!c.rhs.present) throw ScriptError(fmt::format("{} needs '= {{master tags}}'", what));
  if (dim == 2 && !s.occ.empty())
    s.log.warning(vm.currentLoc(),
                  "Periodic Surface on OpenCASCADE faces is not applied yet: the faces are "
                  "meshed independently");
  if (c.tags.present) {
    // Periodic Surface s {curves} = m {master curves}: the surfaces and their curves.
    if (const ClausePart* b = c.clause("Boundary"))
      s.tables.mesh.addPeriodic(attributeKernel(s), dim - 1, c.args.ints(what), b->args.ints(what),
                                {});
    s.tables.mesh.addPeriodic(attributeKernel(s), dim, {entityTag(c, what)}, c.rhs.ints(what), {});
    return {};
  }
  s.tables.mesh.addPeriodic(attributeKernel(s), dim, c.args.ints(what), c.rhs.ints(what),
                            periodicAffine(c, what));
  return {};
}

Value PeriodicCurve(vm::VM& vm, Args a) { return periodic(vm, a, 1, "Periodic Curve"); }
Value PeriodicSurface(vm::VM& vm, Args a) { return periodic(vm, a, 2, "Periodic Surface"); }

Value embed(vm::VM& vm, Args a, int dim, int hostDim, const char* what) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  std::vector<int> host = c.rhs.ints(what);
  if (host.size() != 1)
    throw ScriptError(fmt::format("{} needs one {}", what, hostDim == 2 ? "surface" : "volume"));
  s.tables.mesh.embed(attributeKernel(s), dim, c.args.ints(what), hostDim, host[0]);
  return {};
}

Value PointInSurface(vm::VM& vm, Args a) { return embed(vm, a, 0, 2, "Point In Surface"); }
Value CurveInSurface(vm::VM& vm, Args a) { return embed(vm, a, 1, 2, "Curve In Surface"); }
Value PointInVolume(vm::VM& vm, Args a) { return embed(vm, a, 0, 3, "Point In Volume"); }
Value CurveInVolume(vm::VM& vm, Args a) { return embed(vm, a, 1, 3, "Curve In Volume"); }
Value SurfaceInVolume(vm::VM& vm, Args a) { return embed(vm, a, 2, 3, "Surface In Volume"); }

// Delete Embedded {Surface{..}; Volume{..};}: the listed hosts keep nothing embedded (as
// Gmsh's removeEmbedded; other dimensions are ignored, an unknown host is an error).
Value DeleteEmbedded(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  std::vector<geo::DimTag> hosts;
  const geo::Kernel& k = attributeKernel(s);
  for (const ItemBlock& b : c.blocks)
    for (const geo::DimTag& e : selection(s, b, "Delete Embedded")) {
      if (e.dim != 2 && e.dim != 3) continue;
      if (!k.hasEntity(e.dim, std::abs(e.tag)))
        throw ScriptError(
            fmt::format("Unknown model {} with tag {}", e.dim == 2 ? "surface" : "volume", e.tag));
      hosts.push_back(e);
    }
  if (!hosts.empty()) s.tables.mesh.removeEmbedded(hosts);
  return {};
}

Value compound(vm::VM& vm, Args a, int dim) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  s.tables.mesh.addCompound(dim, argTags(s, c, dim, "Compound"));
  return {};
}

Value CompoundCurve(vm::VM& vm, Args a) { return compound(vm, a, 1); }
Value CompoundSurface(vm::VM& vm, Args a) { return compound(vm, a, 2); }

Value setMaxTag(vm::VM& vm, Args a, int dim) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  s.model.setMaxTag(dim, entityTag(c, "SetMaxTag"));
  return {};
}
Value SetMaxTagPoint(vm::VM& vm, Args a) { return setMaxTag(vm, a, 0); }
Value SetMaxTagCurve(vm::VM& vm, Args a) { return setMaxTag(vm, a, 1); }
Value SetMaxTagSurface(vm::VM& vm, Args a) { return setMaxTag(vm, a, 2); }
Value SetMaxTagVolume(vm::VM& vm, Args a) { return setMaxTag(vm, a, 3); }

// `Mesh N;`: meshes the model up to dimension N now.
Value MeshCmd(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  std::vector<double> d = c.operands.nums("Mesh");
  if (d.size() != 1) throw ScriptError("Mesh needs a dimension");
  int dim = int(d[0]);
  if (dim < 0 || dim > 3)
    throw ScriptError(fmt::format("Mesh {}: the dimension must be 0 to 3", dim));
  s.meshTo(dim);
  return {};
}

// `Save "file";` (relative to the script's folder).
Value Save(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  if (c.operands.size() != 1 || !c.operands.item(0).isStr())
    throw ScriptError("Save needs a file name");
  s.save(vm.scriptPath(c.operands.item(0).str(), "Save"));
  return {};
}

// `Print "file";`: as Gmsh, writes the file in the format of its extension: a picture
// (stdlib/print.h) or a mesh file.
Value Print(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  if (c.operands.size() != 1 || !c.operands.item(0).isStr())
    throw ScriptError("Print needs a file name");
  const std::string path = c.operands.item(0).str();
  if (isPicturePath(path) || isUnsupportedPicturePath(path) ||
      mesh::formatFromExtension(path) == mesh::Format::Unknown) {
    checkPicturePath(path);
    printPicture(s, vm.scriptPath(path, "Print"));
    return {};
  }
  mesh::WriteSettings w = writeSettings(s);
  w.format = 10;  // from the extension, whatever Mesh.Format says
  s.save(vm.scriptPath(path, "Print"), w);
  return {};
}

// Homology / Cohomology / Betti [(dims)] [{{domain}, {subdomain}}]: recorded on the
// model; computed after meshing (mesh/homology). `Homology {1, 2};` names the domain
// alone (split false).
Value HomologyCmd(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  std::string what(c.phrase);
  geo::HomologyRequest r;
  r.type = what;
  if (c.tags.present) r.dims = c.tags.ints(what.c_str());
  if (c.args.present) {
    if (c.args.size() > 2)
      throw ScriptError(fmt::format("{}: expected {{domain}}, {{subdomain}}", what));
    if (c.args.size() >= 1) r.domain = Part{c.args.values.subspan(0, 1)}.ints(what.c_str());
    if (c.args.size() == 2) r.subdomain = Part{c.args.values.subspan(1, 1)}.ints(what.c_str());
  } else if (c.operands.present) {
    r.domain = c.operands.ints(what.c_str());
    r.split = false;
  }
  s.tables.mesh.addHomologyRequest(std::move(r));
  return {};
}

// clang-format off
const vm::NativeReg kMeshAttributeNatives[] = {
    {"mesh.Print", 1, -1, Print},
    {"mesh.Homology", 1, -1, HomologyCmd},
    {"mesh.Cohomology", 1, -1, HomologyCmd},
    {"mesh.Betti", 1, -1, HomologyCmd},
    {"geo.Transfinite Curve", 1, -1, TransfiniteCurve},
    {"geo.Transfinite Surface", 1, -1, TransfiniteSurface},
    {"geo.Transfinite Volume", 1, -1, TransfiniteVolume},
    {"geo.Recombine Surface", 1, -1, RecombineSurface},
    {"geo.Recombine Volume", 1, -1, RecombineVolume},
    {"geo.MeshAlgorithm Surface", 1, -1, MeshAlgorithmSurface},
    {"geo.MeshSizeFromBoundary Surface", 1, -1, MeshSizeFromBoundary},
    {"geo.Smoother Surface", 1, -1, SmootherSurface},
    {"geo.ReverseMesh Curve", 1, -1, ReverseMeshCurve},
    {"geo.ReverseMesh Surface", 1, -1, ReverseMeshSurface},
    {"geo.ReorientMesh Volume", 1, -1, ReorientMeshVolume},
    {"geo.MeshSize", 1, -1, MeshSize},
    {"geo.Periodic Curve", 1, -1, PeriodicCurve},
    {"geo.Periodic Surface", 1, -1, PeriodicSurface},
    {"geo.Point In Surface", 1, -1, PointInSurface},
    {"geo.Curve In Surface", 1, -1, CurveInSurface},
    {"geo.Point In Volume", 1, -1, PointInVolume},
    {"geo.Curve In Volume", 1, -1, CurveInVolume},
    {"geo.Surface In Volume", 1, -1, SurfaceInVolume},
    {"geo.Delete Embedded", 1, -1, DeleteEmbedded},
    {"geo.Compound Curve", 1, -1, CompoundCurve},
    {"geo.Compound Surface", 1, -1, CompoundSurface},
    {"geo.SetMaxTag Point", 1, -1, SetMaxTagPoint},
    {"geo.SetMaxTag Curve", 1, -1, SetMaxTagCurve},
    {"geo.SetMaxTag Surface", 1, -1, SetMaxTagSurface},
    {"geo.SetMaxTag Volume", 1, -1, SetMaxTagVolume},
    {"mesh.Mesh", 1, -1, MeshCmd},
    {"mesh.Save", 1, -1, Save},
};
// clang-format on

}  // namespace

std::span<const vm::NativeReg> meshAttributeNatives() { return kMeshAttributeNatives; }

}  // namespace geovm::stdlib
