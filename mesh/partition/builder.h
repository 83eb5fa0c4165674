// The state of one partitioning (internal to mesh/partition): the element store and
// graph, the part of each element, and the partitioned entities being built, with the
// steps of Gmsh 4.8.4's PartitionMesh: entities per part (createEntities), the split of
// entities into connected pieces (divide), the partition topology (topology.cpp: the
// boundaries between parts as new entities of every dimension), physicals and ghosts.
#pragma once
#include <array>
#include <map>
#include <vector>

#include "common/stopwatch.h"
#include "mesh/partition/graph.h"

namespace geovm::mesh::partition {

// A partitioned entity under construction.
struct PEnt {
  int dim = 0, tag = 0;
  std::vector<int> partitions;
  int parentDim = -1, parentTag = 0;
  std::vector<size_t> elems;               // store indices, in the order they were added
  std::vector<std::pair<int, int>> bnd;    // faces of a volume, curves of a surface: (PEnt, sign)
  int v0 = -1, v1 = -1;                    // end points of a curve (PEnt indices)
  std::vector<int> up;                     // the entities it bounds
  std::vector<std::pair<Tag, int>> ghost;  // a ghost entity's (element, owner partition)
  int ghostOf = 0;
  bool alive = true;
};

// One partition pair of a boundary candidate: an element and the partitions of its side.
using Side = std::pair<size_t, std::vector<int>>;

class Builder {
 public:
  Builder(Mesh& mesh, const Settings& s, Log& log);
  void run();
  // The parts given by element tags (MSH2 partition tags) instead of METIS's.
  void runWithParts(const std::vector<std::pair<Tag, int>>& parts);
  bool ghostAnyNode_ = true;  // ghost cells: elements sharing a node (else a face)
  bool givenParts_ = false;   // parts given (empty parts allowed; every element needs one)

 private:
  void collect();
  void finish(Stopwatch& clock, bool metis);
  void createEntities();
  void divide(int dim);
  void topology();
  void facesStep();
  void edgesStep();
  void pointsStep();
  template <class Key, class Hash, class KeysOf, class Make>
  void boundaryStep(int dim, KeysOf keysOf, Make make);
  void physicals();
  void ghostCells();
  void writeBack();

  int newEnt(int dim, const std::vector<int>& parts, int parentDim, int parentTag, int tag);
  std::vector<int> alive(int dim) const;
  std::vector<size_t> ordered(const PEnt& e) const;  // elements in Gmsh's per-type order
  int maxTag(int dim) const;
  size_t newElement(int type, const std::vector<Tag>& nodes, int ent);
  int orientation(size_t ref, size_t elem) const;
  // The boundary entity (dim) for an element side: found or created with the reference
  // element's entity; returns the entity and whether it is new.
  std::pair<int, bool> boundaryEntity(int dim, const std::vector<int>& parts, size_t ref,
                                      int& counter);
  void attach(int ent, const std::vector<Side>& sides);
  // Where a topology step finds its sides: the boundary elements of each part and the
  // part's partitions (the mesh graph's parts at the mesh's dimension, else the
  // partitioned entities of `dim`, as Gmsh's sub-graphs).
  struct Sources {
    std::vector<std::vector<size_t>> elems;
    std::vector<std::vector<int>> parts;
  };
  Sources sources(int dim) const;
  std::vector<std::vector<size_t>> boundaryElements(const Graph& g, const std::vector<int>& part,
                                                    size_t numParts, int dim) const;

  Mesh& mesh_;
  const Settings& s_;
  Log& log_;
  ElementStore store_;
  Graph graph_;
  std::vector<int> part_;  // graph vertex -> part (0-based)
  // Given parts: the parts before the lower-dimension elements are moved to the part of
  // an element they bound (Gmsh's PartitionUsingThisSplit makes the partitioned entities
  // from these, the topology from part_).
  std::vector<int> givenPart_;
  std::vector<int> origEnt_;  // graph vertex -> index of its entity in mesh_.entities()
  std::vector<int> elemEnt_;  // store index -> PEnt
  std::vector<PEnt> ents_;
  std::vector<int> byDim_[4];  // PEnts of each dimension, in tag order
  int meshDim_ = 0;
  Tag elementCounter_ = 0;
  // boundary entities by partitions: (entity, the entity of its reference element)
  std::map<std::vector<int>, std::vector<std::pair<int, int>>> boundaryKeys_[3];
  std::vector<std::vector<int>> physicalsOf_;  // PEnt -> its physical groups
};

}  // namespace geovm::mesh::partition
