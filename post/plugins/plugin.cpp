// The plugin table and option values (see plugin.h). Option names and defaults are
// Gmsh 4.8.4's (its Plugin/*.cpp option tables).
#include "post/plugins/plugin.h"

#include <fmt/format.h>

#include "common/source_loc.h"

namespace geovm::post {

namespace {

constexpr NumberOption kAnnotateNum[] = {{"X", 50.},     {"Y", 30.},        {"Z", 0.},
                                         {"ThreeD", 0.}, {"FontSize", 14.}, {"View", -1.}};
constexpr StringOption kAnnotateStr[] = {
    {"Text", "My Text"}, {"Font", "Helvetica"}, {"Align", "Left"}};
constexpr NumberOption kCutPlaneNum[] = {
    {"A", 1.},          {"B", 0.},           {"C", 0.},    {"D", -0.01}, {"ExtractVolume", 0.},
    {"RecurLevel", 4.}, {"TargetError", 0.}, {"View", -1.}};
constexpr NumberOption kCutSphereNum[] = {
    {"Xc", 0.},         {"Yc", 0.},          {"Zc", 0.},   {"R", 0.25}, {"ExtractVolume", 0.},
    {"RecurLevel", 4.}, {"TargetError", 0.}, {"View", -1.}};
constexpr NumberOption kIsosurfaceNum[] = {
    {"Value", 0.}, {"ExtractVolume", 0.},  {"RecurLevel", 4.}, {"TargetError", 0.},
    {"View", -1.}, {"OtherTimeStep", -1.}, {"OtherView", -1.}};

const PluginSpec kPlugins[] = {
    {"Annotate", kAnnotateNum, kAnnotateStr, runAnnotate},
    {"CutPlane", kCutPlaneNum, {}, runCutPlane},
    {"CutSphere", kCutSphereNum, {}, runCutSphere},
    {"Isosurface", kIsosurfaceNum, {}, runIsosurface},
};

const PluginSpec& findSpec(const std::string& name) {
  for (const PluginSpec& p : kPlugins)
    if (name == p.name) return p;
  std::string known;
  for (const PluginSpec& p : kPlugins)
    known += fmt::format("{}{}", known.empty() ? "" : ", ", p.name);
  throw ScriptError(fmt::format("Unknown plugin '{}' (geovm has {})", name, known));
}

template <class Options>
std::string optionNames(const Options& opts) {
  std::string s;
  for (const auto& o : opts) s += fmt::format("{}{}", s.empty() ? "" : ", ", o.name);
  return s.empty() ? "none" : s;
}

}  // namespace

double PluginValues::number(std::string_view name) const {
  for (size_t i = 0; i < spec->numbers.size(); ++i)
    if (name == spec->numbers[i].name) return num[i];
  throw ScriptError(fmt::format("Plugin({}): no number option '{}'", spec->name, name));
}

const std::string& PluginValues::string(std::string_view name) const {
  for (size_t i = 0; i < spec->strings.size(); ++i)
    if (name == spec->strings[i].name) return str[i];
  throw ScriptError(fmt::format("Plugin({}): no string option '{}'", spec->name, name));
}

PluginValues& PluginState::values(const std::string& plugin) {
  const PluginSpec& spec = findSpec(plugin);
  auto [it, added] = values_.try_emplace(plugin);
  if (added) {
    it->second.spec = &spec;
    for (const NumberOption& o : spec.numbers) it->second.num.push_back(o.def);
    for (const StringOption& o : spec.strings) it->second.str.push_back(o.def);
  }
  return it->second;
}

void PluginState::set(const std::string& plugin, const std::string& option, double num) {
  PluginValues& v = values(plugin);
  for (size_t i = 0; i < v.spec->numbers.size(); ++i)
    if (option == v.spec->numbers[i].name) {
      v.num[i] = num;
      return;
    }
  throw ScriptError(fmt::format("Unknown number option '{}' of Plugin({}) (its number options: {})",
                                option, plugin, optionNames(v.spec->numbers)));
}

void PluginState::set(const std::string& plugin, const std::string& option,
                      const std::string& str) {
  PluginValues& v = values(plugin);
  for (size_t i = 0; i < v.spec->strings.size(); ++i)
    if (option == v.spec->strings[i].name) {
      v.str[i] = str;
      return;
    }
  throw ScriptError(fmt::format("Unknown string option '{}' of Plugin({}) (its string options: {})",
                                option, plugin, optionNames(v.spec->strings)));
}

double PluginState::number(const std::string& plugin, const std::string& option) {
  return values(plugin).number(option);
}

void PluginState::run(const std::string& plugin, PluginHost& host) {
  PluginValues& v = values(plugin);
  host.info(fmt::format("Running Plugin({})...", plugin));
  v.spec->run(v, host);
  host.info(fmt::format("Done running Plugin({})", plugin));
}

int pluginView(PluginHost& host, int index) {
  if (index < 0) index = host.numViews() - 1;
  if (index < 0 || index >= host.numViews()) {
    host.error(fmt::format("View[{}] does not exist", index));
    return -1;
  }
  return index;
}

}  // namespace geovm::post
