// The option database (see options.h), filled from the generated option table.
#include "stdlib/options.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "common/suggest.h"
#include "stdlib/integer_options.h"

namespace geovm::stdlib {
namespace {

const OptionDef kOptionTable[] = {
#include "stdlib/options_table.inc"
};

struct ColorName {
  const char* name;  // lower case
  uint32_t packed;
};
const ColorName kColors[] = {
#include "stdlib/colors_table.inc"
};

// Older names Gmsh still accepts for renamed options.
constexpr std::pair<const char*, const char*> kAliases[] = {
    {"Mesh.CharacteristicLengthFactor", "Mesh.MeshSizeFactor"},
    {"Mesh.CharacteristicLengthMin", "Mesh.MeshSizeMin"},
    {"Mesh.CharacteristicLengthMax", "Mesh.MeshSizeMax"},
    {"Mesh.CharacteristicLengthFromPoints", "Mesh.MeshSizeFromPoints"},
    {"Mesh.CharacteristicLengthFromCurvature", "Mesh.MeshSizeFromCurvature"},
    {"Mesh.CharacteristicLengthExtendFromBoundary", "Mesh.MeshSizeExtendFromBoundary"},
    {"Mesh.CharacteristicLengthFromParametricPoints", "Mesh.MeshSizeFromParametricPoints"},
    {"Mesh.MinimumCurvePoints", "Mesh.MinimumCurveNodes"},
    {"Mesh.MinimumCirclePoints", "Mesh.MinimumCircleNodes"},
    {"Mesh.Points", "Mesh.Nodes"},
    {"Mesh.PointNumbers", "Mesh.NodeLabels"},
    {"Mesh.PointSize", "Mesh.NodeSize"},
    {"Mesh.PointType", "Mesh.NodeType"},
    {"Mesh.LineNumbers", "Mesh.LineLabels"},
    {"Mesh.SurfaceNumbers", "Mesh.SurfaceLabels"},
    {"Mesh.VolumeNumbers", "Mesh.VolumeLabels"},
    {"Mesh.Color.Points", "Mesh.Color.Nodes"},
    {"Mesh.Color.PointsSup", "Mesh.Color.NodesSup"},
    {"Geometry.Lines", "Geometry.Curves"},
    {"Geometry.LineNumbers", "Geometry.CurveLabels"},
    {"Geometry.LineWidth", "Geometry.CurveWidth"},
    {"Geometry.LineType", "Geometry.CurveType"},
    {"Geometry.CurveNumbers", "Geometry.CurveLabels"},
    {"Geometry.PointNumbers", "Geometry.PointLabels"},
    {"Geometry.SurfaceNumbers", "Geometry.SurfaceLabels"},
    {"Geometry.VolumeNumbers", "Geometry.VolumeLabels"},
    {"Geometry.Color.Lines", "Geometry.Color.Curves"},
    {"Geometry.LineSelectWidth", "Geometry.CurveSelectWidth"},
    {"Geometry.DoubleClickedLineCommand", "Geometry.DoubleClickedCurveCommand"},
    {"Mesh.BoundaryLayerFanPoints", "Mesh.BoundaryLayerFanElements"},
    {"Mesh.CompoundCharacteristicLengthFactor", "Mesh.CompoundMeshSizeFactor"},
};

// Two current names of one value in Gmsh 4.8.4 (both in its option list, one setting):
// the first reads and writes the second.
constexpr std::pair<const char*, const char*> kSameValue[] = {
    {"Mesh.MinimumElementsPerTwoPi", "Mesh.MeshSizeFromCurvature"},
};

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = char(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

[[noreturn]] void fail(const std::string& msg) { throw ScriptError(msg); }

}  // namespace

uint32_t packColor(int r, int g, int b, int a) {
  auto c = [](int x) { return uint32_t(std::clamp(x, 0, 255)); };
  return c(r) | c(g) << 8 | c(b) << 16 | c(a) << 24;
}

bool findColorName(std::string_view name, uint32_t& packed) {
  std::string l = lower(name);
  for (const auto& c : kColors)
    if (l == c.name) {
      packed = c.packed;
      return true;
    }
  return false;
}

Options::Options() : defs_(kOptionTable) {
  // The table is sorted by name: the View.* options are one range.
  auto isView = [](const OptionDef& d) { return std::string_view(d.name).starts_with("View."); };
  auto b = std::find_if(defs_.begin(), defs_.end(), isView);
  auto e = std::find_if_not(b, defs_.end(), isView);
  viewBegin_ = int(b - defs_.begin());
  viewEnd_ = int(e - defs_.begin());
  resetToDefaults();
}

Options::Values Options::viewDefaults() const {
  Values v;
  v.numbers.assign(values_.numbers.begin() + viewBegin_, values_.numbers.begin() + viewEnd_);
  v.strings.assign(values_.strings.begin() + viewBegin_, values_.strings.begin() + viewEnd_);
  return v;
}

void Options::resetToDefaults() {
  values_.numbers.assign(defs_.size(), 0);
  values_.strings.assign(defs_.size(), "");
  for (size_t i = 0; i < defs_.size(); ++i) {
    const auto& d = defs_[i];
    if (d.type == OptType::Number) values_.numbers[i] = d.number;
    if (d.type == OptType::Color) values_.numbers[i] = d.color;
    if (d.type == OptType::String) values_.strings[i] = d.string;
  }
  for (auto& v : views_) v = viewDefaults();
}

int Options::find(std::string_view name) const {
  for (const auto& [other, value] : kSameValue)
    if (name == other) return find(value);
  auto it = std::lower_bound(defs_.begin(), defs_.end(), name,
                             [](const OptionDef& d, std::string_view n) { return d.name < n; });
  if (it != defs_.end() && it->name == name) return int(it - defs_.begin());
  for (const auto& [old, current] : kAliases)
    if (name == old) return find(current);
  return -1;
}

std::string Options::name(int id) const { return defs_[id].name; }

std::string Options::didYouMean(std::string_view name) const {
  std::vector<std::string_view> names;
  names.reserve(defs_.size());
  for (const OptionDef& d : defs_) names.push_back(d.name);
  return geovm::didYouMean(name, names);
}

bool Options::isViewOption(int id) const {
  return std::string_view(defs_[id].name).starts_with("View.");
}

int Options::require(std::string_view name) const {
  int id = find(name);
  if (id < 0) fail(fmt::format("Unknown option '{}'{}", name, didYouMean(name)));
  return id;
}

const Options::Values& Options::valuesFor(int id, int view, size_t& slot) const {
  slot = size_t(id);
  if (view < 0) return values_;
  if (!isViewOption(id)) fail(fmt::format("'{}' is not a view option", defs_[id].name));
  if (views_.empty()) return values_;  // as Gmsh: no view yet, View[i].X is View.X
  slot = size_t(id - viewBegin_);
  if (view >= int(views_.size()))
    fail(fmt::format("View[{}] does not exist ({} view{})", view, views_.size(),
                     views_.size() == 1 ? "" : "s"));
  return views_[view];
}

vm::Value Options::load(const Values& vals, size_t slot, int id) const {
  if (defs_[id].type == OptType::String) return vm::Value::makeStr(vals.strings[slot]);
  return vals.numbers[slot];
}

vm::Value Options::stored(int id, int view) const {
  size_t slot;
  const Values& vals = valuesFor(id, view, slot);
  return load(vals, slot, id);
}

// The view a script's access to option `id` reaches: as Gmsh (whose View option functions
// take view 0 for View.X), once a view exists View.X is View[0].X; the defaults of new
// views keep the value they had.
static int scriptView(const Options& o, int id, int view) {
  return view < 0 && o.viewCount() > 0 && o.isViewOption(id) ? 0 : view;
}

vm::Value Options::get(int id, int view) const {
  view = scriptView(*this, id, view);
  vm::Value v;
  if (hooks_ && hooks_->get(id, view, v)) return v;
  return stored(id, view);
}

// Stores a script value: numbers for number options, strings for string options, and for
// colors a packed number, {r, g, b[, a]} or an X11 color name.
void Options::store(Values& vals, size_t slot, int id, const vm::Value& v) const {
  const auto& d = defs_[id];
  switch (d.type) {
    case OptType::String: vals.strings[slot] = vm::toString(v, d.name); return;
    case OptType::Number: {
      vals.numbers[slot] = storedOptionNumber(d.name, vm::toNumber(v, d.name));
      return;
    }
    case OptType::Color: {
      if (v.isStr()) {
        uint32_t c;
        if (!findColorName(v.str(), c)) fail(fmt::format("Unknown color '{}'", v.str()));
        vals.numbers[slot] = c;
      } else if (v.isNumList()) {
        const auto& l = v.numList();
        if (l.size() != 3 && l.size() != 4)
          fail(fmt::format("A color needs 3 or 4 components, not {}", l.size()));
        vals.numbers[slot] =
            packColor(int(l[0]), int(l[1]), int(l[2]), l.size() == 4 ? int(l[3]) : 255);
      } else {
        vals.numbers[slot] = uint32_t(vm::toNumber(v, d.name));
      }
      return;
    }
  }
}

void Options::store(int id, int view, const vm::Value& v) {
  size_t slot;
  Values& vals = const_cast<Values&>(valuesFor(id, view, slot));
  store(vals, slot, id, v);
}

void Options::set(int id, int view, const vm::Value& v) {
  view = scriptView(*this, id, view);
  if (hooks_ && hooks_->set(id, view, v)) return;
  store(id, view, v);
}

double Options::number(std::string_view name) const {
  int id = require(name);
  if (defs_[id].type == OptType::String) fail(fmt::format("Option '{}' is a string", name));
  return values_.numbers[id];
}

const std::string& Options::string(std::string_view name) const {
  int id = require(name);
  if (defs_[id].type != OptType::String) fail(fmt::format("Option '{}' is not a string", name));
  return values_.strings[id];
}

uint32_t Options::color(std::string_view name) const { return uint32_t(number(name)); }

void Options::setNumber(std::string_view name, double v) { set(require(name), -1, v); }

void Options::setString(std::string_view name, const std::string& v) {
  set(require(name), -1, vm::Value::makeStr(v));
}

int Options::addView() {
  views_.push_back(viewDefaults());
  return int(views_.size()) - 1;
}

int Options::addViewCopy(int from) {
  Values v = views_.at(size_t(from));
  views_.push_back(std::move(v));
  return int(views_.size()) - 1;
}

void Options::removeView(int index) {
  if (index >= 0 && index < int(views_.size())) views_.erase(views_.begin() + index);
}

}  // namespace geovm::stdlib
