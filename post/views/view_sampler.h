// A view as a size field samples it (the PostView field, Background Mesh View): the
// scalar and the tensor elements of a list-based view split into simplices (step 0's
// values), binned in uniform grids; a query interpolates linearly in the element containing the
// point, trying 3D elements, then 2D, then 1D, first with a tight tolerance and then with Gmsh's 5%
// in reference coordinates.
#pragma once
#include <memory>

#include "mesh/fields/field.h"
#include "post/views/list_data.h"

namespace geovm::post {

// Throws DataError when the view has neither scalar nor tensor first-order elements. A
// view of tensors only gives no scalar value anywhere (as Gmsh's scalar query of a
// metric view); its tensors are the metric of anisotropic meshing.
std::shared_ptr<const mesh::ViewSampler> makeViewSampler(std::shared_ptr<const ListData> data);

}  // namespace geovm::post
