// The post-processing binding: the natives that build parsed views (post.ViewBegin ...
// post.ViewEnd, see lang/compile_views.cpp), the view commands (Delete View, Alias View,
// AliasWithOptions View, CopyOptions View, Combine, Save View) and the option hooks
// through which View[i].Name, Min, Max, NbTimeStep, TimeStep, Time... and
// PostProcessing.NbViews read and change the views. The only place that turns VM
// values into post/ calls.
#include <fmt/format.h>

#include <map>

#include "mesh/partition/partition.h"
#include "post/io/pos_text.h"
#include "post/io/pos_write.h"
#include "post/views/combine.h"
#include "stdlib/command_args.h"
#include "stdlib/natives.h"
#include "stdlib/option_settings.h"
#include "stdlib/post_binding.h"
#include "stdlib/session.h"

namespace geovm::stdlib {

namespace {

using vm::Value;
using Args = std::span<Value>;

post::ListData& building(Session& s) {
  if (!s.buildingView) throw ScriptError("Internal error: view data outside a View definition");
  return *s.buildingView;
}

// Every number of `vals` (lists flattened); strings are an error naming `what`.
std::vector<double> numbersOf(std::span<const Value> vals, const char* what) {
  std::vector<double> out;
  out.reserve(vals.size());
  for (const Value& v : vals) {
    if (v.isNum())
      out.push_back(v.num());
    else if (v.isNumList())
      out.insert(out.end(), v.numList().begin(), v.numList().end());
    else
      throw ScriptError(fmt::format("{} takes numbers, not a string", what));
  }
  return out;
}

Value ViewBegin(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  s.buildingView = std::make_shared<post::ListData>();
  s.buildingView->name = argStr(a, 0, "View");
  return {};
}

// Throws the error of a plain body starting at (line, col) of `file`, located in it.
[[noreturn]] void bodyError(const post::TextError& e, const std::string& file, int line, int col) {
  if (e.newlines)
    line += int(e.newlines), col = 1 + int(e.column);
  else
    col += int(e.column);
  throw ScriptError(SourceLoc{file, line, col}, e.what());
}

// post.ViewData(text, file, line, column): a plain body; errors point into it.
Value ViewData(vm::VM& vm, Args a) {
  const std::string& text = a[0].str();
  try {
    post::readPlainBody(text, building(Session::of(vm)));
  } catch (post::TextError& e) {
    e.locate(text);
    bodyError(e, a[1].str(), int(a[2].num()), int(a[3].num()));
  }
  return {};
}

// post.ViewDataFile(file, offset, length, file size, line, column, once): a plain body
// of a file, decoded once (outside loops) from the text the script was parsed from when
// the runner handed it over with the chunk, else from the file mapped in memory.
Value ViewDataFile(vm::VM& vm, Args a) {
  const std::string& file = a[0].str();
  size_t offset = size_t(a[1].num()), length = size_t(a[2].num());
  uint64_t size = uint64_t(a[3].num());
  std::string_view text = vm.currentText();
  try {
    if (a[6].num() != 0 && !text.empty() && text.size() == size)
      post::readPlainBodyOnce(text, offset, length, building(Session::of(vm)));
    else
      post::readPlainBodyFile(file, offset, length, size, building(Session::of(vm)));
  } catch (const post::TextError& e) {
    bodyError(e, file, int(a[4].num()), int(a[5].num()));
  } catch (const std::runtime_error& e) {
    throw ScriptError(e.what());
  }
  return {};
}

// post.ViewItem(type, number of coordinates, coordinates..., values...)
Value ViewItem(vm::VM& vm, Args a) {
  post::ListData& d = building(Session::of(vm));
  std::string type = a[0].str();
  size_t nc = size_t(a[1].num());
  std::span<const Value> coords = a.subspan(2, nc), values = a.subspan(2 + nc);
  try {
    if (type == "T2" || type == "T3") {
      std::vector<std::string> strings;
      for (const Value& v : values) {
        if (v.isStr())
          strings.push_back(v.str());
        else if (v.isStrList())
          strings.insert(strings.end(), v.strList().begin(), v.strList().end());
        else
          throw ScriptError(fmt::format("{} takes strings", type));
      }
      d.addText(type == "T2" ? 2 : 3, numbersOf(coords, type.c_str()), strings);
      return {};
    }
    bool order2;
    int list = post::findList(type, order2);
    if (list < 0) throw ScriptError(fmt::format("Unknown element type '{}'", type));
    d.addElement(list, order2, numbersOf(coords, type.c_str()), numbersOf(values, type.c_str()));
  } catch (const post::DataError& e) {
    throw ScriptError(e.what());
  }
  return {};
}

Value ViewTime(vm::VM& vm, Args a) {
  std::vector<double> t = numbersOf(a, "TIME");
  post::ListData& d = building(Session::of(vm));
  d.time.insert(d.time.end(), t.begin(), t.end());
  return {};
}

// post.ViewInterpolation(rows, row..., rows, row...): one matrix after the other.
Value ViewInterpolation(vm::VM& vm, Args a) {
  std::vector<post::ListData::Matrix> ms;
  for (size_t i = 0; i < a.size();) {
    post::ListData::Matrix m;
    m.rows = int(a[i++].num());
    for (int r = 0; r < m.rows; ++r) {
      std::vector<double> row = numbersOf(a.subspan(i++, 1), "INTERPOLATION_SCHEME");
      if (r == 0) m.cols = int(row.size());
      if (int(row.size()) != m.cols)
        throw ScriptError("INTERPOLATION_SCHEME: rows of different lengths");
      m.v.insert(m.v.end(), row.begin(), row.end());
    }
    ms.push_back(std::move(m));
  }
  try {
    building(Session::of(vm)).setInterpolation(std::move(ms));
  } catch (const post::DataError& e) {
    throw ScriptError(e.what());
  }
  return {};
}

Value ViewEnd(vm::VM& vm, Args) {
  Session& s = Session::of(vm);
  std::shared_ptr<post::ListData> d = std::move(s.buildingView);
  try {
    d->finalize();
  } catch (const post::DataError& e) {
    throw ScriptError(e.what());
  }
  addView(s, std::move(d), vm.currentFile(), -1);
  return {};
}

int viewIndex(const Session& s, double v, const char* cmd) {
  int i = int(v);
  if (i < 0 || i >= s.views.size()) throw ScriptError(fmt::format("{}: unknown view {}", cmd, i));
  return i;
}

Value DeleteView(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  removeView(s, viewIndex(s, c.tags.nums("Delete View").at(0), "Delete View"));
  return {};
}

// Delete Empty Views; the views without data go (list-based: no element and no text;
// mesh-based: no step with values), last first, as Gmsh.
Value DeleteEmptyViews(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  decodeCommand(a);
  for (int i = s.views.size() - 1; i >= 0; --i) {
    const post::View& v = s.views[i];
    bool empty = true;
    if (const post::ListData* l = v.list())
      empty = l->numElements() == 0 && l->text2d.count == 0 && l->text3d.count == 0;
    else if (const post::ModelData* m = v.model())
      for (size_t k = 0; k < m->steps.size() && empty; ++k) empty = !m->hasStep(int(k));
    if (empty) removeView(s, i);
  }
  return {};
}

Value AliasView(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  bool withOptions = c.phrase == "AliasWithOptions View";
  int i = viewIndex(s, c.tags.nums("Alias View").at(0), "Alias View");
  aliasView(s, i, withOptions);
  return {};
}

Value CopyOptionsView(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  std::vector<double> t = c.tags.nums("CopyOptions View");
  if (t.size() != 2) throw ScriptError("CopyOptions View takes [from, to]");
  s.options.copyViewOptions(viewIndex(s, t[0], "CopyOptions View"),
                            viewIndex(s, t[1], "CopyOptions View"));
  return {};
}

// Combine ElementsFromAllViews | ElementsFromVisibleViews | ElementsByViewName |
// TimeStepsFromAllViews | TimeStepsFromVisibleViews | TimeStepsByViewName | Views |
// TimeSteps.
Value Combine(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  static const std::map<std::string_view, std::pair<bool, int>> kHow = {
      {"ElementsFromAllViews", {false, 1}},
      {"ElementsFromVisibleViews", {false, 0}},
      {"ElementsByViewName", {false, 2}},
      {"TimeStepsFromAllViews", {true, 1}},
      {"TimeStepsFromVisibleViews", {true, 0}},
      {"TimeStepsByViewName", {true, 2}},
      {"Views", {false, 1}},
      {"TimeSteps", {true, 2}}};
  std::string_view what = c.word;
  if (what.empty() && c.operands.size() == 1 && c.operands.item(0).isStr())
    what = c.operands.item(0).str();
  auto it = kHow.find(what);
  if (it == kHow.end())
    throw ScriptError(fmt::format(
        "Unknown 'Combine' command '{}' (ElementsFromAllViews, ElementsFromVisibleViews, "
        "ElementsByViewName, TimeStepsFromAllViews, TimeStepsFromVisibleViews, "
        "TimeStepsByViewName, Views, TimeSteps)",
        what));
  auto [time, how] = it->second;
  combineViews(s, time, how);
  return {};
}

// Save View[i] "file": in PostProcessing.Format (10: by the file's extension).
Value SaveView(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  int i = viewIndex(s, c.tags.nums("Save View").at(0), "Save View");
  if (c.operands.size() != 1 || !c.operands.item(0).isStr())
    throw ScriptError("Save View needs a file name");
  std::string path = vm.scriptPath(c.operands.item(0).str(), "Save View");
  saveView(s, i, path, int(s.options.number("PostProcessing.Format")));
  return {};
}

// post.ColorTable(view or -1, color...): names or {r, g, b[, a]}; at most 255 colors.
Value ColorTable(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  int view = int(argNum(a, 0, "ColorTable"));
  std::vector<uint32_t> table;
  for (const Value& c : a.subspan(1)) {
    uint32_t packed = 0;
    if (c.isStr()) {
      if (!findColorName(c.str(), packed))
        throw ScriptError(fmt::format("Unknown color '{}'", c.str()));
    } else if (c.isNumList() && (c.numList().size() == 3 || c.numList().size() == 4)) {
      const auto& l = c.numList();
      packed = packColor(int(l[0]), int(l[1]), int(l[2]), l.size() == 4 ? int(l[3]) : 255);
    } else {
      throw ScriptError("A color table entry is a color name or {r, g, b[, a]}");
    }
    table.push_back(packed);
  }
  if (table.size() > 255)
    throw ScriptError(fmt::format("Too many ({}>255) colors in a ColorTable", table.size()));
  if (view < 0)
    s.defaultColorTable = std::move(table);
  else
    s.views[viewIndex(s, view, "ColorTable")].colorTable = std::move(table);
  return {};
}

// The session as seen by the plugins.
class SessionPluginHost : public post::PluginHost {
 public:
  explicit SessionPluginHost(Session& s) : s_(s) {}
  int numViews() const override { return s_.views.size(); }
  post::View& view(int i) override { return s_.views[i]; }
  std::shared_ptr<const post::ListData> listData(int i) override {
    const post::View& v = s_.views[i];
    if (v.list()) return std::shared_ptr<const post::ListData>(v.data, v.list());
    try {
      return v.model()->toList(s_.mesh);
    } catch (const post::DataError& e) {
      throw ScriptError(e.what());
    }
  }
  int addView(std::shared_ptr<post::ViewData> d, const std::string& fileName, int tag) override {
    return stdlib::addView(s_, std::move(d), fileName, -1, tag);
  }
  const mesh::Mesh& mesh() override { return s_.mesh; }
  bool entityVisible(int dim, int tag) override { return !s_.tables.visibility.hidden(dim, tag); }
  void unpartitionMesh() override {
    mesh::partition::unpartitionMesh(s_.mesh);
    publishMeshCounts(s_);
  }
  void partitionMesh(int numParts, const std::vector<std::pair<mesh::Tag, int>>& parts,
                     bool topology) override {
    s_.options.setNumber("Mesh.PartitionCreateTopology", topology ? 1 : 0);
    mesh::partition::Settings p = partitionSettings(s_);
    p.numPartitions = numParts;
    mesh::partition::partitionWithParts(s_.mesh, p, parts, s_.log);
    s_.options.setNumber("Mesh.ColorCarousel", 3);
    publishMeshCounts(s_);
  }
  mesh::Mesh& editMesh() override { return s_.mesh; }
  void showEntity(int dim, int tag) override { s_.tables.visibility.set({{dim, tag}}, true); }
  void setViewOption(int index, const std::string& name, double value) override {
    s_.options.store(s_.options.find("View." + name), index, value);
  }
  double optionNumber(const std::string& name) override { return s_.options.number(name); }
  int rand() override { return s_.plugins.rand(); }
  void info(const std::string& m) override { s_.log.info(m); }
  void warning(const std::string& m) override { s_.log.warning(m); }
  void error(const std::string& m) override { s_.log.error(m); }

