// The session's views and their options (see post_binding.h).
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <set>

#include "common/atomic_file.h"
#include "common/paths.h"
#include "mesh/io/io_common.h"
#include "mesh/io/mesh_io.h"
#include "post/io/msh_data.h"
#include "post/io/pos_read.h"
#include "post/io/pos_write.h"
#include "post/views/combine.h"
#include "post/views/view_sampler.h"
#include "stdlib/option_settings.h"
#include "stdlib/post_binding.h"
#include "stdlib/session.h"

namespace geovm::stdlib {

namespace {

// The options of view i, just added: the defaults or a copy of view `from`'s.
void addViewOptions(Session& s, int i, int from) {
  if (from >= 0)
    s.options.addViewCopy(from);
  else
    s.options.addView();
  // As Gmsh: a new view's current time is 0 whatever the View.Time default.
  if (from < 0) s.options.store(s.options.find("View.Time"), i, 0.);
  s.views[i].colorTable = from >= 0 ? s.views[from].colorTable : s.defaultColorTable;
}

}  // namespace

void saveModelView(Session& s, const post::ModelData& d, const std::string& path);

int addView(Session& s, std::shared_ptr<post::ViewData> data, const std::string& fileName,
            int copyOptionsFrom, int tag) {
  int i = s.views.add(std::move(data), fileName, tag);
  addViewOptions(s, i, copyOptionsFrom);
  return i;
}

int aliasView(Session& s, int index, bool withOptions) {
  int i = s.views.alias(index);
  addViewOptions(s, i, withOptions ? index : -1);
  return i;
}

void removeView(Session& s, int index) {
  s.views.remove(index);
  s.options.removeView(index);
}

void combineViews(Session& s, bool timeSteps, int how) {
  struct Group {
    std::string label;
    std::vector<int> indices;
  };
  std::vector<Group> groups;
  int visible = s.options.find("View.Visible");
  for (int i = 0; i < s.views.size(); ++i) {
    if (how == 0 && s.options.stored(visible, i).num() == 0) continue;
    std::string label = how == 2 ? s.views[i].name() : how == 1 ? "all" : "visible";
    auto g = std::find_if(groups.begin(), groups.end(),
                          [&](const Group& x) { return x.label == label; });
    if (g == groups.end())
      groups.push_back({label, {i}});
    else
      g->indices.push_back(i);
  }
  std::set<int> removed;
  bool copy = s.options.number("PostProcessing.CombineCopyOptions") != 0;
  for (const Group& g : groups) {
    if (g.indices.size() < 2) continue;
    std::vector<const post::ListData*> data;
    std::vector<const post::ModelData*> models;
    for (int i : g.indices) {
      if (s.views[i].list()) data.push_back(s.views[i].list());
      if (s.views[i].model()) models.push_back(s.views[i].model());
    }
    if (models.size() == g.indices.size()) {  // mesh-based: time steps only, as Gmsh
      if (!timeSteps) {
        s.log.error("Combine space is not implemented for this type of data");
        continue;
      }
      auto out = post::combineModelTimeSteps(models, g.label, s.mesh);
      addView(s, out, out->name + ".msh", copy ? g.indices[0] : -1);
      removed.insert(g.indices.begin(), g.indices.end());
      continue;
    }
    if (data.size() != g.indices.size()) {
      s.log.error("Cannot combine hybrid list/mesh-based datasets");
      continue;
    }
    std::shared_ptr<post::ListData> out;
    try {
      out =
          timeSteps ? post::combineTimeSteps(data, g.label) : post::combineElements(data, g.label);
    } catch (const post::DataError& e) {
      s.log.error(e.what());
      continue;
    }
    addView(s, out, out->name + ".pos", copy ? g.indices[0] : -1);
    removed.insert(g.indices.begin(), g.indices.end());
  }
  if (s.options.number("PostProcessing.CombineRemoveOriginal") != 0)
    for (auto it = removed.rbegin(); it != removed.rend(); ++it) removeView(s, *it);
}

void saveView(Session& s, int index, const std::string& path, int format, bool append) {
  const post::View& v = s.views[index];
  std::string ext = extensionOf(path);
  if (v.model() && (format == 5 || (format == 10 && ext == ".msh"))) {
    saveModelView(s, *v.model(), path);
    return;
  }
  std::shared_ptr<const post::ListData> list;
  if (v.model()) {
    try {
      auto l = v.model()->toList(s.mesh);
      l->time.clear();  // Gmsh writes no TIME for mesh-based views
      list = l;
    } catch (const post::DataError& e) {
      throw ScriptError(fmt::format("Save View '{}': {}", path, e.what()));
    }
  } else {
    list = std::shared_ptr<const post::ListData>(v.data, v.list());
  }
  const post::ListData& d = *list;
  // Format 10 (automatic) goes by the extension, as Gmsh: .pos parsed, .stl STL, any
  // other text; .msh, .med and .x3d of list-based views are not written yet.
  if (format == 10) {
    if (ext == ".msh" || ext == ".med" || ext == ".x3d")
      throw ScriptError(
          fmt::format("Save View '{}': writing list-based views as {} files is not implemented yet",
                      path, ext));
    format = ext == ".pos" ? 2 : ext == ".stl" ? 3 : 4;
  }
  if (format == 3 || format == 4) {
    if (format == 4 && v.model())
      throw ScriptError(fmt::format(
          "Save View '{}': the text format of mesh-based views is not implemented yet", path));
    s.log.info(fmt::format("Writing '{}'...", path));
    std::string err = format == 3 ? post::writeStl(d, path) : post::writeTxt(d, path);
    if (!err.empty()) throw ScriptError(err);
    s.log.info(fmt::format("Done writing '{}'", path));
    return;
  }
  post::PosFormat f;
  if (format == 0 || format == 1 || format == 2) {
    f = format == 0   ? post::PosFormat::Ascii13
        : format == 1 ? post::PosFormat::Binary13
                      : post::PosFormat::Parsed;
  } else {
    static const char* const kNames[] = {"", "", "", "", "", "MSH", "MED", "X3D"};
    if (format < 5 || format > 7) throw ScriptError(fmt::format("Unknown view format {}", format));
    throw ScriptError(
        fmt::format("Save View: the {} view format is not implemented yet", kNames[format]));
  }
  s.log.info(fmt::format("Writing '{}'...", path));
  // As Gmsh: a mesh-based view always has (isoparametric) interpolation matrices, and
  // is written in the parsed format whatever the format asked.
  if (v.model()) {
    s.log.warning("Discarding interpolation matrices when saving in .pos format");
    if (f != post::PosFormat::Parsed)
      s.log.warning("Only parsed .pos files can be exported for this view type");
    f = post::PosFormat::Parsed;
  }
  std::string err = post::writePos(d, path, f, append);
  if (!err.empty()) throw ScriptError(err);
  s.log.info(fmt::format("Done writing '{}'", path));
}

namespace {

// View[i].X options that read or change the view's data.
class ViewHooks : public Options::Hooks {
 public:
  explicit ViewHooks(Session& s) : s_(s) {
    const Options& o = s.options;
    nbViews_ = o.find("PostProcessing.NbViews");
    name_ = o.find("View.Name");
    fileName_ = o.find("View.FileName");
    min_ = o.find("View.Min");
    max_ = o.find("View.Max");
    minVisible_ = o.find("View.MinVisible");
    maxVisible_ = o.find("View.MaxVisible");
    nbTimeStep_ = o.find("View.NbTimeStep");
    timeStep_ = o.find("View.TimeStep");
    time_ = o.find("View.Time");
    const char* const kBox[6] = {"View.MinX", "View.MinY", "View.MinZ",
                                 "View.MaxX", "View.MaxY", "View.MaxZ"};
    for (int k = 0; k < 6; ++k) box_[k] = o.find(kBox[k]);
    lo_ = std::min(
        {name_, fileName_, min_, max_, minVisible_, maxVisible_, nbTimeStep_, timeStep_, time_});
    hi_ = std::max(
        {name_, fileName_, min_, max_, minVisible_, maxVisible_, nbTimeStep_, timeStep_, time_});
    for (int b : box_) lo_ = std::min(lo_, b), hi_ = std::max(hi_, b);
  }

