// The homology driver (see homology.h): requests grouped by domain as Gmsh groups them,
// its log lines, and the chains stored as physical groups.
#include "mesh/homology/homology.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <map>
#include <string>

#include "common/stopwatch.h"
#include "mesh/element_types.h"
#include "mesh/homology/cell_complex.h"
#include "mesh/homology/reduction.h"

namespace geovm::mesh::homology {
namespace {

using Tags = std::vector<int>;
using Chain = std::vector<std::pair<int, long long>>;

// "{1,2}" or "{1},{70,71}" (Gmsh's _getDomainString; an empty domain is "{0}").
std::string domainString(const Tags& domain, const Tags& subdomain) {
  std::string s =
      "{" + (domain.empty() ? std::string("0") : fmt::format("{}", fmt::join(domain, ","))) + "}";
  if (!subdomain.empty()) s += fmt::format(",{{{}}}", fmt::join(subdomain, ","));
  return s;
}

std::string countsLine(const CellComplex& cx, const int* n = nullptr) {
  auto c = [&](int d) { return n ? n[d] : cx.count(d); };
  return fmt::format("{} volumes, {} faces, {} edges, and {} vertices", c(3), c(2), c(1), c(0));
}

// The highest dimension of the model's entities (GModel::getDim).
int modelDimension(const Mesh& mesh) {
  int d = 0;
  for (const MeshEntity& e : mesh.entities()) d = std::max(d, e.dim);
  return d;
}

// The MSH type of a chain element: its dimension and vertex count.
int chainElementType(int dim, int n) {
  static constexpr std::array<int, 9> k3 = {0, 0, 0, 0, 4, 7, 6, 0, 5};
  if (dim == 0) return 15;
  if (dim == 1) return 1;
  if (dim == 2) return n == 4 ? 3 : 2;
  return n < 9 ? k3[n] : 0;
}

// One cell complex and what was computed on it (Gmsh's Homology object).
class Domain {
 public:
  Domain(Mesh& mesh, Log& log, const Tags& domain, const Tags& subdomain)
      : mesh_(mesh),
        log_(log),
        domain_(domain),
        subdomain_(subdomain),
        name_(domainString(domain, subdomain)) {}

  void betti() {
    if (!bettiKnown_) {
      reduce(false, "Reducing cell complex...", "Done reducing cell complex ({}, {:g} %)");
      log_.info("Computing betti numbers...");
      const Stopwatch clock;
      setBetti(false);
      log_.infof("Betti numbers computed ({})", clock.note());
    }
    log_.infof("Domain {} Betti numbers:", name_);
    for (int d = 0; d < 4; ++d) log_.infof("b{} = {}", d, betti_[d]);
  }

  bool computed(const Tags& dims, bool co) const {
    for (int d : dims)
      if (!(co ? cocomputed_ : computed_)[d]) return false;
    return true;
  }

  // findHomologyBasis / findCohomologyBasis.
  void bases(const Tags& dims, bool co) {
    const Stopwatch total;
    const char* kind = co ? "cohomology" : "homology";
    log_.info("");
    log_.infof("To compute domain ({}) {} spaces", name_, kind);
    reduce(
        co, "Reducing cell complex...",
        co ? "Done reducing cell complex ({}, {:g} %)" : "Done reducing cell complex ({}, {:g}%)");
    log_.info(co ? "Computing cohomology space bases ..." : "Computing homology space bases...");
    const Stopwatch clock;
    setBetti(co);
    log_.infof("Done computing {} space bases ({})", kind, clock.note());
    auto& chains = co ? cochains_ : chains_;
    const char* h = co ? "H^" : "H_";
    for (int d = 0; d < 4; ++d) chains[d].clear();
    for (const Generator& g : bases_.generators) {
      const int i = int(chains[g.dim].size()) + 1;
      if (g.chain.empty()) continue;
      chains[g.dim].push_back({fmt::format("{}{}{}{}", h, g.dim, name_, i), g.chain});
      if (g.torsion != 1)
        log_.warningf("{}{} {} has torsion coefficient {}!", h, g.dim, i, g.torsion);
    }
    log_.infof("Ranks of domain ({}) {} spaces:", name_, kind);
    for (int d = 0; d < 4; ++d) log_.infof("{}{} = {}", h, d, betti_[d]);
    log_.infof("Done computing ({}) {} spaces ({})", name_, kind, total.note());
    for (int d : dims) (co ? cocomputed_ : computed_)[d] = true;
  }

