// Mesh-based view data (see model_data.h): records by tag per time step, statistics
// and the conversion to list-based data.
#include "post/views/model_data.h"

#include <algorithm>

#include "mesh/element_types.h"

namespace geovm::post {

double* ModelStep::addRecord(mesh::Tag tag, int m) {
  tags.push_back(tag);
  size_t at = values.size();
  if (m != 1 || !mult.empty()) {  // ElementNodeData: remember each record's size
    mult.resize(tags.size() - 1, 1);
    start.resize(tags.size() - 1);
    for (size_t i = start.size(); i < tags.size() - 1; ++i) start[i] = i * size_t(numComp);
    mult.push_back(m);
    start.push_back(at);
  }
  values.resize(at + size_t(m) * size_t(numComp));
  return values.data() + at;
}

void ModelStep::noteLastRecord() {
  int m = mult.empty() ? 1 : mult.back();
  const double* v = values.data() + values.size() - size_t(m) * size_t(numComp);
  for (int j = 0; j < m; ++j) {
    double s = scalarOf(numComp, v + size_t(j) * size_t(numComp));
    min = std::min(min, s);
    max = std::max(max, s);
  }
}

void ModelStep::recomputeMinMax() {
  min = 1e200;
  max = -1e200;
  for (size_t i = 0; i < size(); ++i)
    for (int j = 0; j < recordMult(i); ++j) {
      double v = scalarOf(numComp, record(i) + size_t(j) * size_t(numComp));
      min = std::min(min, v);
      max = std::max(max, v);
    }
}

std::vector<int64_t> ModelStep::recordIndex() const {
  mesh::Tag top = 0;
  for (mesh::Tag t : tags) top = std::max(top, t);
  std::vector<int64_t> idx(tags.empty() ? 0 : top + 1, -1);
  for (size_t i = 0; i < tags.size(); ++i) idx[tags[i]] = int64_t(i);
  return idx;
}

ModelStep& ModelData::step(int s) {
  if (size_t(s) >= steps.size()) steps.resize(size_t(s) + 1);
  return steps[size_t(s)];
}

void ModelData::addToStep(int index, ModelStep&& from, int partition) {
  ModelStep& st = step(index);
  if (!st.size()) {
    st = std::move(from);
  } else {
    bool ragged = !st.mult.empty() || !from.mult.empty();
    if (ragged) {  // keep per-record sizes for both parts
      for (size_t i = 0; i < from.size(); ++i) {
        double* v = st.addRecord(from.tags[i], from.mult.empty() ? 1 : from.mult[i]);
        size_t n = size_t(from.mult.empty() ? 1 : from.mult[i]) * size_t(from.numComp);
        const double* src =
            from.values.data() + (from.start.empty() ? i * size_t(from.numComp) : from.start[i]);
        std::copy(src, src + n, v);
      }
    } else {
      st.tags.insert(st.tags.end(), from.tags.begin(), from.tags.end());
      st.values.insert(st.values.end(), from.values.begin(), from.values.end());
    }
    st.time = from.time;
    st.min = std::min(st.min, from.min);
    st.max = std::max(st.max, from.max);
  }
  st.partitions.push_back(partition);
}

bool ModelData::hasPartition(int s, int partition) const {
  if (s < 0 || size_t(s) >= steps.size()) return false;
  const std::vector<int>& p = steps[size_t(s)].partitions;
  return std::find(p.begin(), p.end(), partition) != p.end();
}

void ModelData::finalize(const mesh::Mesh& mesh) {
  numTimeSteps = int(steps.size());
  time.clear();
  stepMin.clear();
  stepMax.clear();
  min = 1e200;
  max = -1e200;
  for (const ModelStep& st : steps) {
    time.push_back(st.time);
    stepMin.push_back(st.min);
    stepMax.push_back(st.max);
    min = std::min(min, st.min);
    max = std::max(max, st.max);
  }
  // As Gmsh: the bounds of the mesh's entities (their boxes, else their nodes).
  bbox = BBox();
  for (const mesh::MeshEntity& e : mesh.entities()) {
    if (!e.box.empty) {
      bbox.add(e.box.min[0], e.box.min[1], e.box.min[2]);
      bbox.add(e.box.max[0], e.box.max[1], e.box.max[2]);
    } else {
      for (size_t i = 0; i < e.numNodes(); ++i)
        bbox.add(e.xyz[3 * i], e.xyz[3 * i + 1], e.xyz[3 * i + 2]);
    }
  }
}

Shape shapeOf(mesh::Family f) {
  switch (f) {
    case mesh::Family::Point: return kPoint;
    case mesh::Family::Line: return kLine;
    case mesh::Family::Triangle: return kTriangle;
    case mesh::Family::Quadrangle: return kQuadrangle;
    case mesh::Family::Tetrahedron: return kTetrahedron;
    case mesh::Family::Hexahedron: return kHexahedron;
    case mesh::Family::Prism: return kPrism;
    case mesh::Family::Pyramid: return kPyramid;
  }
  return kPoint;
}

std::shared_ptr<ListData> ModelData::toList(
    const mesh::Mesh& mesh, const std::function<bool(const mesh::MeshEntity&)>& keep) const {
  auto out = std::make_shared<ListData>();
  out->name = name;
  std::vector<const ModelStep*> used;
  std::vector<std::vector<int64_t>> index;
  for (const ModelStep& st : steps)
    if (st.size()) {
      used.push_back(&st);
      index.push_back(st.recordIndex());
      out->time.push_back(st.time);
    }
  if (used.empty()) return out;
  int nc = used[0]->numComp;
  for (const ModelStep* st : used)
    if (st->numComp != nc)
      throw DataError("View '" + name + "': time steps with different numbers of components");
  if (nc != 1 && nc != 3 && nc != 9)
    throw DataError("View '" + name + "': " + std::to_string(nc) +
                    " components cannot be written as list data (1, 3 or 9)");
  int field = nc == 1 ? 0 : nc == 3 ? 1 : 2;
  mesh::NodeIndex nodes(mesh);
  std::vector<double> coords, vals;
  for (const mesh::MeshEntity& e : mesh.entities())
    for (const mesh::ElementBlock& b : e.blocks) {
      if (keep && !keep(e)) continue;
      const mesh::ElementType& et = mesh::elementType(b.type);
      bool order2 = et.order == 2;
      Shape shape = shapeOf(et.family);
      if (et.order > 2 || et.serendipity || shapeNodes(shape, order2) != et.numNodes)
        throw DataError("View '" + name + "': " + et.name +
                        " elements cannot be written as list data");
      int nn = et.numNodes;
      for (size_t k = 0; k < b.size(); ++k) {
        const mesh::Tag* en = &b.nodes[k * size_t(nn)];
        coords.clear();
        vals.clear();
        bool ok = true;
        for (int n = 0; n < nn && ok; ++n) {
          ok = nodes.has(en[n]);
          if (ok) coords.insert(coords.end(), nodes.xyz(en[n]), nodes.xyz(en[n]) + 3);
        }
        for (size_t s = 0; s < used.size() && ok; ++s) {
          const ModelStep& st = *used[s];
          for (int n = 0; n < nn && ok; ++n) {
            mesh::Tag t = kind == ModelKind::NodeData ? en[n] : b.tags[k];
            ok = t < index[s].size() && index[s][t] >= 0;
            if (!ok) break;
            size_t r = size_t(index[s][t]);
            const double* v = st.record(r);
            if (kind == ModelKind::ElementNodeData) {
              ok = (st.mult.empty() ? 1 : st.mult[r]) == nn;
              v += size_t(n) * size_t(nc);
            }
            vals.insert(vals.end(), v, v + nc);
          }
        }
        if (ok) out->addElement(3 * shape + field, order2, coords, vals);
      }
    }
  out->finalize();
  return out;
}

}  // namespace geovm::post
