// Combining views (`Combine ElementsByViewName`, `Combine TimeSteps...`): the elements
// of several list-based views into one view, or their time steps (the same elements in
// every view) into one view with the steps one after the other; mesh-based views
// combine their time steps only (as Gmsh).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "post/views/list_data.h"
#include "post/views/model_data.h"

namespace geovm::post {

// Elements of every view in one; `label` names the result ("<label>_Combine"). Throws
// DataError when the views have different numbers of time steps or element layouts.
std::shared_ptr<ListData> combineElements(const std::vector<const ListData*>& views,
                                          const std::string& label);
// Time steps of every view in one: the elements of the first view with the values of
// each view appended (views whose element counts differ from the first's add nothing).
std::shared_ptr<ListData> combineTimeSteps(const std::vector<const ListData*>& views,
                                           const std::string& label);

// Time steps of mesh-based views in one, as Gmsh's PViewDataGModel::combineTime: a view
// of the first one's kind with its interpolation scheme and a copy of every step that
// has data, view after view; named "<label>_Combine" and finalized on `mesh`.
std::shared_ptr<ModelData> combineModelTimeSteps(const std::vector<const ModelData*>& views,
                                                 const std::string& label, const mesh::Mesh& mesh);

}  // namespace geovm::post
