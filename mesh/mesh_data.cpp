// The mesh data model (see mesh_data.h).
#include "mesh/mesh_data.h"

#include <fmt/format.h>

#include <algorithm>

#include "common/source_loc.h"
#include "mesh/element_types.h"

namespace geovm::mesh {

void BBox::add(const double* p) {
  for (int i = 0; i < 3; i++) {
    if (empty || p[i] < min[i]) min[i] = p[i];
    if (empty || p[i] > max[i]) max[i] = p[i];
  }
  empty = false;
}

void BBox::add(const BBox& b) {
  if (b.empty) return;
  add(b.min.data());
  add(b.max.data());
}

int ElementBlock::nodesPerElement() const { return elementType(type).numNodes; }

std::size_t MeshEntity::numElements() const {
  std::size_t n = 0;
  for (const ElementBlock& b : blocks) n += b.size();
  return n;
}

ElementBlock& MeshEntity::block(int type) {
  for (ElementBlock& b : blocks)
    if (b.type == type) return b;
  elementType(type);  // throws on an unknown type
  blocks.push_back(ElementBlock{type, {}, {}});
  return blocks.back();
}

void MeshEntity::addNode(Tag t, double x, double y, double z, const double* uv) {
  nodeTags.push_back(t);
  xyz.insert(xyz.end(), {x, y, z});
  if (hasParams)
    for (int i = 0; i < dim; i++) params.push_back(uv ? uv[i] : 0.0);
}

void MeshEntity::clearMesh() {
  nodeTags.clear();
  xyz.clear();
  params.clear();
  blocks.clear();
}

static bool entityLess(const MeshEntity& e, std::pair<int, int> k) {
  return std::make_pair(e.dim, e.tag) < k;
}

MeshEntity* Mesh::find(int dim, int tag) {
  auto it =
      std::lower_bound(entities_.begin(), entities_.end(), std::make_pair(dim, tag), entityLess);
  return (it != entities_.end() && it->dim == dim && it->tag == tag) ? &*it : nullptr;
}

const MeshEntity* Mesh::find(int dim, int tag) const {
  return const_cast<Mesh*>(this)->find(dim, tag);
}

MeshEntity& Mesh::entity(int dim, int tag) {
  if (dim < 0 || dim > 3) throw ScriptError(fmt::format("wrong entity dimension {}", dim));
  auto it =
      std::lower_bound(entities_.begin(), entities_.end(), std::make_pair(dim, tag), entityLess);
  if (it != entities_.end() && it->dim == dim && it->tag == tag) return *it;
  MeshEntity e;
  e.dim = dim;
  e.tag = tag;
  return *entities_.insert(it, std::move(e));
}

void Mesh::removeEntity(int dim, int tag) {
  auto it =
      std::lower_bound(entities_.begin(), entities_.end(), std::make_pair(dim, tag), entityLess);
  if (it != entities_.end() && it->dim == dim && it->tag == tag) entities_.erase(it);
}

int Mesh::numEntities(int dim) const {
  int n = 0;
  for (const MeshEntity& e : entities_) n += e.dim == dim;
  return n;
}

void Mesh::addPhysical(int dim, int tag, const std::vector<int>& ents, const std::string& name) {
  for (int t : ents) {
    MeshEntity& e = entity(dim, std::abs(t));
    int signedTag = t < 0 ? -tag : tag;
    if (std::find(e.physicals.begin(), e.physicals.end(), signedTag) == e.physicals.end())
      e.physicals.push_back(signedTag);
  }
  if (!name.empty()) physicalNames_[{dim, tag}] = name;
}

std::vector<PhysicalGroup> Mesh::physicalGroups() const {
  std::map<std::pair<int, int>, PhysicalGroup> groups;
  for (const MeshEntity& e : entities_)
    for (int p : e.physicals) {
      PhysicalGroup& g = groups[{e.dim, std::abs(p)}];
      g.dim = e.dim;
      g.tag = std::abs(p);
      g.entities.push_back(p < 0 ? -e.tag : e.tag);
    }
  for (const auto& [key, name] : physicalNames_) {
    PhysicalGroup& g = groups[key];
    g.dim = key.first;
    g.tag = key.second;
    g.name = name;
  }
  std::vector<PhysicalGroup> out;
  for (auto& [key, g] : groups) out.push_back(std::move(g));
  return out;
}

bool Mesh::hasPhysicals() const {
  for (const MeshEntity& e : entities_)
    if (!e.physicals.empty()) return true;
  return false;
}

std::size_t Mesh::numNodes() const {
  std::size_t n = 0;
  for (const MeshEntity& e : entities_) n += e.numNodes();
  return n;
}

std::size_t Mesh::numElements() const {
  std::size_t n = 0;
  for (const MeshEntity& e : entities_) n += e.numElements();
  return n;
}

Tag Mesh::maxNodeTag() const {
  Tag m = 0;
  for (const MeshEntity& e : entities_)
    for (Tag t : e.nodeTags) m = std::max(m, t);
  return m;
}

Tag Mesh::maxElementTag() const {
  Tag m = 0;
  for (const MeshEntity& e : entities_)
    for (const ElementBlock& b : e.blocks)
      for (Tag t : b.tags) m = std::max(m, t);
  return m;
}

int Mesh::meshDim() const {
  int d = -1;
  for (const MeshEntity& e : entities_)
    if (e.numElements()) d = std::max(d, e.dim);
  return d;
}

void Mesh::updateBoundingBoxes() {
  // entities are in increasing dimension, so boundaries are done before their owners
  for (MeshEntity& e : entities_) {
    BBox b;
    for (std::size_t i = 0; i < e.numNodes(); i++) b.add(&e.xyz[3 * i]);
    for (int t : e.boundary)
      if (const MeshEntity* be = find(e.dim - 1, std::abs(t))) b.add(be->box);
    if (!b.empty) e.box = b;
  }
}

void Mesh::clearMesh() {
  // the partitioned and ghost entities are made of the mesh: they go with it
  std::erase_if(entities_, [](const MeshEntity& e) { return e.isPartitioned() || e.isGhost(); });
  numPartitions_ = 0;
  for (MeshEntity& e : entities_) e.clearMesh();
  periodic_.clear();
}

void Mesh::clear() {
  entities_.clear();
  physicalNames_.clear();
  periodic_.clear();
  numPartitions_ = 0;
  partitionTags_.clear();
}

NodeIndex::NodeIndex(const Mesh& mesh) {
  Tag maxTag = mesh.maxNodeTag();
  ptr_.assign(maxTag + 1, nullptr);
  for (const MeshEntity& e : mesh.entities())
    for (std::size_t i = 0; i < e.numNodes(); i++) {
      Tag t = e.nodeTags[i];
      if (ptr_[t]) throw ScriptError(fmt::format("node {} is defined twice", t));
      ptr_[t] = &e.xyz[3 * i];
      count_++;
    }
}

}  // namespace geovm::mesh