  // Homology::addChainsToModel / addCochainsToModel for dimension d.
  void store(int d, bool co) {
    std::vector<int> tags;
    for (const auto& [name, chain] : (co ? cochains_ : chains_)[d])
      tags.push_back(addToMesh(d, name, chain));
    if (!tags.empty())
      log_.infof("Span {}{}({}) = {{{}}}", co ? "H^" : "H_", d, name_, fmt::join(tags, ","));
  }

 private:
  struct NamedChain {
    std::string name;
    Chain chain;
  };

  // The elements of the entities in these physical groups (every dimension).
  std::vector<ComplexElement> elementsOf(const Tags& groups, bool* any) const {
    std::vector<ComplexElement> out;
    for (int g : groups)
      for (const MeshEntity& e : mesh_.entities())
        for (int p : e.physicals)
          if (std::abs(p) == g) {
            *any = true;
            appendElements(e, out);
            break;
          }
    return out;
  }

  static void appendElements(const MeshEntity& e, std::vector<ComplexElement>& out) {
    for (const ElementBlock& b : e.blocks) {
      const int n = b.nodesPerElement();
      for (std::size_t i = 0; i < b.size(); ++i) out.push_back({b.type, b.nodes.data() + i * n});
    }
  }

  void create() {
    log_.info("Creating cell complex...");
    const Stopwatch clock;
    std::vector<ComplexElement> dom, sub;
    bool anyDomain = false, anySub = false;
    if (domain_.empty()) {  // the whole model; Gmsh ignores the subdomain then
      const int top = modelDimension(mesh_);
      for (const MeshEntity& e : mesh_.entities())
        if (e.dim == top) anyDomain = true, appendElements(e, dom);
    } else {
      dom = elementsOf(domain_, &anyDomain);
      sub = elementsOf(subdomain_, &anySub);
    }
    if (!anyDomain) log_.error("Domain is empty");
    if (!anySub) log_.info("Subdomain is empty");
    cx_ = buildCellComplex(mesh_, dom, sub);
    if (cx_.count(0) == 0) log_.error("Cell Complex is empty: check the domain and the mesh");
    log_.infof("Done creating cell complex ({})", clock.note());
    log_.info(countsLine(cx_));
    created_ = true;
  }

  void reduce(bool co, const char* start, const char* done) {
    if (!created_) {
      create();
    } else if (reduced_) {
      log_.info("Restored Cell Complex:");
      log_.info(countsLine(cx_));
    }
    log_.info(start);
    const Stopwatch clock;
    bases_ = computeBases(cx_, co);
    reduced_ = true;
    int left = 0;
    for (int n : bases_.remaining) left += n;
    const double pct = cx_.size() ? (1.0 - double(left) / cx_.size()) * 100.0 : 0.0;
    log_.info(fmt::format(fmt::runtime(done), clock.note(), pct));
    log_.info(countsLine(cx_, bases_.remaining));
  }

  void setBetti(bool) {
    betti_ = {0, 0, 0, 0};
    for (const Generator& g : bases_.generators)
      if (!g.chain.empty()) betti_[g.dim]++;
    bettiKnown_ = true;
  }

