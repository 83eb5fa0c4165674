// The session's list of views (see view.h).
#include "post/views/view.h"

#include <algorithm>

namespace geovm::post {

int Views::add(std::shared_ptr<ViewData> data, const std::string& fileName, int tag) {
  auto v = std::make_unique<View>();
  v->tag = tag >= 0 ? tag : nextTag_;
  nextTag_ = std::max(nextTag_, v->tag + 1);
  v->fileName = fileName;
  v->data = std::move(data);
  list_.push_back(std::move(v));
  return size() - 1;
}

int Views::alias(int index) {
  const View& src = (*this)[index];
  int i = add(src.data, src.fileName);
  (*this)[i].aliasOf = src.aliasOf >= 0 ? src.aliasOf : src.tag;
  return i;
}

void Views::remove(int index) { list_.erase(list_.begin() + index); }

}  // namespace geovm::post
