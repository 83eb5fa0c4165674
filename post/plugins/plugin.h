// Post-processing plugins (Gmsh's `Plugin(Name).Option = value; Plugin(Name).Run;`):
// each plugin has number and string options with Gmsh 4.8.4's names and defaults and a
// function that runs it on the views. The options' values live in a PluginState (the
// session's); the views are reached through a PluginHost, so post/ needs no session.
#pragma once
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "mesh/mesh_data.h"
#include "post/views/list_data.h"
#include "post/views/view.h"

namespace geovm::post {

// What a plugin may do with the session's views.
class PluginHost {
 public:
  virtual ~PluginHost() = default;
  virtual int numViews() const = 0;
  virtual View& view(int index) = 0;
  // View `index`'s data as list data (mesh-based data converted on its mesh).
  virtual std::shared_ptr<const ListData> listData(int index) = 0;
  // Adds a finalized view (tag: the view's tag, or -1 for the next one); returns its index.
  virtual int addView(std::shared_ptr<ViewData> data, const std::string& fileName,
                      int tag = -1) = 0;
  // The session's mesh (what mesh-based views and NewView are on), and whether the
  // entity (dim, tag) is shown (Integrate's Visible).
  virtual const mesh::Mesh& mesh() = 0;
  virtual bool entityVisible(int dim, int tag) = 0;
  // Unpartitions the session's mesh; partitions it by the given (element tag, 1-based
  // part) pairs into numParts parts (Mesh.PartitionCreateTopology set to `topology` and
  // Mesh.ColorCarousel to 3, as Gmsh's SimplePartition).
  virtual void unpartitionMesh() = 0;
  virtual void partitionMesh(int numParts, const std::vector<std::pair<mesh::Tag, int>>& parts,
                             bool topology) = 0;
  // The session's mesh for the plugins that change it (Invisible, MeshSubEntities), and
  // the entity (dim, tag) shown again.
  virtual mesh::Mesh& editMesh() = 0;
  virtual void showEntity(int dim, int tag) = 0;
  // Sets the number option `View.<name>` of view `index` (IntervalsType, ...).
  virtual void setViewOption(int index, const std::string& name, double value) = 0;
  // The session's number option `name` (Mesh.RandomFactor3D, ...).
  virtual double optionNumber(const std::string& name) = 0;
  // The next value of the C library's rand() as Gmsh's calls see it (PluginState::rand).
  virtual int rand() = 0;
  virtual void info(const std::string& msg) = 0;
  virtual void warning(const std::string& msg) = 0;
  virtual void error(const std::string& msg) = 0;
};

struct NumberOption {
  const char* name;
  double def;
};
struct StringOption {
  const char* name;
  const char* def;
};

// Current option values of one plugin, in the order of its table.
struct PluginValues {
  std::vector<double> num;
  std::vector<std::string> str;
  double number(std::string_view name) const;
  // A number option used as an integer (a view index, a count, a flag): its value
  // truncated toward zero, as Gmsh's (int) cast; an error for a value that has no int
  // (not finite or beyond the int range), where the cast would be undefined.
  int integer(std::string_view name) const;
  const std::string& string(std::string_view name) const;
  const struct PluginSpec* spec = nullptr;
};

struct PluginSpec {
  const char* name;
  std::span<const NumberOption> numbers;
  std::span<const StringOption> strings;
  void (*run)(const PluginValues&, PluginHost&);
};

// The plugins geovm has, and the session's option values.
class PluginState {
 public:
  // Sets option `option` of plugin `plugin` (a number or a string, as the option is);
  // throws ScriptError naming the valid plugins or options.
  void set(const std::string& plugin, const std::string& option, double num);
  void set(const std::string& plugin, const std::string& option, const std::string& str);
  double number(const std::string& plugin, const std::string& option);
  // Runs the plugin (Gmsh's "Running Plugin(X)..." lines around it).
  void run(const std::string& plugin, PluginHost& host);
  // The session's sequence of glibc's rand() from its default seed 1, which Gmsh's
  // Tetrahedralize consumes (Gmsh reseeds it with Mesh.RandomSeed when it meshes, and its
  // meshers consume it: after meshing the sequences differ).
  int rand() { return rand_.next(); }

 private:
  PluginValues& values(const std::string& plugin);
  std::map<std::string, PluginValues> values_;
  // glibc's random() (TYPE_3: additive feedback r[i] = r[i-3] + r[i-31] on 34 words
  // seeded by a Lehmer generator, the first 310 outputs dropped, each output r >> 1).
  struct GlibcRand {
    unsigned r[34] = {};
    int i = -1;
    int next();
  } rand_;
};

// The view a plugin works on: `index`, or the last view when it is negative (Gmsh's
// GMSH_PostPlugin::getView); -1 after an error "View[i] does not exist".
int pluginView(PluginHost& host, int index);

// View `index` as list data; with `visible`, a mesh-based view without the elements of
// hidden entities (Gmsh's skipEntity).
std::shared_ptr<const ListData> shownListData(PluginHost& host, int index, bool visible);

// Plugin entry points (annotate.cpp, levelset.cpp, eval.cpp, integrate.cpp,
// new_view.cpp, warp.cpp, ...).
void runAnnotate(const PluginValues& v, PluginHost& host);
void runCutPlane(const PluginValues& v, PluginHost& host);
void runCutSphere(const PluginValues& v, PluginHost& host);
void runIsosurface(const PluginValues& v, PluginHost& host);
void runMathEval(const PluginValues& v, PluginHost& host);
void runModifyComponents(const PluginValues& v, PluginHost& host);
void runNewView(const PluginValues& v, PluginHost& host);
void runIntegrate(const PluginValues& v, PluginHost& host);
void runWarp(const PluginValues& v, PluginHost& host);
void runSkin(const PluginValues& v, PluginHost& host);
void runCutGrid(const PluginValues& v, PluginHost& host);
void runProbe(const PluginValues& v, PluginHost& host);
void runMinMax(const PluginValues& v, PluginHost& host);
void runTransform(const PluginValues& v, PluginHost& host);
void runSimplePartition(const PluginValues& v, PluginHost& host);
void runCutBox(const PluginValues& v, PluginHost& host);
void runCutParametric(const PluginValues& v, PluginHost& host);
void runExtractElements(const PluginValues& v, PluginHost& host);
void runMeshVolume(const PluginValues& v, PluginHost& host);
void runTriangulate(const PluginValues& v, PluginHost& host);
void runInvisible(const PluginValues& v, PluginHost& host);
void runMeshSubEntities(const PluginValues& v, PluginHost& host);
void runAnalyseMeshQuality(const PluginValues& v, PluginHost& host);

}  // namespace geovm::post
