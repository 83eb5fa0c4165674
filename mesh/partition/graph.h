// The element graph of mesh partitioning, as Gmsh 4.8.4 builds it: a flat store of
// elements (type, tag, nodes), the dual graph joining two elements that share enough
// primary nodes (Gmsh's per-type counts: a face between volumes, an edge between
// surfaces, a node between curves, any shared node for ghost cells), METIS on it with
// Gmsh's option mapping and weights, and the connected components of a set of elements.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "mesh/element_types.h"
#include "mesh/mesh_data.h"
#include "mesh/partition/partition.h"

namespace geovm::mesh::partition {

// Elements by index: the mesh's elements first (in Gmsh's graph order), then the
// elements the partition topology creates.
struct ElementStore {
  std::vector<int> type;
  std::vector<Tag> tag;
  std::vector<size_t> offset{0};  // nodes of element i: nodes[offset[i] .. offset[i+1])
  std::vector<Tag> nodes;
  size_t size() const { return type.size(); }
  size_t add(int t, Tag elementTag, const Tag* n, size_t count);
  const Tag* nodesOf(size_t i) const { return nodes.data() + offset[i]; }
  size_t numNodes(size_t i) const { return offset[i + 1] - offset[i]; }
  const ElementType& info(size_t i) const { return elementType(type[i]); }
  int dim(size_t i) const { return info(i).dim; }
};

// A graph in METIS's compressed form over elements elems[0..n).
struct Graph {
  std::vector<size_t> elems;  // store indices of the graph's vertices
  std::vector<int> xadj{0};   // neighbours of i: adjncy[xadj[i] .. xadj[i+1])
  std::vector<int> adjncy;
  size_t size() const { return elems.size(); }
};

// Fills g.xadj/g.adjncy for g.elems as Gmsh's dual graph: i and j are neighbours when
// they share at least the number of primary nodes Gmsh requires of i's type towards j's
// (1 for every pair when `anyNode`), neighbours in the order they are met.
void buildDualGraph(const ElementStore& store, Graph& g, bool anyNode);

// Runs METIS on the mesh graph (`meshDim`: the mesh's dimension, for the weights) and
// returns each graph vertex's part (0-based) after Gmsh's correction that gives a
// lower-dimensional element the part of a neighbour of higher dimension. `info` receives
// Gmsh's "Running METIS with ..." description and the edge cut.
std::vector<int> runMetis(const ElementStore& store, const Graph& g, int meshDim, const Settings& s,
                          std::string& info, long long& edgeCut);

// Gmsh's correction of the parts: an element of lower dimension takes the part of a
// neighbour one, two or three dimensions above it when they differ.
void correctParts(const ElementStore& store, const Graph& g, int meshDim, std::vector<int>& part);

// The connected components of g, as Gmsh's depth-first walk finds them (each component's
// graph vertices, unordered).
std::vector<std::vector<size_t>> components(Graph g);

}  // namespace geovm::mesh::partition
