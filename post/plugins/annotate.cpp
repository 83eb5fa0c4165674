// Plugin(Annotate): a 2D text (X, Y in pixels) or 3D text (X, Y, Z) added to a
// list-based view, or to a new view when the view is mesh-based. The style packs the
// alignment, font and size as Gmsh does: (align << 16) | (font << 8) | size.
#include <fmt/format.h>

#include <cstring>

#include "post/plugins/plugin.h"

namespace geovm::post {

namespace {

// Gmsh's font menu, in its order (the index is the style's font).
constexpr const char* kFonts[] = {"Times-Roman",
                                  "Times-Bold",
                                  "Times-Italic",
                                  "Times-BoldItalic",
                                  "Helvetica",
                                  "Helvetica-Bold",
                                  "Helvetica-Oblique",
                                  "Helvetica-BoldOblique",
                                  "Courier",
                                  "Courier-Bold",
                                  "Courier-Oblique",
                                  "Courier-BoldOblique",
                                  "Symbol",
                                  "ZapfDingbats",
                                  "Screen"};

int fontIndex(const std::string& name, PluginHost& host) {
  for (int i = 0; i < int(std::size(kFonts)); ++i)
    if (name == kFonts[i]) return i;
  host.error(fmt::format("Unknown font \"{}\" (using \"Helvetica\" instead)", name));
  return 4;
}

int fontAlign(const std::string& a, PluginHost& host) {
  static const char* const kAligns[][3] = {{"BottomLeft", "Left", "left"},
                                           {"BottomCenter", "Center", "center"},
                                           {"BottomRight", "Right", "right"},
                                           {"TopLeft", "", ""},
                                           {"TopCenter", "", ""},
                                           {"TopRight", "", ""},
                                           {"CenterLeft", "", ""},
                                           {"CenterCenter", "", ""},
                                           {"CenterRight", "", ""}};
  for (int i = 0; i < 9; ++i)
    for (const char* n : kAligns[i])
      if (*n && a == n) return i;
  host.error(fmt::format("Unknown font alignment \"{}\" (using \"Left\" instead)", a));
  return 0;
}

}  // namespace

void runAnnotate(const PluginValues& v, PluginHost& host) {
  int index = pluginView(host, v.integer("View"));
  if (index < 0) return;
  int size = v.integer("FontSize");
  int font = fontIndex(v.string("Font"), host), align = fontAlign(v.string("Align"), host);
  double style = double((align << 16) | (font << 8) | size);
  bool threeD = v.number("ThreeD") != 0;
  std::vector<double> xs = {v.number("X"), v.number("Y")};
  if (threeD) xs.push_back(v.number("Z"));
  xs.push_back(style);
  const std::string text[1] = {v.string("Text")};
  View& view = host.view(index);
  if (ListData* d = view.list()) {
    d->addText(threeD ? 3 : 2, xs, text);
    d->finalize();
    return;
  }
  auto out = std::make_shared<ListData>();
  out->addText(threeD ? 3 : 2, xs, text);
  out->time = view.data->time;
  out->name = view.name() + "_Annotate";
  out->finalize();
  host.addView(out, view.name() + "_Annotate.pos");
}

}  // namespace geovm::post
