// Post-processing views as scene primitives, with Gmsh's View.* display options:
// scalar elements as continuous colours, filled iso-value bands, iso-lines or numbers
// (View.IntervalsType 2, 3, 1, 4) through the colour table (View.ColorTable, or the
// colour map View.ColormapNumber), vectors as arrows coloured by their norm, tensors by
// their von Mises value, displacements (View.VectorType 5), 2D and 3D texts (T2, T3), and the scale
// bar (View.ShowScale).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "post/render/colormap.h"
#include "post/render/scene.h"
#include "post/views/list_data.h"

namespace geovm::post::render {

struct ViewDrawSettings {
  int intervalsType = 2;  // 1 iso-lines, 2 continuous, 3 filled iso, 4 numeric
  int nbIso = 10;
  int rangeType = 1;  // 1 the view's range, 2 custom, 3 the step's range
  double customMin = 0, customMax = 0;
  bool saturate = false;
  int timeStep = 0;
  std::vector<uint32_t> colorTable;  // packed colours, min to max (see colorMap)
  bool showScale = true;
  std::string format = "%.3g";
  bool light = true;
  float lineWidth = 1, pointSize = 3;
  double arrowSizeMax = 60, arrowSizeMin = 0;  // pixels
  int vectorType = 4;                          // 1 line, 2-4 arrows, 5 displacement
  int glyphLocation = 1;                       // 1 barycentre, 2 nodes
  double displacementFactor = 1;
  bool drawStrings = true;
  uint32_t text2dColor = pack(0, 0, 0), text3dColor = pack(0, 0, 0), textColor = pack(0, 0, 0);
  double offset[3] = {0, 0, 0}, raise[3] = {0, 0, 0};  // View.OffsetX.., View.RaiseX..
  // View.ShowTime: 0 nothing, 1 time series, 2 harmonic, 3 automatic, 4 step,
  // 5 multi-step, 6 and 7 eigenvalues (the scale's title).
  int showTime = 3;
  std::string axesFormatX = "%.3g";  // the 2D plots' abscissae
  // Clipping planes (General.Clip0..5 selected by View.Clip's bits): an element is drawn
  // when a*x + b*y + c*z + d >= 0 at all of its corners, for every plane.
  std::vector<std::array<double, 4>> clip;
};

// Adds view `data` (named `name`) drawn with `s`; `pixel` is the size of a pixel in
// model units (arrows are sized in pixels). `barIndex`/`bars` place its scale bar
// among the others, as Gmsh's automatic horizontal scales; the picture is width x height.
void addView(Scene& scene, const ListData& data, const std::string& name, const ViewDrawSettings& s,
             double pixel, int barIndex, int bars, int width, int height);
// Adds view `data` as a 2D plot (type 2: the scalar points' values along their path at
// the time step; 3: the first point's values over the time steps) in the frame x, y, w, h
// (pixels from the top-left corner).
void addPlot(Scene& scene, const ListData& data, const std::string& name, const ViewDrawSettings& s,
             int type, double x, double y, double w, double h);
// Extends the scene's box by the view's elements (before the camera is made).
void extendByView(Scene& scene, const ListData& data);

}  // namespace geovm::post::render
