// Topological clean-up of a recombined surface (Mesh.RecombineOptimizeTopology; see
// recombine.h): interior nodes shared by two quadrangles only are removed by merging the
// two, and diamonds (a quadrangle whose opposite corners each belong to three
// quadrangles) are collapsed along a diagonal when that improves the worst neighbour.
#include <Eigen/Dense>
#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "mesh/high_order.h"
#include "mesh/quad/recombine.h"

namespace geovm::mesh {
namespace {

constexpr int kTriangle = 2, kQuadrangle = 3;  // MSH types

// The surface's own nodes by tag (index in nodeTags).
std::unordered_map<Tag, size_t> ownIndex(const MeshEntity& e) {
  std::unordered_map<Tag, size_t> own;
  own.reserve(e.nodeTags.size());
  for (size_t i = 0; i < e.nodeTags.size(); ++i) own[e.nodeTags[i]] = i;
  return own;
}

// Removes the nodes of `gone` from e's node arrays.
void eraseNodes(MeshEntity& e, const std::unordered_set<Tag>& gone) {
  if (gone.empty()) return;
  const bool params = e.hasParams && e.params.size() == 2 * e.nodeTags.size();
  size_t w = 0;
  for (size_t r = 0; r < e.nodeTags.size(); ++r) {
    if (gone.count(e.nodeTags[r])) continue;
    e.nodeTags[w] = e.nodeTags[r];
    std::copy_n(&e.xyz[3 * r], 3, &e.xyz[3 * w]);
    if (params) std::copy_n(&e.params[2 * r], 2, &e.params[2 * w]);
    ++w;
  }
  e.nodeTags.resize(w);
  e.xyz.resize(3 * w);
  if (params) e.params.resize(2 * w);
}

// Removes the quadrangles i of block qb with drop[i] set (the others keep their order).
void dropQuadrangles(ElementBlock& qb, const std::vector<char>& drop) {
  size_t w = 0;
  for (size_t i = 0; i < qb.size(); ++i) {
    if (drop[i]) continue;
    qb.tags[w] = qb.tags[i];
    std::copy_n(&qb.nodes[4 * i], 4, &qb.nodes[4 * w]);
    ++w;
  }
  qb.tags.resize(w);
  qb.nodes.resize(4 * w);
}

ElementBlock* blockOf(MeshEntity& e, int type) {
  for (ElementBlock& b : e.blocks)
    if (b.type == type) return &b;
  return nullptr;
}

// One pass of the two-quadrangle node removal: returns the number of nodes removed.
size_t twoQuadNodesPass(MeshEntity& e) {
  ElementBlock* qb = blockOf(e, kQuadrangle);
  if (!qb || qb->size() < 2) return 0;
  const ElementBlock* tb = blockOf(e, kTriangle);
  const auto own = ownIndex(e);
  // Incident elements per own node: quadrangle index, or -1 for a triangle.
  std::unordered_map<Tag, std::vector<long>> inc;
  if (tb)
    for (Tag t : tb->nodes)
      if (own.count(t)) inc[t].push_back(-1);
  for (size_t i = 0; i < qb->size(); ++i)
    for (int k = 0; k < 4; ++k)
      if (own.count(qb->nodes[4 * i + size_t(k)]))
        inc[qb->nodes[4 * i + size_t(k)]].push_back(long(i));
  std::vector<Tag> candidates;
  for (const auto& [v, list] : inc)
    if (list.size() == 2 && list[0] >= 0 && list[1] >= 0) candidates.push_back(v);
  std::sort(candidates.begin(), candidates.end());  // Gmsh visits the nodes by tag
  std::vector<char> used(qb->size(), 0);
  std::unordered_set<Tag> gone;
  ElementBlock merged{kQuadrangle, {}, {}};
  for (Tag v : candidates) {
    const size_t q1 = size_t(inc[v][0]), q2 = size_t(inc[v][1]);
    if (used[q1] || used[q2]) continue;
    const Tag* a = &qb->nodes[4 * q1];
    const Tag* b = &qb->nodes[4 * q2];
    const int c = int(std::find(a, a + 4, v) - a);
    const Tag v1 = a[(c + 1) % 4], v2 = a[(c + 2) % 4], v3 = a[(c + 3) % 4];
    const Tag* v4 = std::find_if(b, b + 4, [&](Tag t) { return t != v1 && t != v3 && t != v; });
    if (v4 == b + 4) continue;
    used[q1] = used[q2] = 1;
    merged.nodes.insert(merged.nodes.end(), {v1, v2, v3, *v4});
    merged.tags.push_back(std::min(qb->tags[q1], qb->tags[q2]));
    gone.insert(v);
  }
  if (gone.empty()) return 0;
  dropQuadrangles(*qb, used);
  qb->tags.insert(qb->tags.end(), merged.tags.begin(), merged.tags.end());
  qb->nodes.insert(qb->nodes.end(), merged.nodes.begin(), merged.nodes.end());
  eraseNodes(e, gone);
  return gone.size();
}

// State of one diamond pass: coordinates of own nodes are read and written in e.xyz.
class DiamondPass {
 public:
  DiamondPass(MeshEntity& e, const NodeCoords& coords, const geo::SurfaceShape* geom)
      : e_(e), coords_(coords), geom_(geom), own_(ownIndex(e)) {}

