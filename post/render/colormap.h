// Gmsh 4.8.4's colour maps (View.ColormapNumber 0-24) and the View.Colormap* options that
// shape them: Bias shifts the map, Curvature bends maps 1, 4 and 9, Rotation rolls the
// table, Swap reverses it, Beta is a gamma correction, Invert takes the complement,
// Alpha and AlphaPower set the opacity.
#pragma once
#include <cstdint>
#include <vector>

namespace geovm::post::render {

struct ColormapParams {
  int number = 2;  // 0 black, 1 vis5d, 2 jet (the default), ... 9 grey, ... 24 turbo
  double alpha = 1, alphaPower = 0, beta = 0, bias = 0, curvature = 0;
  int rotation = 0;
  bool swap = false, invert = false;
};

// The colour table of `p`: 255 packed colours (256 for the tabulated maps 20-24), the
// first for the smallest value. An unknown number gives black, as Gmsh.
std::vector<uint32_t> colorMap(const ColormapParams& p);
// The map `number` with the default parameters and `size` colours.
std::vector<uint32_t> colorMap(int number, int size = 255);

}  // namespace geovm::post::render
