// The mesh data model: a set of mesh entities (points, curves, surfaces, volumes, each
// (dim, tag)) with their bounding entities, physical tags and bounding boxes; the nodes
// classified on each entity (tags, coordinates, parametric coordinates) and the
// elements stored per entity and per type in flat arrays; physical group names and
// periodic node correspondences. It is independent of the CAD classes: the file
// readers and writers use only this, and stdlib fills it from the geometry model.
#pragma once
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace geovm::mesh {

using Tag = std::size_t;  // node and element tags (strictly positive)

struct BBox {
  std::array<double, 3> min{0, 0, 0}, max{0, 0, 0};
  bool empty = true;
  void add(const double* p);
  void add(const BBox& b);
};

// The elements of one type on one entity: tags[i] and the nodes[i*n .. i*n+n-1] (node
// tags, in the type's node order) of element i.
struct ElementBlock {
  int type = 0;
  std::vector<Tag> tags;
  std::vector<Tag> nodes;
  std::size_t size() const { return tags.size(); }
  int nodesPerElement() const;
};

struct MeshEntity {
  int dim = 0;
  int tag = 0;
  std::string name;            // entity name, if any
  std::vector<int> boundary;   // signed tags of the bounding entities (dim - 1)
  std::vector<int> physicals;  // physical group tags (negative: reversed, MSH2 rule)
  BBox box;                    // set by the model or by updateBoundingBoxes()
  bool discrete = false;       // read from a mesh file, no CAD behind it
  // Nodes classified on this entity: tags, xyz (3 per node) and, when hasParams, the
  // parametric coordinates (dim per node: u on curves, (u, v) on surfaces).
  std::vector<Tag> nodeTags;
  std::vector<double> xyz;
  std::vector<double> params;
  bool hasParams = false;
  std::vector<ElementBlock> blocks;
  // A partitioned entity (mesh/partition, MSH 4.1 $PartitionedEntities) has its sorted
  // partitions and the model entity it is a part of (parentDim -1: none). A ghost entity
  // (ghostPartition > 0) holds no mesh: ghostCells are the (element tag, owner partition)
  // pairs partition ghostPartition sees across its boundary.
  std::vector<int> partitions;
  int parentDim = -1, parentTag = 0;
  int ghostPartition = 0;
  std::vector<std::pair<Tag, int>> ghostCells;
  bool isPartitioned() const { return !partitions.empty(); }
  bool isGhost() const { return ghostPartition > 0; }

  std::size_t numNodes() const { return nodeTags.size(); }
  std::size_t numElements() const;
  // The block of `type`, created empty when missing.
  ElementBlock& block(int type);
  void addNode(Tag tag, double x, double y, double z, const double* uv = nullptr);
  void clearMesh();
};

// A physical group as seen from the entities (see Mesh::physicalGroups()).
struct PhysicalGroup {
  int dim = 0, tag = 0;
  std::string name;
  std::vector<int> entities;  // signed entity tags (negative: elements saved reversed in MSH2)
};

// Nodes of a slave entity matched to nodes of its master: affine is the 4x4 row-major
// map from master to slave (empty if unknown).
struct PeriodicLink {
  int dim = 0, tag = 0, masterTag = 0;
  std::vector<double> affine;
  std::vector<std::pair<Tag, Tag>> nodes;  // (slave node, master node)
};

class Mesh {
 public:
  Mesh() = default;
  // Entities in (dim, tag) order.
  const std::vector<MeshEntity>& entities() const { return entities_; }
  std::vector<MeshEntity>& entities() { return entities_; }
  MeshEntity* find(int dim, int tag);
  const MeshEntity* find(int dim, int tag) const;
  // The entity (dim, tag), created when missing (keeps the (dim, tag) order).
  MeshEntity& entity(int dim, int tag);
  void removeEntity(int dim, int tag);
  int numEntities(int dim) const;

  // Physical names by (dim, tag); the groups' entities are the entities' physicals.
  std::map<std::pair<int, int>, std::string>& physicalNames() { return physicalNames_; }
  const std::map<std::pair<int, int>, std::string>& physicalNames() const { return physicalNames_; }
  // Adds `entities` (signed tags) to the physical group (dim, tag), naming it if `name` is set.
  void addPhysical(int dim, int tag, const std::vector<int>& entities,
                   const std::string& name = "");
  // Every physical group, ordered by (dim, tag), with its signed entity list.
  std::vector<PhysicalGroup> physicalGroups() const;
  bool hasPhysicals() const;

  // The number of partitions (0: not partitioned; see mesh/partition).
  int numPartitions() const { return numPartitions_; }
  void setNumPartitions(int n) { numPartitions_ = n; }

  // Partitions read from MSH2 element tags, (element tag, partition), until stdlib turns
  // them into partitioned entities (Mesh.PartitionConvertMsh2, mesh/partition).
  std::vector<std::pair<Tag, int>>& partitionTags() { return partitionTags_; }

  std::vector<PeriodicLink>& periodic() { return periodic_; }
  const std::vector<PeriodicLink>& periodic() const { return periodic_; }

  std::size_t numNodes() const;
  std::size_t numElements() const;
  Tag maxNodeTag() const;
  Tag maxElementTag() const;
  // Dimension of the highest entity holding elements (-1 if none).
  int meshDim() const;
  // Bounding boxes of every entity from its nodes and its boundary's boxes.
  void updateBoundingBoxes();
  // Removes every node and element (entities, physicals and names stay).
  void clearMesh();
  void clear();

 private:
  std::vector<MeshEntity> entities_;
  std::map<std::pair<int, int>, std::string> physicalNames_;
  std::vector<PeriodicLink> periodic_;
  int numPartitions_ = 0;
  std::vector<std::pair<Tag, int>> partitionTags_;
};

// Node coordinates by tag (a dense array up to maxNodeTag); throws ScriptError when a
// tag is defined twice. Invalidated by any change to the nodes.
class NodeIndex {
 public:
  explicit NodeIndex(const Mesh& mesh);
  bool has(Tag t) const { return t < ptr_.size() && ptr_[t] != nullptr; }
  const double* xyz(Tag t) const { return ptr_[t]; }
  std::size_t size() const { return count_; }

 private:
  std::vector<const double*> ptr_;
  std::size_t count_ = 0;
};

}  // namespace geovm::mesh
