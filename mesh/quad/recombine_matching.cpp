// Greedy and maximum-cardinality (blossom) matchings for recombination (see
// recombine_matching.h; the minimum-cost perfect matching is in perfect_matching.cpp).
#include "mesh/quad/recombine_matching.h"

#include <algorithm>
#include <numeric>

namespace geovm::mesh {
namespace {

// Adjacency in compressed rows, each row sorted by decreasing weight.
struct Graph {
  std::vector<int> start, to;
  std::vector<double> w;
  Graph(int n, const std::vector<MatchEdge>& edges) : start(size_t(n) + 1, 0) {
    for (const MatchEdge& e : edges) ++start[size_t(e.a) + 1], ++start[size_t(e.b) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    to.resize(2 * edges.size());
    w.resize(2 * edges.size());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const MatchEdge& e : edges) {
      to[size_t(fill[size_t(e.a)])] = e.b, w[size_t(fill[size_t(e.a)]++)] = e.weight;
      to[size_t(fill[size_t(e.b)])] = e.a, w[size_t(fill[size_t(e.b)]++)] = e.weight;
    }
    for (int v = 0; v < n; ++v) {  // insertion sort: rows are short (3 for triangles)
      for (int i = start[size_t(v)] + 1; i < start[size_t(v) + 1]; ++i)
        for (int j = i; j > start[size_t(v)] && w[size_t(j)] > w[size_t(j - 1)]; --j) {
          std::swap(w[size_t(j)], w[size_t(j - 1)]);
          std::swap(to[size_t(j)], to[size_t(j - 1)]);
        }
    }
  }
  // Weight of edge (a, b), or -1 when a and b are not adjacent.
  double weight(int a, int b) const {
    for (int i = start[size_t(a)]; i < start[size_t(a) + 1]; ++i)
      if (to[size_t(i)] == b) return w[size_t(i)];
    return -1;
  }
};

// Edmonds' augmenting-path search with blossom contraction. The per-search state is
// reset only on the vertices the search touched, so a search costs the size of the
// alternating tree it grows, not the size of the graph.
class Edmonds {
 public:
  Edmonds(const Graph& g, std::vector<int>& mate)
      : g_(g),
        mate_(mate),
        n_(int(mate.size())),
        parent_(size_t(n_), -1),
        base_(size_t(n_)),
        even_(size_t(n_), 0),
        inBlossom_(size_t(n_), 0),
        lcaMark_(size_t(n_), 0),
        members_(size_t(n_)) {
    std::iota(base_.begin(), base_.end(), 0);
  }

  // Augments the matching along a path from the free vertex root; false when there is none.
  bool augmentFrom(int root) {
    int end = search(root);
    for (int v : touched_)
      parent_[size_t(v)] = -1, base_[size_t(v)] = v, even_[size_t(v)] = 0,
      members_[size_t(v)].clear();
    if (end < 0) return false;
    // `parent_` was cleared: the path was saved by search() in path_.
    for (size_t i = 0; i + 1 < path_.size(); i += 2) {
      mate_[size_t(path_[i])] = path_[i + 1];
      mate_[size_t(path_[i + 1])] = path_[i];
    }
    return true;
  }

 private:
  void touch(int v) {
    touched_.push_back(v);
    members_[size_t(v)].assign(1, v);
  }

  int lca(int a, int b) {
    ++stamp_;
    for (;;) {
      a = base_[size_t(a)];
      lcaMark_[size_t(a)] = stamp_;
      if (mate_[size_t(a)] < 0) break;
      a = parent_[size_t(mate_[size_t(a)])];
    }
    for (;;) {
      b = base_[size_t(b)];
      if (lcaMark_[size_t(b)] == stamp_) return b;
      b = parent_[size_t(mate_[size_t(b)])];
    }
  }

  void markBase(int x) {
    if (!inBlossom_[size_t(x)]) inBlossom_[size_t(x)] = 1, marked_.push_back(x);
  }

  void markPath(int v, int b, int child) {
    while (base_[size_t(v)] != b) {
      markBase(base_[size_t(v)]);
      markBase(base_[size_t(mate_[size_t(v)])]);
      parent_[size_t(v)] = child;
      child = mate_[size_t(v)];
      v = parent_[size_t(mate_[size_t(v)])];
    }
  }

  int search(int root) {
    touched_.clear();
    queue_.clear();
    touch(root);
    even_[size_t(root)] = 1;
    queue_.push_back(root);
    for (size_t head = 0; head < queue_.size(); ++head) {
      const int v = queue_[head];
      for (int i = g_.start[size_t(v)]; i < g_.start[size_t(v) + 1]; ++i) {
        const int u = g_.to[size_t(i)];
        if (base_[size_t(v)] == base_[size_t(u)] || mate_[size_t(v)] == u) continue;
        if (u == root || (mate_[size_t(u)] >= 0 && parent_[size_t(mate_[size_t(u)])] >= 0)) {
          // An odd cycle: contract it into its base.
          const int b = lca(v, u);
          marked_.clear();
          markPath(v, b, u);
          markPath(u, b, v);
          // Every vertex whose base is on the cycle now has base b (members_ lists the
          // vertices of each base, so this costs the blossom's size).
          for (int x : marked_) {
            for (int t : members_[size_t(x)]) {
              base_[size_t(t)] = b;
              if (!even_[size_t(t)]) even_[size_t(t)] = 1, queue_.push_back(t);
            }
            if (x != b) {
              members_[size_t(b)].insert(members_[size_t(b)].end(), members_[size_t(x)].begin(),
                                         members_[size_t(x)].end());
              members_[size_t(x)].clear();
            }
            inBlossom_[size_t(x)] = 0;
          }
        } else if (parent_[size_t(u)] < 0) {
          parent_[size_t(u)] = v;
          touch(u);
          if (mate_[size_t(u)] < 0) {
            savePath(u);
            return u;
          }
          const int m = mate_[size_t(u)];
          touch(m);
          even_[size_t(m)] = 1;
          queue_.push_back(m);
        }
      }
    }
    return -1;
  }

