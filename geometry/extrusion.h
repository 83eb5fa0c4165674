// What an extrusion records on the entities it makes, for every kernel: the geometric
// transform (where a point goes at a fraction of the sweep) and the mesh part of the
// command (`Layers`, `Recombine`, ...). The mesh module reads it through
// geo::Kernel::extrusion to extrude meshes layer by layer (mesh/structured/).
#pragma once
#include <vector>

#include "geometry/types.h"

namespace geovm::geo {

// BoundaryLayer: `Extrude { ...; Layers{..}; [Using Index[i]]; }`: the new entities sit
// on their sources (Gmsh places them along normals only when meshing).
enum class ExtrudeKind { Translate, Rotate, TranslateRotate, BoundaryLayer };

// The geometric transform of an extrusion: where a point goes at fraction `frac` of
// the extrusion (0 = source, 1 = top). Rotation is about `axis` through `point`.
struct ExtrudeTransform {
  ExtrudeKind kind = ExtrudeKind::Translate;
  Vec3 translation = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();
  Vec3 point = Vec3::Zero();
  double angle = 0.;
  Vec3 apply(const Vec3& p, double frac) const;
};

// The mesh part of an extrusion (`Layers`, `Recombine`, `QuadTriNoNewVerts`, ...).
struct ExtrudeLayers {
  bool enabled = false;          // a Layers{} clause was given
  std::vector<int> numElements;  // elements per layer
  std::vector<double> heights;   // cumulated normalised heights, last is 1
  bool recombine = false;
  int quadToTri = 0;           // 0 none, else Gmsh's QuadTri mode number
  bool scaleLast = false;      // ScaleLastLayer
  int boundaryLayerIndex = 0;  // Using Index[i] (boundary layers)
  int viewIndex = -1;          // Using View[i] (boundary layers), -1 if none
};

// What an extrusion made: for an extruded entity (a lateral curve/surface or the
// volume) the source is the entity of dimension one lower it was swept from; for the
// top ("copied") entity, the source is the entity of the same dimension it copies.
struct ExtrusionInfo {
  enum Mode { Extruded, Copied };
  Mode mode = Extruded;
  ExtrudeTransform transform;
  int source = 0;  // signed tag
  ExtrudeLayers layers;
};

}  // namespace geovm::geo