 private:
  Session& s_;
};

// post.PluginOption(plugin, option, op, value): op as the compiler's assignOp (0 '=',
// then '+=', '-=', '*=', '/=').
Value PluginOption(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  const std::string& plugin = vm::toString(a[0], "Plugin");
  const std::string& option = vm::toString(a[1], "Plugin");
  int op = int(vm::toNumber(a[2], "Plugin"));
  if (a[3].isStr()) {
    if (op != 0)
      throw ScriptError(fmt::format("Plugin({}).{}: a string takes only '='", plugin, option));
    s.plugins.set(plugin, option, a[3].str());
    return {};
  }
  double v = vm::toNumber(a[3], "Plugin");
  if (op != 0) {
    double cur = s.plugins.number(plugin, option);
    v = op == 1 ? cur + v : op == 2 ? cur - v : op == 3 ? cur * v : cur / v;
  }
  s.plugins.set(plugin, option, v);
  return {};
}

// Plugin(Name).Run;
Value PluginRun(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  SessionPluginHost host(s);
  s.plugins.run(std::string(c.word), host);
  publishMeshCounts(s);  // Invisible, MeshSubEntities change the mesh
  return {};
}

// Background Mesh View[i]: as Gmsh, a new PostView field on view i (its tag one more
// than the largest field tag) becomes the background field.
Value BackgroundMeshView(vm::VM& vm, Args a) {
  Session& s = Session::of(vm);
  CommandArgs c = decodeCommand(a);
  int view = viewIndex(s, c.tags.nums("Background Mesh View").at(0), "Background Mesh View");
  int tag = s.fields.empty() ? 1 : s.fields.rbegin()->first + 1;
  mesh::FieldDefinition def;
  def.type = mesh::findFieldType("PostView");
  def.set("ViewIndex", double(view), tag);
  s.fields[tag] = std::move(def);
  s.backgroundField = tag;
  return {};
}

constexpr vm::NativeReg kPostNatives[] = {
    {"post.Background Mesh View", 1, -1, BackgroundMeshView},
    {"post.PluginOption", 4, 4, PluginOption},
    {"post.Plugin Run", 1, -1, PluginRun},
    {"post.ColorTable", 1, -1, ColorTable},
    {"post.ViewBegin", 1, 1, ViewBegin},
    {"post.ViewData", 4, 4, ViewData},
    {"post.ViewDataFile", 7, 7, ViewDataFile},
    {"post.ViewItem", 2, -1, ViewItem},
    {"post.ViewTime", 0, -1, ViewTime},
    {"post.ViewInterpolation", 0, -1, ViewInterpolation},
    {"post.ViewEnd", 0, 0, ViewEnd},
    {"post.Delete View", 1, -1, DeleteView},
    {"post.Delete Empty Views", 1, -1, DeleteEmptyViews},
    {"post.Alias View", 1, -1, AliasView},
    {"post.AliasWithOptions View", 1, -1, AliasView},
    {"post.CopyOptions View", 1, -1, CopyOptionsView},
    {"post.Combine", 1, -1, Combine},
    {"post.Save View", 1, -1, SaveView},
};

}  // namespace

std::span<const vm::NativeReg> postNatives() { return kPostNatives; }

}  // namespace geovm::stdlib
