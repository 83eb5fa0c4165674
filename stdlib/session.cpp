// The session (see session.h).
#include "stdlib/session.h"

#include <fmt/format.h>

#include "common/atomic_file.h"
#include "common/paths.h"
#include "mesh/high_order.h"
#include "mesh/mesh_check.h"
#include "mesh/mesh_model.h"
#include "mesh/model_sync.h"
#include "stdlib/geo_unrolled.h"
#include "stdlib/model_binding.h"
#include "stdlib/natives.h"
#include "stdlib/option_settings.h"
#include "stdlib/post_binding.h"

namespace geovm::stdlib {
namespace {

// Merge "file.msh" / "file.stl" and mesh files on the command line: their mesh becomes
// discrete entities of the session's mesh, kept when the CAD model is synchronised.
void registerMeshReaders(Session& s) {
  auto read = [](Session& s, const std::string& path) {
    s.log.infof("Reading '{}'...", path);
    mesh::readMesh(s.mesh, path, [&s](const std::string& line) { s.log.info(line); });
    if (s.options.number("Mesh.PartitionConvertMsh2") != 0)  // MSH2 partition tags
      mesh::partition::partitionFromTags(s.mesh, partitionSettings(s), s.log);
    s.mesh.partitionTags().clear();
    if (extensionOf(path) == ".msh") mergeMshData(s, path);  // its views
    publishMeshCounts(s);  // Mesh.NbNodes ... of the merged mesh, for the script
    s.log.infof("Done reading '{}'", path);
  };
  for (const char* ext : {".msh", ".stl"}) s.readers[ext] = read;
  // .pos files that are not scripts: POS 1.x lists, or MSH data (a mesh and its views).
  s.readers[".pos"] = [](Session& s, const std::string& path) {
    s.log.infof("Reading '{}'...", path);
    mergePosData(s, path);
    s.log.infof("Done reading '{}'", path);
  };
}

}  // namespace

Session::Session(Log& l) : log(l), vm(l) {
  vm.setHost(this);
  vm.setOptions(&options);
  registerAllNatives(vm);
  registerMeshReaders(*this);
  registerOccReaders(*this);
  viewOptionHooks = makeMeshOptionHooks(*this, makeViewOptionHooks(*this));
  options.setHooks(viewOptionHooks.get());
  vm.setNameFallback(
      [](vm::VM& v, const std::string& name, vm::Value& out) { return structTag(v, name, out); });
}

void Session::setNumberFromCommandLine(const std::string& name, double v) {
  if (options.find(name) >= 0) {
    options.setNumber(name, v);
    return;
  }
  vm.define(name, v, true);
  commandLineVariables.emplace_back(name, vm::Value(v));
}

void Session::setStringFromCommandLine(const std::string& name, const std::string& v) {
  if (options.find(name) >= 0) {
    options.setString(name, v);
    return;
  }
  vm.define(name, vm::Value::makeStr(v), true);
  commandLineVariables.emplace_back(name, vm::Value::makeStr(v));
}

void Session::openProject() {
  clearModel();
  vm.deleteAllVariables();
  for (const auto& [name, v] : commandLineVariables) vm.define(name, v, true);
  vm.clearMacros();
  structures = Structures();
}

void Session::nameModelAfter(const std::string& path) {
  if (modelName.empty()) modelName = stemOf(path);
}

void Session::mergeDataFile(const std::string& path) {
  nameModelAfter(path);
  std::string ext = extensionOf(path);
  auto it = readers.find(ext);
  if (it == readers.end())
    throw ScriptError(fmt::format("Cannot merge '{}': the {} format is not supported yet", path,
                                  ext.empty() ? "(no extension)" : ext));
  it->second(*this, path);
  publishModelBox(*this);  // as Gmsh after merging a file (SetBoundingBox)
}

void Session::meshTo(int dim, bool countsLine) {
  mesh::MeshModelSettings settings = meshModelSettings(*this);
  applySurfaceEvaluation(*this);
  if (!occ.empty()) {   // the OpenCASCADE kernel's entities join the built-in ones
    occ.synchronize();  // its unbound sub-shapes get tags, as Gmsh's synchronisation
    settings.otherKernel = &occ;
  }
  publishModelBox(*this);  // as Gmsh's synchronisations before meshing
  mesh::meshModel(model, tables, mesh, settings, dim, meshedDim, log);
  setOccBoundaryLists(*this);
  if (countsLine) log.infof("{} nodes {} elements", mesh.numNodes(), mesh.numElements());
  publishMeshCounts(*this);
}

void Session::refineMesh(bool barycentric) {
  if (barycentric) {
    bool volumes = false;  // Gmsh: tetrahedra are split when the model has volumes
    for (const mesh::MeshEntity& e : mesh.entities()) volumes = volumes || e.dim == 3;
    mesh::barycentricRefine(mesh, volumes, log);
  } else {
    mesh::subdivideMesh(&entityKernel(), &tables.mesh, mesh,
                        int(options.number("Mesh.SubdivisionAlgorithm")),
                        options.number("Mesh.SecondOrderLinear") != 0, log);
  }
  renumberAfterChange(*this);
  publishMeshCounts(*this);
}

void Session::checkMesh() {
  const auto dup = mesh::checkMeshCoherence(mesh, options.number("Geometry.Tolerance"), log);
  if (dup.empty()) return;
  std::string pos = "View \"duplicate vertices\"{\n";
  for (const mesh::DuplicateNode& d : dup)
    pos += fmt::format("SP({:.16g},{:.16g},{:.16g}){{{}}};\n", d.xyz[0], d.xyz[1], d.xyz[2], d.tag);
  const std::string problem = writeFileAtomically("duplicate_nodes.pos", pos + "};\n");
  if (!problem.empty()) log.error(problem);
}

void Session::save(const std::string& path) { save(path, writeSettings(*this)); }

void Session::save(const std::string& path, const mesh::WriteSettings& w) {
  const std::string ext = extensionOf(path);
  if (ext == ".brep" || ext == ".step" || ext == ".stp") {  // the CAD model, not the mesh
    if (occ.empty())
      throw ScriptError(fmt::format(
          "Save \"{}\": exporting built-in kernel entities to {} is not implemented yet", path,
          ext == ".brep" ? "BREP" : "STEP"));
    log.infof("Writing '{}'...", path);
    occ.exportShapes(path);
    log.infof("Done writing '{}'", path);
    return;
  }
  if (ext == ".geo_unrolled") {  // the model as a script (stdlib/geo_unrolled.h)
    log.infof("Writing '{}'...", path);
    writeGeoUnrolled(*this, path, log);
    log.infof("Done writing '{}'", path);
    return;
  }
  // Never meshed: the entities (and physical groups) of both kernels' model.
  if (meshedDim < 0) syncModelEntities(*this);
  log.infof("Writing '{}'...", path);
  mesh::writeMesh(mesh, path, w);
  log.infof("Done writing '{}'", path);
  // the partition topology for GetDP beside a partitioned MSH file, as gmsh
  if (ext == ".msh" && mesh.numPartitions() > 0 &&
      options.number("Mesh.PartitionTopologyFile") != 0) {
    const std::string pro = mesh::partition::topologyFilePath(path);
    log.infof("Writing '{}'", pro);
    mesh::partition::writeTopologyFile(mesh, pro);
    log.infof("Done writing '{}'", pro);
  }
}

void Session::clearModel() {
  // Both kernels emptied in place (the model stays bound to `tables`, and `kernels`
  // to both), with what scripts attached to their entities; the built-in kernel takes
  // the commands again.
  occ.clear();
  occFactory = false;
  model.clear();  // and the session's tables: physical groups, attributes, visibility
  entityColors.clear();
  mesh.clear();
  meshedDim = -1;
  fields = mesh::FieldDefinitions();  // Gmsh's fields belong to its model
  backgroundField = 0;
  boundaryLayerFields.clear();
  levelsets = mesh::LevelSets();
}

void Session::checkWritable(const std::string& path) const {
  if (std::string why = writeProblem(path); !why.empty()) throw ScriptError(why);
  const std::string ext = extensionOf(path);
  if (ext == ".brep" || ext == ".step" || ext == ".stp" || ext == ".geo_unrolled")
    return;  // the CAD model
  mesh::checkWritable(path, writeSettings(*this));
}

std::string Session::defaultOutputPath(const std::string& input) const {
  const int f = writeSettings(*this).format;
  const mesh::Format format = f == int(mesh::Format::Auto) ? mesh::Format::Msh : mesh::Format(f);
  return input.substr(0, input.size() - extensionOf(input).size()) + "." + mesh::formatName(format);
}

}  // namespace geovm::stdlib
