// Minimum-cost perfect matching (recombine_matching.h) by LEMON's weighted perfect
// matching. LEMON 1.3.1's graph maps call std::allocator::construct, which C++20
// removed: this file alone is compiled as C++17 (mesh/CMakeLists.txt) and includes
// nothing of geovm but recombine_matching.h.
#include <lemon/matching.h>
#include <lemon/smart_graph.h>

#include <algorithm>

#include "mesh/quad/recombine_matching.h"

namespace geovm::mesh {

std::vector<int> minCostPerfectMatching(int n, const std::vector<CostEdge>& edges) {
  if (n % 2) return {};
  using Graph = lemon::SmartGraph;
  Graph g;
  g.reserveNode(n);
  g.reserveEdge(int(edges.size()));
  for (int v = 0; v < n; ++v) g.addNode();
  // LEMON maximises the weight: weight = top - cost, positive for every edge (a
  // constant shift changes no perfect matching's rank).
  long top = 1;
  for (const CostEdge& e : edges) top = std::max(top, e.cost + 1);
  Graph::EdgeMap<long> weight(g);
  Graph::EdgeMap<int> index(g);
  for (size_t k = 0; k < edges.size(); ++k) {
    const CostEdge& e = edges[k];
    if (e.a == e.b) continue;
    const Graph::Edge ge = g.addEdge(g.nodeFromId(e.a), g.nodeFromId(e.b));
    weight[ge] = top - e.cost;
    index[ge] = int(k);
  }
  lemon::MaxWeightedPerfectMatching<Graph, Graph::EdgeMap<long>> solver(g, weight);
  if (!solver.run()) return {};
  std::vector<int> matched(size_t(n), -1);
  for (int v = 0; v < n; ++v) matched[size_t(v)] = index[solver.matching(g.nodeFromId(v))];
  return matched;
}

}  // namespace geovm::mesh
