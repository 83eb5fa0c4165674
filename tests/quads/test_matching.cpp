// The matchings used by recombination: the blossom matching is of maximum cardinality
// and the perfect matching of minimum cost (both checked against exhaustive searches on
// random small graphs, odd cycles included), and greedy takes the heaviest edges first.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <random>

#include "mesh/quad/recombine_matching.h"

using namespace geovm::mesh;

namespace {

// Maximum matching size by dynamic programming over subsets (n <= 14).
int maxMatchingSize(int n, const std::vector<MatchEdge>& edges) {
  std::vector<std::vector<int>> adj(static_cast<size_t>(n));
  for (const MatchEdge& e : edges) adj[size_t(e.a)].push_back(e.b), adj[size_t(e.b)].push_back(e.a);
  std::map<unsigned, int> memo;
  std::function<int(unsigned)> best = [&](unsigned used) -> int {
    int v = 0;
    while (v < n && (used >> v & 1)) ++v;
    if (v == n) return 0;
    auto it = memo.find(used);
    if (it != memo.end()) return it->second;
    int r = best(used | 1u << v);  // v stays free
    for (int u : adj[size_t(v)])
      if (!(used >> u & 1)) r = std::max(r, 1 + best(used | 1u << v | 1u << u));
    return memo[used] = r;
  };
  return best(0);
}

int size(const std::vector<int>& mate, const std::vector<MatchEdge>& edges) {
  int n = 0;
  for (size_t v = 0; v < mate.size(); ++v) {
    if (mate[v] < 0) continue;
    EXPECT_EQ(mate[size_t(mate[v])], int(v));
    bool edge = false;
    for (const MatchEdge& e : edges)
      edge |= (e.a == int(v) && e.b == mate[v]) || (e.b == int(v) && e.a == mate[v]);
    EXPECT_TRUE(edge) << "matched along a non-edge";
    n += mate[v] > int(v);
  }
  return n;
}

}  // namespace

TEST(Matching, GreedyTakesHeaviestFirst) {
  // Path 0-1-2-3 with the middle edge heaviest: greedy keeps it, blossom finds 2 pairs.
  std::vector<MatchEdge> e = {{0, 1, 0.5}, {1, 2, 0.9}, {2, 3, 0.5}};
  std::vector<int> g = greedyMatching(4, e);
  EXPECT_EQ(g[1], 2);
  EXPECT_EQ(g[0], -1);
  std::vector<int> b = blossomMatching(4, e);
  EXPECT_EQ(b[0], 1);
  EXPECT_EQ(b[2], 3);
}

TEST(Matching, AugmentsThroughAnOddCycle) {
  // A 5-cycle 1..5 with stems 0-1 and 3-6... the heavy edges make greedy match (1,2)
  // and (3,4), (5,x) blocked; the augmenting path from 0 to 6 must go around the cycle.
  std::vector<MatchEdge> e = {{0, 1, 0.1}, {1, 2, 1},   {2, 3, 0.2}, {3, 4, 1},
                              {4, 5, 0.2}, {5, 1, 0.2}, {4, 6, 0.1}};
  std::vector<int> b = blossomMatching(7, e);
  EXPECT_EQ(size(b, e), 3);
  EXPECT_EQ(maxMatchingSize(7, e), 3);
}

TEST(Matching, MaximumCardinalityOnRandomGraphs) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 4 + int(rng() % 11);
    std::vector<MatchEdge> e;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (rng() % 100 < 30) e.push_back({a, b, double(rng() % 1000) / 1000});
    std::vector<int> m = blossomMatching(n, e);
    ASSERT_EQ(size(m, e), maxMatchingSize(n, e)) << "trial " << trial;
    EXPECT_LE(size(greedyMatching(n, e), e), size(m, e));
  }
}

TEST(Matching, WeightExchangeImprovesGreedy) {
  // A 4-cycle 0-1-2-3: greedy takes (0,1) 0.9 then (2,3) 0.1 (sum 1.0); the other
  // perfect matching (1,2) 0.8 + (3,0) 0.8 weighs 1.6.
  std::vector<MatchEdge> e = {{0, 1, 0.9}, {1, 2, 0.8}, {2, 3, 0.1}, {3, 0, 0.8}};
  std::vector<int> b = blossomMatching(4, e);
  EXPECT_EQ(b[1], 2);
  EXPECT_EQ(b[3], 0);
}

namespace {

// Minimum cost of a perfect matching by dynamic programming over subsets (n <= 14),
// or -1 when there is none.
long minPerfectCost(int n, const std::vector<CostEdge>& edges) {
  std::map<unsigned, long> memo;
  std::function<long(unsigned)> best = [&](unsigned used) -> long {
    int v = 0;
    while (v < n && (used >> v & 1)) ++v;
    if (v == n) return 0;
    auto it = memo.find(used);
    if (it != memo.end()) return it->second;
    long r = -1;
    for (const CostEdge& e : edges) {
      const int u = e.a == v ? e.b : e.b == v ? e.a : -1;
      if (u < 0 || u == v || (used >> u & 1)) continue;
      const long rest = best(used | 1u << v | 1u << u);
      if (rest >= 0 && (r < 0 || rest + e.cost < r)) r = rest + e.cost;
    }
    return memo[used] = r;
  };
  return best(0);
}

}  // namespace

TEST(Matching, MinCostPerfectOnRandomGraphs) {
  std::mt19937 rng(11);
  int perfect = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 * (2 + int(rng() % 6));
    std::vector<CostEdge> e;
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (rng() % 100 < 35) e.push_back({a, b, long(rng() % 100000)});
    const long want = minPerfectCost(n, e);
    const std::vector<int> m = minCostPerfectMatching(n, e);
    if (want < 0) {
      EXPECT_TRUE(m.empty()) << "trial " << trial;
      continue;
    }
    ++perfect;
    ASSERT_EQ(m.size(), size_t(n)) << "trial " << trial;
    long cost = 0;
    for (int v = 0; v < n; ++v) {
      const CostEdge& x = e[size_t(m[size_t(v)])];
      ASSERT_TRUE(x.a == v || x.b == v) << "trial " << trial;
      const int u = x.a == v ? x.b : x.a;
      EXPECT_EQ(m[size_t(u)], m[size_t(v)]);
      if (u > v) cost += x.cost;
    }
    EXPECT_EQ(cost, want) << "trial " << trial;
  }
  EXPECT_GT(perfect, 100);  // most random graphs of this density have one
}

TEST(Matching, MinCostPerfectTakesTheCostlyEdgeWhenForced) {
  // A path 0-1-2-3: the only perfect matching is (0,1), (2,3), whatever the middle costs;
  // an odd vertex count has none.
  std::vector<CostEdge> e = {{0, 1, 900}, {1, 2, 1}, {2, 3, 900}};
  std::vector<int> m = minCostPerfectMatching(4, e);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0], 0);
  EXPECT_EQ(m[3], 2);
  EXPECT_TRUE(minCostPerfectMatching(3, {{0, 1, 1}, {1, 2, 1}}).empty());
}
