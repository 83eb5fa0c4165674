// The session: everything one geovm run works on, passed explicitly (no globals). It
// owns the option database, the VM (with its global variables, macros and natives), the
// ONELAB parameters, the geometry model, the mesh and the size fields, and refers to
// the Log. Its API (meshTo, save, mergeDataFile, the options) is what the driver, the
// REPL and the natives call to mesh, save and read; the work is done by the modules
// (mesh/mesh_model.h meshes, mesh/io/mesh_io.h writes and reads).
#pragma once
#include <functional>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/log.h"
#include "geometry/kernel_view.h"
#include "geometry/model.h"
#include "geometry/occ/kernel.h"
#include "mesh/fields/field.h"
#include "mesh/io/mesh_io.h"
#include "mesh/levelset/levelset.h"
#include "mesh/mesh_data.h"
#include "post/plugins/plugin.h"
#include "post/views/view.h"
#include "stdlib/options.h"
#include "stdlib/structs.h"
#include "vm/vm.h"

namespace geovm::stdlib {

// A ONELAB parameter (DefineConstant with options, DefineNumber, SetNumber...).
struct OnelabParam {
  vm::Value value;
  std::map<std::string, vm::Value> attributes;  // Name, Min, Max, Choices, ReadOnly...
};

// The native tables do not match vm/internal_natives.def: geovm was built with a
// renamed or missing native, or one of another arity (an internal error, found at
// start-up before any script runs). `problems` says what, one item each.
struct NativeTableError : std::runtime_error {
  explicit NativeTableError(std::vector<std::string> p);
  std::vector<std::string> problems;
};
// Logs the error as `Error   : ` lines (what it is, then one line per problem) and
// returns the exit status for it, 1.
int reportNativeTableError(const NativeTableError& e, Log& log);

class Session {
 public:
  explicit Session(Log& log);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  // The session of a VM (natives get the VM).
  static Session& of(vm::VM& vm) { return *static_cast<Session*>(vm.host()); }

  Log& log;
  Options options;
  vm::VM vm;
  std::map<std::string, OnelabParam> onelab;  // by ONELAB name ("var1", "Parameters/a")
  Structures structures;                      // Struct NS::S [..]
  // The variables -setnumber/-setstring defined (not options), with their values.
  std::vector<std::pair<std::string, vm::Value>> commandLineVariables;

  // The model's name, as Gmsh's: the base name, without extension, of the first file
  // opened (command line or Merge); it titles VTK files.
  std::string modelName;
  // Names the model after `path` when it has no name yet.
  void nameModelAfter(const std::string& path);

  bool allowSystemCall = false;  // -allow_system_call
  bool interactive = false;      // GetValue asks only in an interactive session
  std::mt19937 rng{0};           // Rand()

  // -setnumber/-setstring: an option when the name is one ("Mesh.Algorithm"), else a
  // variable defined before the scripts run (DefineConstant keeps it; a plain
  // assignment overwrites it with a warning).
  void setNumberFromCommandLine(const std::string& name, double v);
  void setStringFromCommandLine(const std::string& name, const std::string& v);
  // Gmsh's OpenProject (-open): clearModel, and the scripts' variables, macros and Struct
  // namespaces forgotten, but for the variables of -setnumber/-setstring, which get their
  // command-line values again.
  void openProject();

  // Readers of data files by extension (".msh", ".pos", ".step"...), used by Merge and
  // the command line; the mesh, post and CAD modules register theirs here.
  using Reader = std::function<void(Session&, const std::string& path)>;
  std::map<std::string, Reader> readers;
  // Merges a data file with its reader; without one, a "not supported yet" error.
  void mergeDataFile(const std::string& path);

