// Matchings on the triangle adjacency graph, for the recombination of triangles into
// quadrangles (recombine.cpp): vertices are triangles, an edge joins two triangles that
// may form a valid quadrangle, weighted by that quadrangle's quality.
//   greedyMatching   Gmsh's "simple" recombination: edges by decreasing weight, each
//                    taken when both triangles are still free.
//   blossomMatching  a maximum-cardinality matching (Edmonds' blossom algorithm:
//                    alternating trees with odd-cycle contraction, started from the
//                    greedy matching, so it is perfect whenever the graph has a perfect
//                    matching), whose weight is then raised by exchanges along
//                    alternating 4-cycles and 2-paths that keep the cardinality. The
//                    cardinality is maximum; the weight is a local optimum, not
//                    guaranteed to be the maximum weight among maximum matchings.
//   minCostPerfectMatching  a perfect matching of minimum total cost (Gmsh's blossom
//                    recombination asks Blossom IV for one): LEMON's weighted perfect
//                    matching (Edmonds' primal-dual blossom algorithm), exact on
//                    integer costs.
#pragma once
#include <vector>

namespace geovm::mesh {

struct MatchEdge {
  int a = 0, b = 0;
  double weight = 0;
};

struct CostEdge {
  int a = 0, b = 0;
  long cost = 0;
};

// mate[v]: the vertex matched with v, or -1.
std::vector<int> greedyMatching(int numVertices, const std::vector<MatchEdge>& edges);
std::vector<int> blossomMatching(int numVertices, const std::vector<MatchEdge>& edges);

// For each vertex the index in `edges` of the edge that matches it; empty when the graph
// has no perfect matching. Parallel edges are allowed.
std::vector<int> minCostPerfectMatching(int numVertices, const std::vector<CostEdge>& edges);

}  // namespace geovm::mesh
