// Reading the post-processing sections of MSH 2.2 and 4.1 files, ASCII and binary:
// $NodeData, $ElementData, $ElementNodeData and $InterpolationScheme (the mesh itself
// is read by mesh/io). Each data section is one time step of one view.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "post/views/model_data.h"

namespace geovm::post {

// One data section: the view's name, its kind, the step index it fills and the
// records (in `step`); `scheme` names an $InterpolationScheme of the file ("" if none).
struct MshDataBlock {
  std::string name, schemeName;
  ModelKind kind = ModelKind::NodeData;
  int stepIndex = 0;
  int partition = 0;
  ModelStep step;
};

struct MshData {
  std::vector<MshDataBlock> blocks;
  // Interpolation schemes by name, then by element family (Gmsh's TYPE_* number).
  std::map<std::string, std::map<int, std::vector<ListData::Matrix>>> schemes;
};

// Reads the data sections of the MSH text `text` (the whole file) of `path`; throws
// ScriptError with the file and line (ASCII) or byte offset (binary) on malformed data.
MshData readMshData(const std::string& path, std::string_view text);
// True when the text has at least one data section (a fast scan of the section lines).
bool hasMshData(std::string_view text);

}  // namespace geovm::post

namespace geovm::post {

// The data sections of `data` as Gmsh writes them after the mesh (one per non-empty
// step, records in increasing tag order; binary records when `binary`), with its
// $InterpolationScheme when it came with one.
std::string mshDataText(const ModelData& data, bool binary);

}  // namespace geovm::post