  bool get(int id, int view, vm::Value& out) const override {
    if (id == nbViews_) {
      out = double(s_.views.size());
      return true;
    }
    if (view < 0 || view >= s_.views.size() || id < lo_ || id > hi_) return false;
    const post::View& v = s_.views[view];
    const post::ViewData& d = *v.data;
    if (id == name_) {
      out = vm::Value::makeStr(d.name);
    } else if (id == fileName_) {
      out = vm::Value::makeStr(v.fileName);
    } else if (id == min_ || id == max_) {
      out = id == min_ ? d.min : d.max;
    } else if (id == minVisible_ || id == maxVisible_) {
      size_t ts = size_t(s_.options.stored(timeStep_, view).num());
      bool step = ts < d.stepMin.size();
      out = id == minVisible_ ? (step ? d.stepMin[ts] : d.min) : (step ? d.stepMax[ts] : d.max);
    } else if (id == nbTimeStep_) {
      out = double(d.numTimeSteps);
    } else {
      for (int k = 0; k < 6; ++k)
        if (id == box_[k]) {
          out = k < 3 ? d.bbox.min[k] : d.bbox.max[k - 3];
          return true;
        }
      return false;
    }
    return true;
  }

  bool set(int id, int view, const vm::Value& val) override {
    if (id == nbViews_) return true;  // read-only
    if (view < 0 || view >= s_.views.size() || id < lo_ || id > hi_) return false;
    post::ViewData& d = *s_.views[view].data;
    if (id == name_) {
      d.name = vm::toString(val, "View.Name");
    } else if (id == fileName_) {
      s_.views[view].fileName = vm::toString(val, "View.FileName");
    } else if (id == timeStep_) {
      setTimeStep(view, int(vm::toNumber(val, "View.TimeStep")));
    } else if (id == time_) {
      // The step whose time is closest (a negative time changes nothing).
      double t = vm::toNumber(val, "View.Time");
      if (t < 0) return true;
      int best = 0;
      double dmin = std::numeric_limits<double>::max();
      for (int i = 0; i < d.numTimeSteps; ++i) {
        double dt = std::abs(d.time[size_t(i)] - t);
        if (dt < dmin) best = i, dmin = dt;
      }
      setTimeStep(view, best);
    } else if (id != min_ && id != max_ && id != minVisible_ && id != maxVisible_ &&
               id != nbTimeStep_) {
      return std::find(std::begin(box_), std::end(box_), id) != std::end(box_);  // read-only
    }
    return true;
  }

