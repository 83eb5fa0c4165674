// The options the geometry kernel reads (Gmsh's Geometry.* options). stdlib fills this
// plain struct from its option database and passes it to each model call; the model
// keeps no copy beyond the call.
#pragma once

namespace geovm::geo {

struct GeoSettings {
  double tolerance = 1e-8;          // Geometry.Tolerance (relative to the model size)
  int oldNewReg = 1;                // Geometry.OldNewReg
  int autoCoherence = 1;            // Geometry.AutoCoherence (0, 1 or 2)
  bool extrudeReturnLateral = true; // Geometry.ExtrudeReturnLateralEntities
  int extrudeSplinePoints = 5;      // Geometry.ExtrudeSplinePoints (translate+rotate of points)
  bool copyMeshingMethod = false;   // Geometry.CopyMeshingMethod
  bool oldRuledSurface = false;     // Geometry.OldRuledSurface (3-sided filling formula)
  bool exactExtrusion = true;       // Geometry.ExactExtrusion
  bool expertMode = false;          // General.ExpertMode (allows circle arcs >= Pi)
};

}  // namespace geovm::geo
