// A view as a size field samples it (the PostView field, Background Mesh View): the
// scalar elements of a list-based view split into simplices (step 0's values), binned
// in a uniform grid; a query interpolates linearly in the element containing the point,
// trying 3D elements, then 2D, then 1D, first with a tight tolerance and then with
// Gmsh's 5% in reference coordinates.
#pragma once
#include <memory>

#include "mesh/fields/field.h"
#include "post/views/list_data.h"

namespace geovm::post {

// Throws DataError when the view has no scalar elements (or second-order ones only),
// unless it has tensor elements: then, as Gmsh's scalar query of a metric view, it
// gives no value anywhere (the anisotropic metric itself is not implemented yet).
std::shared_ptr<const mesh::ViewSampler> makeViewSampler(std::shared_ptr<const ListData> data);

}  // namespace geovm::post
