// Mesh partitioning (Gmsh's PartitionMesh / UnpartitionMesh): the settings read from the
// Mesh.Partition* and Mesh.Metis* options, and the two operations on a mesh::Mesh. The
// element graph and METIS are in graph.h, the partition topology in topology.cpp.
#pragma once
#include <string>

#include "common/log.h"
#include "mesh/mesh_data.h"

namespace geovm::mesh::partition {

struct Settings {
  int numPartitions = 0;           // Mesh.NbPartitions
  int metisAlgorithm = 1;          // Mesh.MetisAlgorithm: 1 recursive, 2 k-way
  int metisEdgeMatching = 2;       // Mesh.MetisEdgeMatching: 1 random, 2 sorted heavy-edge
  int metisRefinement = 2;         // Mesh.MetisRefinementAlgorithm: 1 FM, 2 greedy, 3, 4
  int metisObjective = 1;          // Mesh.MetisObjective: 1 min. cut, 2 min. volume
  int metisMinConn = -1;           // Mesh.MetisMinConn: 0, 1, -1 (METIS's default)
  int metisMaxLoadImbalance = -1;  // Mesh.MetisMaxLoadImbalance (METIS's ufactor; -1 default)
  // Mesh.Partition{Line,Tri,Quad,Tet,Pyramid,Prism,Hex}Weight: -1 weighs the elements of
  // the mesh's dimension 1 and the others 0; all 1: no weights.
  int lineWeight = -1, triWeight = -1, quadWeight = -1, tetWeight = -1, pyramidWeight = -1,
      prismWeight = -1, hexWeight = -1;
  bool createTopology = true;     // Mesh.PartitionCreateTopology
  bool createPhysicals = true;    // Mesh.PartitionCreatePhysicals
  bool createGhostCells = false;  // Mesh.PartitionCreateGhostCells
  bool oldStyleMsh2 = true;       // Mesh.PartitionOldStyleMsh2 (keeps the parents' physicals)
};

// Partitions `mesh` into settings.numPartitions parts (a partitioned mesh is first
// unpartitioned), logging Gmsh's lines. Throws ScriptError, leaving the mesh as it was,
// for fewer than 1 part, more parts than elements of the mesh's dimension, no elements,
// or an element type the partition topology does not know (high order).
void partitionMesh(Mesh& mesh, const Settings& settings, Log& log);

// Makes the partitioned entities of the parts read from MSH2 element tags
// (mesh.partitionTags(), then cleared), as gmsh 4.8.4 does when it reads such a file
// (Mesh.PartitionConvertMsh2: its ConvertOldPartitioningToNewOne). Elements without a
// partition go to partition 1. Nothing when there are no partition tags.
void partitionFromTags(Mesh& mesh, const Settings& settings, Log& log);

// Partitions `mesh` into settings.numPartitions parts given element by element, (element
// tag, 1-based part), as Gmsh's PartitionUsingThisSplit (behind Plugin(SimplePartition)):
// lower-dimension elements are moved to the part of an element they bound, as Gmsh; parts
// may be empty. A partitioned mesh is first unpartitioned. Throws ScriptError, leaving the
// mesh as it was, when an element has no part.
void partitionWithParts(Mesh& mesh, const Settings& settings,
                        const std::vector<std::pair<Tag, int>>& parts, Log& log);

// Mesh.PartitionTopologyFile: the partition topology of a partitioned mesh as GetDP
// groups (Omega~{i}, Sigma~{i}~{j}, D~{i}() ...), as gmsh 4.8.4 writes it beside a
// partitioned MSH file (topology_file.cpp). The file name for `x.msh` is x_topology.pro.
// Throws ScriptError when the file cannot be written.
std::string topologyFilePath(const std::string& mshPath);
void writeTopologyFile(const Mesh& mesh, const std::string& path);

// Gives every element back to its parent entity and removes the partitioned and ghost
// entities (nothing when the mesh is not partitioned).
void unpartitionMesh(Mesh& mesh);

}  // namespace geovm::mesh::partition
