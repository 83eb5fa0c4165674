// Mesh-based view data (Gmsh's PViewDataGModel): values attached to the nodes
// ($NodeData), the elements ($ElementData) or the nodes of each element
// ($ElementNodeData) of the session's mesh, by tag, one record array per time step.
// The mesh itself stays in the session; the statistics and the conversion to list data
// (for Save View in the parsed and POS 1.3 formats) read it when they are asked.
#pragma once
#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "mesh/element_types.h"
#include "mesh/mesh_data.h"
#include "post/views/list_data.h"
#include "post/views/view_data.h"

namespace geovm::mesh {
enum class Family;  // mesh/element_types.h
}  // namespace geovm::mesh

namespace geovm::post {

enum class ModelKind { NodeData, ElementData, ElementNodeData };

// One time step: `tags.size()` records in the order read; record i holds
// `mult[i] * numComp` values from `start[i]` (mult is 1 except for ElementNodeData).
// The list shape of a mesh element family.
Shape shapeOf(mesh::Family f);

struct ModelStep {
  double time = 0;
  int numComp = 0;
  std::vector<mesh::Tag> tags;
  std::vector<int> mult;
  std::vector<size_t> start;
  std::vector<double> values;
  double min = 1e200, max = -1e200;
  std::vector<int> partitions;  // the MSH partitions read into this step
  size_t size() const { return tags.size(); }
  // Appends a record (its values are filled by the caller through the returned pointer)
  // and updates min/max once they are (see noteValues).
  double* addRecord(mesh::Tag tag, int mult);
  // Folds the values of the last record into min/max (as Gmsh: per node of the record).
  void noteLastRecord();
  // Min/max over every record again (after the values changed).
  void recomputeMinMax();
  // Record i's values (mult(i) * numComp of them) and number of nodes.
  const double* record(size_t i) const {
    return values.data() + (start.empty() ? i * size_t(numComp) : start[i]);
  }
  double* record(size_t i) {
    return values.data() + (start.empty() ? i * size_t(numComp) : start[i]);
  }
  int recordMult(size_t i) const { return mult.empty() ? 1 : mult[i]; }
  // Record index by tag (dense up to the largest tag), -1 where none; a later record of
  // the same tag wins, as in Gmsh.
  std::vector<int64_t> recordIndex() const;
};

class ModelData : public ViewData {
 public:
  explicit ModelData(ModelKind k) : kind(k) {}
  ModelKind kind;
  std::vector<ModelStep> steps;  // steps never given stay empty (no records)
  // Interpolation matrices by element family from the file's $InterpolationScheme (2
  // matrices: values; 4: values and geometry); empty: isoparametric.
  std::string schemeName;
  std::map<int, std::vector<ListData::Matrix>> scheme;

  bool hasStep(int step) const {
    return step >= 0 && size_t(step) < steps.size() && steps[size_t(step)].size() > 0;
  }
  // Step `step`, created (with the steps before it) when missing.
  ModelStep& step(int step);
  // Adds the records of `from` (one section of a file, partition `partition`) to step
  // `index`, taking its time and number of components.
  void addToStep(int index, ModelStep&& from, int partition);
  bool hasPartition(int step, int partition) const;
  // Number of steps, times, min/max per step and overall, bounding box of `mesh`.
  void finalize(const mesh::Mesh& mesh);
  // The view as list data on `mesh` (first- and second-order elements only; elements
  // without a value in every non-empty step are left out, as Gmsh does); DataError
  // for element types the list format cannot hold or component counts other than 1,
  // 3 and 9. `keep`, when set, tells the entities whose elements are wanted.
  std::shared_ptr<ListData> toList(
      const mesh::Mesh& mesh,
      const std::function<bool(const mesh::MeshEntity&)>& keep = nullptr) const;
};

// The list shape of a mesh element family (mesh/element_types.h).
Shape shapeOf(mesh::Family f);

}  // namespace geovm::post
