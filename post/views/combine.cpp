// Combining views (see combine.h), with Gmsh's rules.
#include "post/views/combine.h"

#include <algorithm>

namespace geovm::post {

namespace {

// Appends text item `i` of `from` (its coordinates, style and strings) to `to`.
void copyText(TextList& to, const TextList& from, size_t i, int nb, bool coords) {
  const double* d = from.data.data() + i * size_t(nb);
  if (coords) {
    to.data.insert(to.data.end(), d, d + nb - 1);
    to.data.push_back(double(to.chars.size()));
    ++to.count;
  }
  size_t beg = size_t(d[nb - 1]);
  size_t end = i + 1 < from.count ? size_t(from.data[(i + 1) * size_t(nb) + size_t(nb) - 1])
                                  : from.chars.size();
  to.chars.insert(to.chars.end(), from.chars.begin() + beg, from.chars.begin() + end);
}

void finish(ListData& out, const std::string& label) {
  out.name = label + "_Combine";
  out.finalize();
}

}  // namespace

std::shared_ptr<ListData> combineElements(const std::vector<const ListData*>& views,
                                          const std::string& label) {
  auto out = std::make_shared<ListData>();
  int steps = views[0]->numTimeSteps;
  for (const ListData* v : views)
    if (v->numElements() + v->text2d.count + v->text3d.count && v->numTimeSteps != steps)
      throw DataError("Cannot combine views having different number of time steps");
  out->time = views[0]->time;
  for (const ListData* v : views) {
    if (out->interpolation.empty() && !v->interpolation.empty()) {
      out->interpolation = v->interpolation;
      out->interpolationShape = v->interpolationShape;
    }
    for (int l = 0; l < kNumLists; ++l) {
      const ElementList& src = v->lists[l];
      ElementList& dst = out->lists[l];
      if (!src.count) continue;
      if (dst.count && (dst.stride != src.stride || dst.order2 != src.order2))
        throw DataError("Cannot combine " + listName(l) + " elements of different layouts");
      if (!dst.count) {
        dst.nodes = src.nodes;
        dst.stride = src.stride;
        dst.order2 = src.order2;
      }
      dst.data.insert(dst.data.end(), src.data.begin(), src.data.end());
      dst.count += src.count;
    }
    for (size_t i = 0; i < v->text2d.count; ++i) copyText(out->text2d, v->text2d, i, 4, true);
    for (size_t i = 0; i < v->text3d.count; ++i) copyText(out->text3d, v->text3d, i, 5, true);
  }
  finish(*out, label);
  return out;
}

std::shared_ptr<ListData> combineTimeSteps(const std::vector<const ListData*>& views,
                                           const std::string& label) {
  auto out = std::make_shared<ListData>();
  const ListData& ref = *views[0];
  if (!ref.interpolation.empty()) {
    out->interpolation = ref.interpolation;
    out->interpolationShape = ref.interpolationShape;
  }
  for (int l = 0; l < kNumLists; ++l) {
    const ElementList& r = ref.lists[l];
    ElementList& dst = out->lists[l];
    if (!r.count) continue;
    dst.nodes = r.nodes;
    dst.order2 = r.order2;
    dst.count = r.count;
    dst.stride = 3 * r.nodes;
    for (const ListData* v : views)
      if (v->lists[l].count == r.count) dst.stride += v->lists[l].stride - 3 * v->lists[l].nodes;
    dst.data.reserve(dst.count * size_t(dst.stride));
    for (size_t e = 0; e < r.count; ++e) {
      const double* x = r.data.data() + e * r.stride;
      dst.data.insert(dst.data.end(), x, x + 3 * r.nodes);
      for (const ListData* v : views) {
        const ElementList& src = v->lists[l];
        if (src.count != r.count) continue;
        const double* s = src.data.data() + e * src.stride;
        dst.data.insert(dst.data.end(), s + 3 * src.nodes, s + src.stride);
      }
    }
  }
  for (int dim = 2; dim <= 3; ++dim) {
    const TextList& r = dim == 2 ? ref.text2d : ref.text3d;
    TextList& dst = dim == 2 ? out->text2d : out->text3d;
    for (size_t i = 0; i < r.count; ++i)
      for (size_t k = 0; k < views.size(); ++k) {
        const TextList& src = dim == 2 ? views[k]->text2d : views[k]->text3d;
        if (src.count == r.count) copyText(dst, src, i, dim + 2, k == 0);
      }
  }
  for (const ListData* v : views) out->time.insert(out->time.end(), v->time.begin(), v->time.end());
  // Identical times mean the views had none: use the step numbers instead.
  if (!out->time.empty() &&
      std::all_of(out->time.begin(), out->time.end(), [&](double t) { return t == out->time[0]; }))
    out->time.clear();
  finish(*out, label);
  return out;
}

std::shared_ptr<ModelData> combineModelTimeSteps(const std::vector<const ModelData*>& views,
                                                 const std::string& label, const mesh::Mesh& mesh) {
  auto out = std::make_shared<ModelData>(views[0]->kind);
  out->schemeName = views[0]->schemeName;
  out->scheme = views[0]->scheme;
  for (const ModelData* v : views)
    for (int j = 0; j < int(v->steps.size()); ++j)
      if (v->hasStep(j)) out->steps.push_back(v->steps[size_t(j)]);
  out->name = label + "_Combine";
  out->finalize(mesh);
  return out;
}

}  // namespace geovm::post
