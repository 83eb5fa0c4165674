// Mesh partitioning from scripts and the command line: `PartitionMesh N;`, `UnpartitionMesh;`
// (Gmsh's GModel::partitionMesh: a partitioned mesh is unpartitioned first) and the session's
// partitionMesh, which -part N runs after batch meshing. The work is in mesh/partition.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mesh/partition/partition.h"
#include "stdlib/command_args.h"
#include "stdlib/model_binding.h"
#include "stdlib/option_settings.h"
#include "stdlib/session.h"

namespace geovm::stdlib {

void Session::partitionMesh(int numPartitions) {
  // as setting Mesh.NbPartitions in gmsh 4.8.4: METIS's recursive bisection up to 8
  // parts, k-way above
  options.setNumber("Mesh.NbPartitions", std::max(0, numPartitions));
  options.setNumber("Mesh.MetisAlgorithm", numPartitions <= 8 ? 1 : 2);
  mesh::partition::Settings p = partitionSettings(*this);
  p.numPartitions = numPartitions;
  mesh::partition::partitionMesh(mesh, p, log);
  publishMeshCounts(*this);
}

namespace {

using vm::Value;
using Args = std::span<Value>;

// `PartitionMesh N;`
Value PartitionMesh(vm::VM& vm, Args a) {
  CommandArgs c = decodeCommand(a);
  std::vector<double> v = c.operands.nums("PartitionMesh");
  if (v.size() != 1) throw ScriptError("PartitionMesh needs the number of partitions");
  Session::of(vm).partitionMesh(int(std::lround(v[0])));
  return {};
}

// `UnpartitionMesh;` (beyond Gmsh 4.8.4's grammar, as its API's mesh.unpartition): every
// element back in its parent entity, the partitioned and ghost entities gone.
Value UnpartitionMesh(vm::VM& vm, Args) {
  Session& s = Session::of(vm);
  mesh::partition::unpartitionMesh(s.mesh);
  s.options.setNumber("Mesh.NbPartitions", 0);
  publishMeshCounts(s);
  return {};
}

// clang-format off
const vm::NativeReg kPartitionNatives[] = {
    {"mesh.PartitionMesh", 1, -1, PartitionMesh},
    {"mesh.UnpartitionMesh", 1, -1, UnpartitionMesh},
};
// clang-format on

}  // namespace

std::span<const vm::NativeReg> partitionNatives() { return kPartitionNatives; }

}  // namespace geovm::stdlib