  // The augmenting path ending at the free vertex u, as pairs to match.
  void savePath(int u) {
    path_.clear();
    for (int v = u; v >= 0;) {
      const int pv = parent_[size_t(v)], next = mate_[size_t(pv)];
      path_.push_back(v);
      path_.push_back(pv);
      v = next;
    }
  }

  const Graph& g_;
  std::vector<int>& mate_;
  int n_;
  std::vector<int> parent_, base_;
  std::vector<char> even_, inBlossom_;
  std::vector<unsigned> lcaMark_;
  unsigned stamp_ = 0;
  std::vector<std::vector<int>> members_;  // per base: the vertices it stands for
  std::vector<int> touched_, queue_, path_, marked_;
};

// Raises the weight without changing the cardinality, by exchanges along short
// alternating walks that start with a matched edge (a, b): b - c unmatched, c - d
// matched, d - e unmatched, ... closed back to a by an unmatched edge (an alternating
// cycle), or ended at a free vertex (a becomes free instead). A walk is flipped when
// its unmatched edges weigh more than its matched ones. Walks have at most kDepth
// matched edges; the passes stop when nothing improves.
class WeightImprover {
 public:
  WeightImprover(const Graph& g, std::vector<int>& mate) : g_(g), mate_(mate) {}

  void run() {
    const int n = int(mate_.size());
    for (int pass = 0; pass < 30; ++pass) {
      bool changed = false;
      for (int a = 0; a < n; ++a) {
        if (mate_[size_t(a)] < 0) continue;
        start_ = a;
        walk_.assign({a, mate_[size_t(a)]});
        if (extend(-g_.weight(a, mate_[size_t(a)]), 1)) changed = true;
      }
      if (!changed) break;
    }
  }

 private:
  static constexpr int kDepth = 4;
  static constexpr double kEps = 1e-12;

  bool onWalk(int v) const { return std::find(walk_.begin(), walk_.end(), v) != walk_.end(); }

  // walk_ = a, b, c, d, ... ends with a matched edge; gain = unmatched - matched so far.
  bool extend(double gain, int depth) {
    const int last = walk_.back();
    for (int i = g_.start[size_t(last)]; i < g_.start[size_t(last) + 1]; ++i) {
      const int c = g_.to[size_t(i)];
      if (c == mate_[size_t(last)]) continue;
      const double g1 = gain + g_.w[size_t(i)];
      if (c == start_) {
        if (walk_.size() >= 4 && g1 > kEps) return flip(true);
        continue;
      }
      if (onWalk(c)) continue;
      const int d = mate_[size_t(c)];
      if (d < 0) {
        if (g1 > kEps) {
          walk_.push_back(c);
          return flip(false);
        }
        continue;
      }
      if (depth >= kDepth || onWalk(d)) continue;
      walk_.push_back(c);
      walk_.push_back(d);
      if (extend(g1 - g_.weight(c, d), depth + 1)) return true;
      walk_.resize(walk_.size() - 2);
    }
    return false;
  }

  // Matches walk_[1]-walk_[2], walk_[3]-walk_[4], ... and, for a cycle, the last vertex
  // with walk_[0]; on an open walk walk_[0] becomes free.
  bool flip(bool cycle) {
    const size_t n = walk_.size();
    if (cycle) {
      mate_[size_t(walk_[n - 1])] = walk_[0], mate_[size_t(walk_[0])] = walk_[n - 1];
    } else {
      mate_[size_t(walk_[0])] = -1;
    }
    for (size_t k = 1; k + 1 < n; k += 2) {
      mate_[size_t(walk_[k])] = walk_[k + 1];
      mate_[size_t(walk_[k + 1])] = walk_[k];
    }
    return true;
  }

  const Graph& g_;
  std::vector<int>& mate_;
  int start_ = 0;
  std::vector<int> walk_;
};

}  // namespace

std::vector<int> greedyMatching(int n, const std::vector<MatchEdge>& edges) {
  std::vector<size_t> order(edges.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t x, size_t y) { return edges[x].weight > edges[y].weight; });
  std::vector<int> mate(size_t(n), -1);
  for (size_t k : order) {
    const MatchEdge& e = edges[k];
    if (e.a == e.b || mate[size_t(e.a)] >= 0 || mate[size_t(e.b)] >= 0) continue;
    mate[size_t(e.a)] = e.b;
    mate[size_t(e.b)] = e.a;
  }
  return mate;
}

std::vector<int> blossomMatching(int n, const std::vector<MatchEdge>& edges) {
  std::vector<int> mate = greedyMatching(n, edges);
  const Graph g(n, edges);
  Edmonds search(g, mate);
  // A vertex with no augmenting path keeps none after later augmentations (Edmonds), so
  // one pass over the free vertices gives a maximum matching.
  for (int v = 0; v < n; ++v)
    if (mate[size_t(v)] < 0) search.augmentFrom(v);
  WeightImprover(g, mate).run();
  return mate;
}

}  // namespace geovm::mesh
