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
  // as gmsh 4.8.4's GModel::partitionMesh: Mesh.NbPartitions set (switching METIS's
  // method, makeMeshOptionHooks), then the mesh partitioned
  options.setNumber("Mesh.NbPartitions", numPartitions);
  mesh::partition::Settings p = partitionSettings(*this);
  p.numPartitions = numPartitions;
  mesh::partition::partitionMesh(mesh, p, log);
  publishMeshCounts(*this);
}

namespace {

// Mesh.NbPartitions's side effect (see makeMeshOptionHooks); the rest to the next hooks.
class MeshOptionHooks : public Options::Hooks {
 public:
  MeshOptionHooks(Session& s, std::unique_ptr<Options::Hooks> next)
      : s_(s), next_(std::move(next)) {
    nbPartitions_ = s.options.find("Mesh.NbPartitions");
    metisAlgorithm_ = s.options.find("Mesh.MetisAlgorithm");
  }
  bool get(int id, int view, vm::Value& out) const override {
    return next_ && next_->get(id, view, out);
  }
  bool set(int id, int view, const vm::Value& v) override {
    if (id != nbPartitions_) return next_ && next_->set(id, view, v);
    const int n = std::max(0, int(vm::toNumber(v, "Mesh.NbPartitions")));
    s_.options.store(nbPartitions_, -1, double(n));
    s_.options.store(metisAlgorithm_, -1, n <= 8 ? 1. : 2.);
    return true;
  }

 private:
  Session& s_;
  std::unique_ptr<Options::Hooks> next_;
  int nbPartitions_ = -1, metisAlgorithm_ = -1;
};

using vm::Value;
using Args = std::span<Value>;

// `PartitionMesh N;`
Value PartitionMesh(vm::VM& vm, Args a) {
  CommandArgs c = decodeCommand(a);
  std::vector<double> v = c.operands.nums("PartitionMesh");
  if (v.size() != 1) throw ScriptError("PartitionMesh needs the number of partitions");
  Session::of(vm).partitionMesh(toInt(v[0], "PartitionMesh"));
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

std::unique_ptr<Options::Hooks> makeMeshOptionHooks(Session& s,
                                                    std::unique_ptr<Options::Hooks> next) {
  return std::make_unique<MeshOptionHooks>(s, std::move(next));
}

}  // namespace geovm::stdlib