  size_t run() {
    ElementBlock* qb = blockOf(e_, kQuadrangle);
    if (!qb) return 0;
    qb_ = qb;
    if (const ElementBlock* tb = blockOf(e_, kTriangle))
      touched_.insert(tb->nodes.begin(), tb->nodes.end());
    for (size_t i = 0; i < qb->size(); ++i)
      for (int k = 0; k < 4; ++k) adj_[qb->nodes[4 * i + size_t(k)]].push_back(i);
    std::vector<char> removed(qb->size(), 0);
    std::unordered_set<Tag> gone;
    for (size_t i = 0; i < qb->size(); ++i) {
      const std::array<Tag, 4> q{qb->nodes[4 * i], qb->nodes[4 * i + 1], qb->nodes[4 * i + 2],
                                 qb->nodes[4 * i + 3]};
      bool free = true, interior = true;
      for (Tag t : q) free = free && !touched_.count(t), interior = interior && own_.count(t);
      if (!free || !interior) continue;
      for (int d = 0; d < 2; ++d) {
        const Tag a = q[size_t(d)], b = q[size_t(d + 2)];
        if (adj_[a].size() != 3 || adj_[b].size() != 3 || !collapse(i, a, b)) continue;
        touched_.insert(q.begin(), q.end());
        gone.insert(b);
        removed[i] = 1;
        break;
      }
    }
    if (gone.empty()) return 0;
    dropQuadrangles(*qb, removed);
    eraseNodes(e_, gone);
    return gone.size();
  }

 private:
  Eigen::Vector3d pos(Tag t) const {
    auto it = own_.find(t);
    const double* p = it != own_.end() ? &e_.xyz[3 * it->second] : coords_(t);
    return {p[0], p[1], p[2]};
  }

  // Worst eta of the quadrangles around a and b but q, with a and b at `at` (or where
  // they are, when at is null).
  double worst(size_t q, Tag a, Tag b, const Eigen::Vector3d* at) const {
    double w = 1;
    for (Tag end : {a, b})
      for (size_t j : adj_.at(end)) {
        if (j == q) continue;
        double xyz[12];
        for (int k = 0; k < 4; ++k) {
          const Tag t = qb_->nodes[4 * j + size_t(k)];
          const Eigen::Vector3d p = at && (t == a || t == b) ? *at : pos(t);
          xyz[3 * k] = p.x(), xyz[3 * k + 1] = p.y(), xyz[3 * k + 2] = p.z();
        }
        w = std::min(w, quadEta(xyz));
      }
    return w;
  }

  // Gmsh's diamond collapse: a and b to their middle (on the surface), kept when the worst
  // neighbour improves; then b is replaced by a in the neighbours.
  bool collapse(size_t q, Tag a, Tag b) {
    const size_t ia = own_.at(a), ib = own_.at(b);
    const Eigen::Vector3d mid = 0.5 * (pos(a) + pos(b));
    Eigen::Vector3d at = mid;
    Eigen::Vector2d uv(0, 0);
    const bool params = e_.hasParams && e_.params.size() == 2 * e_.nodeTags.size();
    if (geom_) {
      uv = params ? Eigen::Vector2d(0.5 * (e_.params[2 * ia] + e_.params[2 * ib]),
                                    0.5 * (e_.params[2 * ia + 1] + e_.params[2 * ib + 1]))
                  : geom_->project(mid);
      at = geom_->point(uv.x(), uv.y());
    }
    if (!(worst(q, a, b, &at) > worst(q, a, b, nullptr))) return false;
    std::copy_n(at.data(), 3, &e_.xyz[3 * ia]);
    if (geom_ && params) e_.params[2 * ia] = uv.x(), e_.params[2 * ia + 1] = uv.y();
    for (size_t j : adj_.at(b))
      if (j != q)
        for (int k = 0; k < 4; ++k)
          if (qb_->nodes[4 * j + size_t(k)] == b) qb_->nodes[4 * j + size_t(k)] = a;
    return true;
  }

  MeshEntity& e_;
  const NodeCoords& coords_;
  const geo::SurfaceShape* geom_;
  std::unordered_map<Tag, size_t> own_;
  std::unordered_map<Tag, std::vector<size_t>> adj_;  // node -> quadrangles
  std::unordered_set<Tag> touched_;
  ElementBlock* qb_ = nullptr;
};

}  // namespace

std::size_t removeTwoQuadNodes(MeshEntity& e) {
  size_t total = 0;
  while (size_t n = twoQuadNodesPass(e)) total += n;
  return total;
}

std::size_t removeDiamonds(MeshEntity& e, const NodeCoords& coords, const geo::SurfaceShape* geom) {
  size_t total = 0;
  while (size_t n = DiamondPass(e, coords, geom).run()) total += n;
  return total;
}

}  // namespace geovm::mesh
