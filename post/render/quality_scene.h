// The quality picture: elements coloured by their gamma with its histogram beside them
// (quality_scene.cpp).
#pragma once
#include "post/render/mesh_scene.h"

namespace geovm::post::render {

// Adds the elements of the mesh's highest dimension coloured by gamma, a colour bar and
// the histogram for a width x height picture; edges with s's line settings.
void addQualityMesh(Scene& scene, const mesh::Mesh& m, const MeshDrawSettings& s, int width,
                    int height);

}  // namespace geovm::post::render
