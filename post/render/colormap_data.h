// The tabulated colour maps of Gmsh's View.ColormapNumber 20-24 (colormap_data.cpp):
// 256 colours each, r, g, b in [0, 1].
#pragma once

namespace geovm::post::render {

extern const double kMagma[256][3];
extern const double kInferno[256][3];
extern const double kPlasma[256][3];
extern const double kViridis[256][3];
extern const double kTurbo[256][3];

}  // namespace geovm::post::render
