// Post-processing views: a view is a name, a file of origin and its data, list-based or
// mesh-based (shared by aliases, `Alias View[i]`); the session's views are numbered from
// 0 in creation order (View[i]) and each has a tag that never changes (Gmsh's PView tag).
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "post/views/list_data.h"
#include "post/views/model_data.h"

namespace geovm::post {

struct View {
  int tag = 0;
  int aliasOf = -1;  // the tag of the view whose data this alias shares, or -1
  std::string fileName;
  std::shared_ptr<ViewData> data;    // ListData or ModelData
  std::vector<uint32_t> colorTable;  // packed RGBA (View[i].ColorTable); empty: Gmsh's default
  std::string name() const { return data ? data->name : ""; }
  // The data as list-based or mesh-based data (nullptr when it is the other kind).
  ListData* list() const { return dynamic_cast<ListData*>(data.get()); }
  ModelData* model() const { return dynamic_cast<ModelData*>(data.get()); }
};

class Views {
 public:
  // Adds a view owning `data` (finalized) with tag `tag` (-1: the next free one, as
  // Gmsh's PView counter); returns its index.
  int add(std::shared_ptr<ViewData> data, const std::string& fileName, int tag = -1);
  // Adds an alias of view `index` (sharing its data); returns the new index.
  int alias(int index);
  void remove(int index);
  void clear() { list_.clear(); }
  int size() const { return int(list_.size()); }
  View& operator[](int i) { return *list_[size_t(i)]; }
  const View& operator[](int i) const { return *list_[size_t(i)]; }

 private:
  std::vector<std::unique_ptr<View>> list_;
  int nextTag_ = 0;
};

}  // namespace geovm::post
