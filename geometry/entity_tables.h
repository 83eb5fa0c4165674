// What scripts attach to the entities of any kernel, kept beside the kernels in tables
// keyed by (dim, tag): the mesh attributes (transfinite, recombine, algorithm,
// smoothing, reverse, periodic links, compounds, embeddings, homology requests), the
// physical groups with the entity names, and visibility. The session owns one
// EntityTables; the built-in kernel (geometry/model.h) keeps it in step when it copies,
// deletes or merges entities, and the mesh module reads it for both kernels' entities.
//
// API for the stdlib natives (each setter checks the entities in the kernel given, so
// the same call serves the built-in and the OpenCASCADE kernel's entities):
//   Transfinite Curve{..} = n Using Progression|Bump|Beta c   mesh.setTransfiniteCurve(k, ..)
//   Transfinite Surface{s} = {corners} Left|Right|...          mesh.setTransfiniteSurface(k, ..)
//   Transfinite Volume{v} = {corners}                          mesh.setTransfiniteVolume(k, ..)
//   Recombine Surface|Volume{..} [= angle]                     mesh.setRecombine(k, dim, ..)
//   MeshAlgorithm / MeshSizeFromBoundary / Smoother Surface    mesh.setMeshAlgorithm(k, ..), ...
//   ReverseMesh Curve|Surface{..}                              mesh.setReverseMesh(k, dim, ..)
//   Periodic Curve|Surface{..} = {..} ...                      mesh.addPeriodic(k, ..)
//   Compound Curve|Surface{..}                                 mesh.addCompound(dim, tags)
//   X{..} In Surface|Volume{h}; Delete Embedded{..}            mesh.embed(k, ..), removeEmbedded
//   Homology / Cohomology / Betti                              mesh.addHomologyRequest(r)
//   Physical X(t|"name") =/+=/-= {..}; Delete Physicals        physicals.tagForName, set, ...
//   Hide / Show {..} or all                                    visibility.set, setAll
// Readers take a (dim, tag) and give the defaults for an entity nothing was set on.
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "geometry/kernel.h"
#include "geometry/types.h"

namespace geovm::geo {

struct TransfiniteCurve {
  int numPoints = 0;
  int distribution = 1;  // 1 Progression, 2 Bump, 3 Beta; negative when set on the reversed curve
  double coef = 1.;
};

struct TransfiniteSurface {
  std::string arrangement = "Left";  // Left, Right, Alternate(d), AlternateLeft, ...
  std::vector<int> corners;          // point tags, empty for automatic
};

// The mesh attributes of one curve, surface or volume (defaults: nothing set).
struct CurveAttributes {
  std::optional<TransfiniteCurve> transfinite;
  bool reverseMesh = false;
};
struct SurfaceAttributes {
  std::optional<TransfiniteSurface> transfinite;
  bool recombine = false;
  double recombineAngle = 45.;
  int meshAlgorithm = 0;
  int meshSizeFromBoundary = -1;
  int smoothing = -1;  // Smoother Surface{} = n
  bool reverseMesh = false;
};
struct VolumeAttributes {
  std::optional<std::vector<int>> transfinite;  // corner point tags (empty = automatic)
  bool recombine = false;
  int meshAlgorithm = 0;
};

// `Periodic Curve/Surface {slaves} = {masters} Affine|Translate|Rotate ...`.
struct PeriodicLink {
  int dim = 1;
  int slave = 0;
  int master = 0;              // signed: the sign gives the relative orientation
  std::vector<double> affine;  // 16 numbers, row-major 4x4, empty if none given
};

// `Compound Curve/Surface{...}`: entities meshed as one.
struct Compound {
  int dim = 1;
  std::vector<int> tags;
};

// `Homology|Cohomology|Betti [(dims)] {{domain}, {subdomain}};`: a request recorded
// beside the model. Gmsh computes it after meshing, so it has no effect on the entities.
struct HomologyRequest {
  std::string type;  // "Homology", "Cohomology" or "Betti"
  std::vector<int> dims;
  // The physical groups of the domain and of the subdomain. The `{{..}, {..}}` form
  // reaches the natives as one flattened list: then all its tags are in `domain` and
  // `split` is false.
  std::vector<int> domain, subdomain;
  bool split = true;
};

struct PhysicalGroup {
  int dim = 0;
  int tag = 0;
  std::string name;
  std::vector<int> entities;  // tags as given (signed)
};

enum class PhysicalOp { Set, Add, Remove };

// The mesh attributes of every entity, by (dim, |tag|), and the model-wide lists.
class MeshAttributes {
 public:
  // ---- reading (the defaults for an entity nothing was set on) ------------------
  const CurveAttributes& curve(int tag) const;
  const SurfaceAttributes& surface(int tag) const;
  const VolumeAttributes& volume(int tag) const;
  const std::vector<PeriodicLink>& periodic() const { return periodic_; }
  const std::vector<Compound>& compounds() const { return compounds_; }
  const std::vector<HomologyRequest>& homologyRequests() const { return homology_; }
  // Host (dim, tag) -> the entities embedded in it, in the order given.
  const std::map<std::pair<int, int>, std::vector<DimTag>>& embedded() const { return embedded_; }
  // The entities embedded in host (dim, tag) (empty if none).
  const std::vector<DimTag>& embeddedIn(int dim, int tag) const;

