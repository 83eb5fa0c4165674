// The session's views and their options (see post_binding.h).
#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <set>

#include "common/paths.h"
#include "post/io/pos_write.h"
#include "post/views/combine.h"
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

int addView(Session& s, std::shared_ptr<post::ListData> data, const std::string& fileName,
            int copyOptionsFrom) {
  int i = s.views.add(std::move(data), fileName);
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
    for (int i : g.indices) data.push_back(s.views[i].data.get());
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

void saveView(Session& s, int index, const std::string& path, int format) {
  const post::ListData& d = *s.views[index].data;
  post::PosFormat f;
  if (format == 10) {
    std::string ext = extensionOf(path);
    if (ext != ".pos")
      throw ScriptError(
          fmt::format("Save View '{}': writing views as {} files is not implemented yet (use .pos)",
                      path, ext.empty() ? "extension-less" : ext));
    f = post::PosFormat::Parsed;
  } else if (format == 0 || format == 1 || format == 2) {
    f = format == 0   ? post::PosFormat::Ascii13
        : format == 1 ? post::PosFormat::Binary13
                      : post::PosFormat::Parsed;
  } else {
    static const char* const kNames[] = {"", "", "", "STL", "text", "MSH", "MED", "X3D"};
    if (format < 3 || format > 7) throw ScriptError(fmt::format("Unknown view format {}", format));
    throw ScriptError(
        fmt::format("Save View: the {} view format is not implemented yet", kNames[format]));
  }
  std::string err = post::writePos(d, path, f, false);
  if (!err.empty()) throw ScriptError(err);
  s.log.info(fmt::format("Writing '{}'...", path));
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
    const post::ListData& d = *v.data;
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
    post::ListData& d = *s_.views[view].data;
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
    const post::ListData& d = *s_.views[view].data;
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