  // Meshes the model up to `dim` (0 to 3), as `Mesh dim;` and the -N flags do, with the
  // options and size fields in effect (mesh/mesh_model.h), and sets the Mesh.Nb*
  // statistics. Throws ScriptError for what cannot be meshed. `countsLine`: the
  // "N nodes M elements" line of Gmsh's GenerateMesh (not printed by a batch -0, which
  // generates nothing in Gmsh).
  void meshTo(int dim, bool countsLine = true);
  // Refines the finished mesh as `RefineMesh;` and -refine do (Mesh.SubdivisionAlgorithm's
  // subdivision), or, with `barycentric`, as -barycentric_refine (mesh/high_order.h), then
  // renumbers it (Mesh.Renumber) and sets the Mesh.Nb* statistics, as Gmsh's refineMesh.
  void refineMesh(bool barycentric);
  // Partitions the mesh into `numPartitions` parts with the Mesh.Partition* and
  // Mesh.Metis* options (mesh/partition; stdlib/partition_natives.cpp), as gmsh's
  // PartitionMesh and -part do. Throws ScriptError, leaving the mesh as it was.
  void partitionMesh(int numPartitions);
  // -check's consistency checks of the mesh, as Gmsh's checkMeshCoherence (mesh/mesh_check.h):
  // their warnings and errors logged, the duplicate nodes listed in duplicate_nodes.pos.
  void checkMesh();
  // Writes the mesh (the model's entities alone when it was never meshed) to `path`, in
  // the format Mesh.Format selects (its extension for "auto") or with settings `w`.
  void save(const std::string& path);
  void save(const std::string& path, const mesh::WriteSettings& w);
  // Throws the error save() would give for `path` with the options in effect, when
  // geovm does not write that format or cannot write there (a missing folder, a
  // read-only file): the command line checks -format and -o so before any work.
  void checkWritable(const std::string& path) const;
  // The output file of a batch run without -o: `input` with the extension of the format
  // Mesh.Format selects (.msh for "auto").
  std::string defaultOutputPath(const std::string& input) const;
  // Forgets the model of both kernels (the built-in one takes the commands again), its
  // mesh, physical groups, attributes, colours and size fields, as Gmsh's new model (the
  // REPL's .reset, -open, -new, `Delete All;`); the views and variables stay.
  void clearModel();

  // --- The model, the mesh and what meshing reads.
  // What scripts attach to both kernels' entities by (dim, tag): mesh attributes,
  // physical groups and names, visibility (geometry/entity_tables.h).
  geo::EntityTables tables;
  // Colours given by `Color c {..}` by (dim, tag), for pictures (stdlib/print.h).
  std::map<std::pair<int, int>, uint32_t> entityColors;
  geo::Model model{tables};  // the built-in kernel's model (stdlib/geo_natives.cpp)
  mesh::Mesh mesh;           // entities and mesh (meshTo, save, mergeDataFile)
  geo::occ::Kernel occ;      // the OpenCASCADE kernel's entities (stdlib/occ_natives.cpp)
  // Both kernels' entities as one kernel, as Gmsh's model holds them (what the mesh
  // attribute commands check tags in: stdlib/model_binding.h attributeKernel).
  geo::KernelView kernels{model, occ};
  // The kernel holding the model's entities: the built-in one, or `kernels` once the
  // OpenCASCADE kernel has entities (so that OCCT is not loaded before it is used).
  geo::Kernel& entityKernel() { return occ.empty() ? static_cast<geo::Kernel&>(model) : kernels; }
  bool occFactory = false;  // SetFactory("OpenCASCADE") is in effect
  int meshedDim = -1;       // the dimension `mesh` was meshed to (-1: not meshed)
  // Mesh size fields as defined by scripts (stdlib/field_natives.cpp), compiled for
  // the meshers by the meshing pipeline (mesh/mesh_model.cpp).
  mesh::FieldDefinitions fields;
  int backgroundField = 0;               // Background Field = n (0: none)
  std::vector<int> boundaryLayerFields;  // BoundaryLayer Field = n
  mesh::LevelSets levelsets;             // Levelset X (t) = ... (stdlib/levelset_natives.cpp)
  // Post-processing views (stdlib/post_views.cpp): View[i] is views[i], whose options are
  // options' view i; the view a `View "name" {..}` is building.
  post::Views views;
  std::shared_ptr<post::ListData> buildingView;
  std::vector<uint32_t> defaultColorTable;  // View.ColorTable: the table of new views
  std::unique_ptr<Options::Hooks> viewOptionHooks;
  post::PluginState plugins;  // Plugin(Name).Option values (stdlib/post_natives.cpp)
};

// Registers every native table in the VM (stdlib/natives.cpp).
void registerAllNatives(vm::VM& vm);

}  // namespace geovm::stdlib