  // ---- the commands (k: the kernel the entities belong to) ----------------------
  // List setters return the tags they did not find (stdlib warns about them).
  // distribution: 1 Progression, 2 Bump, 3 Beta; stored negated for a negative tag.
  std::vector<int> setTransfiniteCurve(const Kernel& k, const std::vector<int>& curves,
                                       int numPoints, int distribution, double coef);
  void setTransfiniteSurface(const Kernel& k, int tag, const std::string& arrangement,
                             const std::vector<int>& corners);
  void setTransfiniteVolume(const Kernel& k, int tag, const std::vector<int>& corners);
  void setRecombine(const Kernel& k, int dim, int tag, bool on, double angle = 45.);
  void setMeshAlgorithm(const Kernel& k, int tag, int algo);
  void setMeshSizeFromBoundary(const Kernel& k, int tag, int value);
  void setSmoothing(const Kernel& k, int tag, int n);
  void setReverseMesh(const Kernel& k, int dim, int tag, bool on);
  void addPeriodic(const Kernel& k, int dim, const std::vector<int>& slaves,
                   const std::vector<int>& masters, const std::vector<double>& affine);
  void addCompound(int dim, const std::vector<int>& tags) { compounds_.push_back({dim, tags}); }
  void addHomologyRequest(HomologyRequest r) { homology_.push_back(std::move(r)); }
  // `Point|Curve|Surface{...} In Surface|Volume{host}`.
  void embed(const Kernel& k, int dim, const std::vector<int>& tags, int hostDim, int host);
  // `Delete Embedded {...}` (all when `hosts` is empty).
  void removeEmbedded(const std::vector<DimTag>& hosts);

  // ---- keeping in step with a kernel's entities ---------------------------------
  // The entity (dim, tag) is gone, or is a new one: its own attributes are dropped.
  void erase(int dim, int tag);
  // The entity moved from tag `from` to tag `to` (attributes follow it).
  void move(int dim, int from, int to);
  // Every reference to an entity of dimension `dim` the lists hold (transfinite
  // corners, embedded entities), as an int& for f to rewrite (Coherence).
  template <class F>
  void forEachReference(int dim, F f);
  void clear() { *this = MeshAttributes(); }

  // The records, for a kernel copying entities (Duplicata, extrusions).
  CurveAttributes& editCurve(int tag) { return curves_[std::abs(tag)]; }
  SurfaceAttributes& editSurface(int tag) { return surfaces_[std::abs(tag)]; }
  VolumeAttributes& editVolume(int tag) { return volumes_[std::abs(tag)]; }

 private:
  std::map<int, CurveAttributes> curves_;
  std::map<int, SurfaceAttributes> surfaces_;
  std::map<int, VolumeAttributes> volumes_;
  std::vector<PeriodicLink> periodic_;
  std::vector<Compound> compounds_;
  std::vector<HomologyRequest> homology_;
  std::map<std::pair<int, int>, std::vector<DimTag>> embedded_;
};

// Physical groups by (dim, tag), with Gmsh's physical tag counter, and entity names.
class PhysicalGroups {
 public:
  // Tag of the group named `name` in `dim`, allocating one (Gmsh bumps the physical
  // counter on every named reference, existing or not).
  int tagForName(int dim, const std::string& name);
  void set(int dim, int tag, const std::vector<int>& ents, PhysicalOp op,
           const std::string& name = "");
  void remove(int dim, int tag) { groups_.erase({dim, tag}); }
  void removeAll() { groups_.clear(); }
  const std::map<std::pair<int, int>, PhysicalGroup>& all() const { return groups_; }
  // The physical tag counter (newreg, automatic physical tags).
  int maxTag() const { return maxTag_; }
  // Each group's entities of dimension `dim`, as an int& for f to rewrite (Coherence).
  template <class F>
  void forEachReference(int dim, F f) {
    for (auto& [k, g] : groups_)
      if (k.first == dim)
        for (int& x : g.entities) f(x);
  }

  // Entity `tag` of dimension `dim` replaced by `by`, in place, in every group (Split).
  void replaceEntity(int dim, int tag, const std::vector<int>& by);

  void setEntityName(int dim, int tag, const std::string& name) { names_[{dim, tag}] = name; }
  const std::map<std::pair<int, int>, std::string>& entityNames() const { return names_; }

 private:
  std::map<std::pair<int, int>, PhysicalGroup> groups_;
  std::map<std::pair<int, int>, std::string> names_;
  int maxTag_ = 0;
};

// The hidden entities (`Hide {..}`, `Show {..}`).
class Visibility {
 public:
  void set(const std::vector<DimTag>& ents, bool visible);
  // Every entity of kernel k shown, or hidden.
  void setAll(const Kernel& k, bool visible);
  bool hidden(int dim, int tag) const { return hidden_.count({dim, std::abs(tag)}) > 0; }

 private:
  std::set<std::pair<int, int>> hidden_;
};

// Everything above, as the session owns it.
struct EntityTables {
  MeshAttributes mesh;
  PhysicalGroups physicals;
  Visibility visibility;
  void clear() { *this = EntityTables(); }
};

template <class F>
void MeshAttributes::forEachReference(int dim, F f) {
  if (dim == 0) {
    for (auto& [t, s] : surfaces_)
      if (s.transfinite)
        for (int& p : s.transfinite->corners) f(p);
    for (auto& [t, v] : volumes_)
      if (v.transfinite)
        for (int& p : *v.transfinite) f(p);
  }
  for (auto& [k, list] : embedded_)
    for (DimTag& e : list)
      if (e.dim == dim) f(e.tag);
}

}  // namespace geovm::geo