  // Chain::addToModel: a new entity with one element per cell (reversed for a negative
  // coefficient, repeated |coefficient| times) in a new physical group.
  int addToMesh(int d, std::string name, const Chain& chain) {
    if (name.size() > 128) name.resize(128);
    int maxEntity = 0, maxPhysical = 0;
    for (const MeshEntity& e : mesh_.entities()) {
      maxEntity = std::max(maxEntity, e.tag);
      for (int p : e.physicals) maxPhysical = std::max(maxPhysical, std::abs(p));
    }
    MeshEntity& e = mesh_.entity(d, maxEntity + 1);
    const int phys = maxPhysical + 1;
    e.discrete = true;
    e.physicals = {phys};
    Tag next = mesh_.maxElementTag() + 1;
    const NodeIndex nodes(mesh_);
    for (const auto& [c, coef] : chain) {
      const int n = cx_.numVerts(c);
      const int type = chainElementType(d, n);
      ElementBlock& b = e.block(type);
      long long k = d == 3 ? coef * cx_.orient3[c] : coef;
      std::vector<Tag> v(cx_.vertsOf(c), cx_.vertsOf(c) + n);
      if (d > 0 && k < 0) {
        const std::span<const int> perm = reversePermutation(type);
        std::vector<Tag> r(v.size());
        for (std::size_t i = 0; i < v.size(); ++i) r[i] = v[perm[i]];
        v = r;
      }
      for (long long i = 0; i < std::llabs(k); ++i) {
        b.tags.push_back(next++);
        b.nodes.insert(b.nodes.end(), v.begin(), v.end());
      }
      for (Tag t : v)
        if (nodes.has(t)) e.box.add(nodes.xyz(t));
    }
    mesh_.physicalNames()[{d, phys}] = name;
    return phys;
  }

  Mesh& mesh_;
  Log& log_;
  Tags domain_, subdomain_;
  std::string name_;
  CellComplex cx_;
  Bases bases_;
  bool created_ = false, reduced_ = false, bettiKnown_ = false;
  std::array<int, 4> betti_{-1, -1, -1, -1};
  std::array<bool, 4> computed_{}, cocomputed_{};
  std::array<std::vector<NamedChain>, 4> chains_, cochains_;
};

// "H_0, H_1, H_2, H_3" of a request's valid dimensions.
std::string dimsString(const std::string& type, const Tags& dims) {
  std::string s;
  for (int d : dims)
    s += fmt::format("{}H{}{}", s.empty() ? "" : ", ", type == "Homology" ? "_" : "^", d);
  return s;
}

}  // namespace

void computeHomology(Mesh& mesh, const std::vector<geo::HomologyRequest>& requests, Log& log) {
  if (requests.empty()) return;
  log.info("Homology and cohomology computation...");
  const Stopwatch clock;
  // Gmsh keeps the requests in a multimap keyed by (domain, subdomain).
  std::map<std::pair<Tags, Tags>, std::vector<const geo::HomologyRequest*>> groups;
  for (const geo::HomologyRequest& r : requests) groups[{r.domain, r.subdomain}].push_back(&r);
  log.infof("Number of cell complexes to construct: {}", groups.size());
  for (const auto& [key, list] : groups) {
    Domain dom(mesh, log, key.first, key.second);
    for (const geo::HomologyRequest* r : list) {
      const int modelDim = modelDimension(mesh);
      Tags dims;
      for (int d : r->dims.empty() ? Tags{0, 1, 2, 3} : r->dims)
        if (d >= 0 && d <= modelDim) dims.push_back(d);
      if (dims.empty()) {
        log.error("Invalid homology computation dimensions given");
      } else if (r->type == "Betti") {
        dom.betti();
      } else {
        const bool co = r->type == "Cohomology";
        if (dom.computed(dims, co)) continue;
        dom.bases(dims, co);
        log.infof("{} space basis {} to save: {}", co ? "Cohomology" : "Homology",
                  co ? "cochains" : "chains", dimsString(r->type, dims));
        for (int d : dims) dom.store(d, co);
      }
    }
  }
  log.info("");
  log.infof("Done homology and cohomology computation ({})", clock.note());
}

}  // namespace geovm::mesh::homology
