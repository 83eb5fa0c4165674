// The session's views and the options that live with them (stdlib/post_views.cpp):
// adding, removing, combining and saving views, keeping the per-view options in step,
// and the option hooks behind View[i].Name, Min, Max, NbTimeStep, TimeStep, Time...
#pragma once
#include <memory>
#include <span>
#include <string>

#include "mesh/fields/field.h"
#include "post/views/list_data.h"
#include "stdlib/options.h"
#include "vm/native.h"

namespace geovm::stdlib {

class Session;

// Adds a finalized view; its options are the View.* defaults, or those of view
// `copyOptionsFrom` (>= 0); its tag is `tag` (-1: the next one). Returns its index.
int addView(Session& s, std::shared_ptr<post::ViewData> data, const std::string& fileName,
            int copyOptionsFrom, int tag = -1);
void removeView(Session& s, int index);
// Alias View[i] (default options) / AliasWithOptions View[i]: a view sharing i's data.
int aliasView(Session& s, int index, bool withOptions);
// Merge of an MSH file: its $NodeData, $ElementData and $ElementNodeData sections
// become mesh-based views on the session's mesh (read already), or new time steps of
// the last view of the same name that lacks them, as Gmsh does.
void mergeMshData(Session& s, const std::string& path);
// Merge of a .pos file that is not a script: POS 1.x views, or an MSH file's mesh and
// views.
void mergePosData(Session& s, const std::string& path);
// Gmsh's PView::combine: time steps or elements; how 0 visible views, 1 all, 2 by name.
void combineViews(Session& s, bool timeSteps, int how);
// Writes view `index` in `format` (a PostProcessing.Format value; 10: by extension),
// after what the file holds with `append` (the POS formats).
void saveView(Session& s, int index, const std::string& path, int format, bool append = false);

// The session's views as size fields read them (the PostView field, Background Mesh
// View): list-based views only, as in Gmsh.
mesh::ViewSamplers viewSamplers(const Session& s);

// The option hooks of a session (installed by the Session's constructor).
std::unique_ptr<Options::Hooks> makeViewOptionHooks(Session& s);

std::span<const vm::NativeReg> postNatives();  // stdlib/post_natives.cpp

}  // namespace geovm::stdlib
