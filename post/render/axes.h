// Gmsh's axes (General.Axes and View.Axes, its drawAxes): 1 three axes from the box's
// minimum corner, 2 the box, 3 the box with the grid on all of its faces, 4 the three
// axes with the grid on the faces through the minimum corner (open), 5 a ruler from the
// minimum to the maximum corner; tic marks 10 pixels long with their values
// (Axes{Tics,Format}X/Y/Z, fewer tics when their labels would overlap on screen), a
// label at each axis end (AxesLabelX/Y/Z), Mikado style (AxesMikado: alternating
// bands), grid lines dotted as Gmsh's stipple.
#pragma once
#include <cstdint>
#include <string>

#include "post/render/camera.h"
#include "post/render/scene.h"

namespace geovm::post::render {

struct AxesSettings {
  int mode = 0;  // 0 none, 1 axes, 2 box, 3 full grid, 4 open grid, 5 ruler
  double tics[3] = {5, 5, 5};
  std::string format[3] = {"%.3g", "%.3g", "%.3g"};
  std::string label[3];
  double box[6] = {0, 1, 0, 1, 0, 1};     // xmin, xmax, ymin, ymax, zmin, zmax
  double values[6] = {0, 1, 0, 1, 0, 1};  // the values written at the box's ends
  int mikado = 0;
  uint32_t color = pack(0, 0, 0);
  float lineWidth = 1;
  double fontSize = 15;
};

// Adds the axes to the scene (segments in model space, labels in pixels).
void addAxes(Scene& scene, const Camera& cam, const AxesSettings& a);

// The width in pixels of `text` in the overlay's font at `size` (overlay.cpp), and the
// font's height (ascent + descent).
double textWidth(const std::string& text, double size);
double textHeight(double size);

}  // namespace geovm::post::render