 private:
  // As Gmsh: past the last step wraps to 0, below 0 to the last; Time follows.
  void setTimeStep(int view, int ts) {
    const post::ViewData& d = *s_.views[view].data;
    if (ts > d.numTimeSteps - 1)
      ts = 0;
    else if (ts < 0)
      ts = d.numTimeSteps - 1;
    s_.options.store(timeStep_, view, double(ts));
    s_.options.store(time_, view, ts >= 0 && size_t(ts) < d.time.size() ? d.time[size_t(ts)] : 0.);
  }

  Session& s_;
  int nbViews_, name_, fileName_, min_, max_, minVisible_, maxVisible_, nbTimeStep_, timeStep_,
      time_;
  int box_[6];
  int lo_, hi_;
};

}  // namespace

std::unique_ptr<Options::Hooks> makeViewOptionHooks(Session& s) {
  return std::make_unique<ViewHooks>(s);
}

}  // namespace geovm::stdlib

namespace geovm::stdlib {

namespace {

// Gmsh's PView::getViewByName: the last view of that name lacking the step (or the
// partition of the step); a list-based view of the name ends the search with none.
post::ModelData* viewForBlock(Session& s, const post::MshDataBlock& b) {
  for (int i = s.views.size() - 1; i >= 0; --i) {
    const post::View& v = s.views[i];
    if (v.name() != b.name) continue;
    post::ModelData* m = v.model();
    if (!m) return nullptr;
    if (!m->hasStep(b.stepIndex) || !m->hasPartition(b.stepIndex, b.partition)) return m;
  }
  return nullptr;
}

}  // namespace

void mergeMshData(Session& s, const std::string& path) {
  mesh::io::MappedFile file(path);
  if (!post::hasMshData(file.text())) return;
  if (s.mesh.numNodes() == 0 && s.mesh.numElements() == 0)
    throw ScriptError(fmt::format(
        "Cannot merge the views of '{}': the model is empty (load a mesh before the data)", path));
  post::MshData data = post::readMshData(path, file.text());
  std::vector<post::ModelData*> touched;
  for (post::MshDataBlock& b : data.blocks) {
    post::ModelData* m = viewForBlock(s, b);
    if (!m) {
      auto d = std::make_shared<post::ModelData>(b.kind);
      d->name = b.name;
      m = d.get();
      addView(s, d, path, -1);
    }
    if (!b.schemeName.empty()) {
      auto it = data.schemes.find(b.schemeName);
      if (it == data.schemes.end())
        s.log.error(fmt::format("Could not find interpolation scheme '{}'", b.schemeName));
      else
        m->schemeName = b.schemeName, m->scheme = it->second;
    }
    m->addToStep(b.stepIndex, std::move(b.step), b.partition);
    if (std::find(touched.begin(), touched.end(), m) == touched.end()) touched.push_back(m);
  }
  for (post::ModelData* m : touched) m->finalize(s.mesh);
}

void mergePosData(Session& s, const std::string& path) {
  std::vector<std::shared_ptr<post::ListData>> views;
  {
    mesh::io::MappedFile file(path);
    std::string_view t = file.text();
    size_t b = t.find_first_not_of(" \t\r\n");
    if (b != std::string_view::npos && t.substr(b, 11) == "$MeshFormat") {
      mesh::readMsh(s.mesh, path, [&s](const std::string& line) { s.log.info(line); });
      mergeMshData(s, path);
      return;
    }
    if (!post::isPos1File(t))
      throw ScriptError(SourceLoc{path, 1, 1},
                        "expected a view ('View \"name\" {...}'), '$PostFormat' or '$MeshFormat'");
    views = post::readPos1(path, t);
  }
  for (auto& v : views) addView(s, std::move(v), path, -1);
}

void saveModelView(Session& s, const post::ModelData& d, const std::string& path) {
  mesh::WriteSettings w = writeSettings(s);
  bool saveMesh = s.options.number("PostProcessing.SaveMesh") != 0;
  s.log.infof("Writing '{}'...", path);
  if (saveMesh) {
    w.format = int(mesh::Format::Msh);
    mesh::writeMesh(s.mesh, path, w);
  }
  AtomicFile out;
  if (!out.open(path, saveMesh)) throw ScriptError(out.error());
  if (!saveMesh) {
    out.write(fmt::format("$MeshFormat\n{} {} 8\n", w.mshVersion, w.binary ? 1 : 0));
    if (w.binary) {
      int one = 1;
      out.write(&one, sizeof one);
      out.write("\n");
    }
    out.write("$EndMeshFormat\n");
  }
  out.write(post::mshDataText(d, w.binary));
  if (!out.commit()) throw ScriptError(out.error());
  s.log.infof("Done writing '{}'", path);
}

}  // namespace geovm::stdlib

namespace geovm::stdlib {

mesh::ViewSamplers viewSamplers(const Session& s) {
  return [&s](int index, int tag, std::string& error) -> std::shared_ptr<const mesh::ViewSampler> {
    int found = -1;
    for (int i = 0; i < s.views.size() && tag >= 0; ++i)
      if (s.views[i].tag == tag) found = i;
    if (found < 0) {
      if (index < 0 || index >= s.views.size()) {
        error = fmt::format("View[{}] does not exist", index);
        return nullptr;
      }
      found = index;
    }
    const post::View& v = s.views[found];
    if (!v.list()) {
      error =
          "Cannot use view based on current mesh for background mesh: you might want to use a "
          "list-based view (.pos file) instead";
      return nullptr;
    }
    try {
      return post::makeViewSampler(std::shared_ptr<const post::ListData>(v.data, v.list()));
    } catch (const post::DataError& e) {
      error = e.what();
      return nullptr;
    }
  };
}

}  // namespace geovm::stdlib
