// Combining list-based views (`Combine ElementsByViewName`, `Combine TimeSteps...`):
// the elements of several views into one view, or their time steps (the same elements
// in every view) into one view with the steps one after the other.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "post/views/list_data.h"

namespace geovm::post {

// Elements of every view in one; `label` names the result ("<label>_Combine"). Throws
// DataError when the views have different numbers of time steps or element layouts.
std::shared_ptr<ListData> combineElements(const std::vector<const ListData*>& views,
                                          const std::string& label);
// Time steps of every view in one: the elements of the first view with the values of
// each view appended (views whose element counts differ from the first's add nothing).
std::shared_ptr<ListData> combineTimeSteps(const std::vector<const ListData*>& views,
                                           const std::string& label);

}  // namespace geovm::post
