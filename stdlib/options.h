// The option database: every Gmsh option (General.*, Geometry.*, Mesh.*, Solver.*,
// PostProcessing.*, Print.*, and the per-view View.*) with its type and default, loaded
// from the generated table. Scripts read and assign options through the VM
// (vm::OptionAccess); modules read them here by name (number("Mesh.Algorithm")) and never
// copy them. View options exist once as the defaults of new views (View.X) and once per
// view (View[i].X); the post module adds views with addView().
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vm/vm.h"

namespace geovm::stdlib {

enum class OptType : uint8_t { Number, String, Color };

struct OptionDef {
  const char* name;
  OptType type;
  double number;
  const char* string;
  uint32_t color;  // packed RGBA, as Gmsh packs it (r | g << 8 | b << 16 | a << 24)
};

// Packs and unpacks colors; finds X11 color names (case-insensitive).
uint32_t packColor(int r, int g, int b, int a = 255);
bool findColorName(std::string_view name, uint32_t& packed);

class Options : public vm::OptionAccess {
 public:
  Options();

  // vm::OptionAccess
  int find(std::string_view name) const override;
  std::string name(int id) const override;
  std::string didYouMean(std::string_view name) const override;
  bool isColor(int id) const override { return defs_[id].type == OptType::Color; }
  vm::Value get(int id, int view) const override;
  void set(int id, int view, const vm::Value& v) override;

  const OptionDef& def(int id) const { return defs_[id]; }
  size_t size() const { return defs_.size(); }
  bool isViewOption(int id) const;

  // Typed access by full name, for modules and the driver. Unknown names throw
  // ScriptError ("Unknown option 'X'").
  double number(std::string_view name) const;
  const std::string& string(std::string_view name) const;
  uint32_t color(std::string_view name) const;
  void setNumber(std::string_view name, double v);
  void setString(std::string_view name, const std::string& v);

  // Per-view options: views are numbered from 0 in the order they are added. A view
  // keeps only its View.* values.
  int addView();              // a new view with the current View.* defaults; returns its index
  int addViewCopy(int from);  // a new view with the options of view `from`
  void copyViewOptions(int from, int to) { views_.at(size_t(to)) = views_.at(size_t(from)); }
  void removeView(int index);
  void clearViews() { views_.clear(); }
  int viewCount() const { return int(views_.size()); }

  // Options whose value lives with the data (View[i].Name, Min, Max, NbTimeStep,
  // TimeStep, PostProcessing.NbViews...): the post binding answers them
  // (stdlib/post_natives.cpp). get/set return false for the options they leave here.
  class Hooks {
   public:
    virtual ~Hooks() = default;
    virtual bool get(int id, int view, vm::Value& out) const = 0;
    virtual bool set(int id, int view, const vm::Value& v) = 0;
  };
  void setHooks(Hooks* h) { hooks_ = h; }
  // The stored value, without the hooks (for them).
  vm::Value stored(int id, int view) const;
  void store(int id, int view, const vm::Value& v);

  // Delete Options: every option back to its default.
  void resetToDefaults();

 private:
  struct Values {
    std::vector<double> numbers;  // numbers and colors (packed), by id
    std::vector<std::string> strings;
  };
  int require(std::string_view name) const;
  void store(Values& vals, size_t slot, int id, const vm::Value& v) const;
  vm::Value load(const Values& vals, size_t slot, int id) const;
  // The values holding option `id` for `view` (-1: the defaults) and its slot there.
  const Values& valuesFor(int id, int view, size_t& slot) const;
  Values viewDefaults() const;

  std::span<const OptionDef> defs_;  // the generated table, sorted by name
  Values values_;
  std::vector<Values> views_;
  int viewBegin_ = 0, viewEnd_ = 0;  // the View.* options are ids [viewBegin_, viewEnd_)
  Hooks* hooks_ = nullptr;
};

}  // namespace geovm::stdlib
