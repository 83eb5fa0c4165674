// A height-balanced (AVL) search tree of entity tags ordered by a comparison that
// need not be transitive, as Gmsh's old Coherence uses one: its point tree compares
// positions coordinate by coordinate with a tolerance, so whether a point finds its
// duplicate depends on the tree's shape. Standard AVL insertion gives one shape for
// one insertion order, the same shape Gmsh's tree takes, hence the same merges.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace geovm::geo {

// Cmp(a, b) < 0, == 0 or > 0 for tags a and b (the searched tag first).
template <class Cmp>
class TolerantTree {
 public:
  explicit TolerantTree(Cmp cmp) : cmp_(cmp) {}

  // The first stored tag on the search path that compares equal to `tag`, or -1.
  int find(int tag) const {
    for (int n = root_; n >= 0;) {
      const int d = cmp_(tag, nodes_[n].tag);
      if (d == 0) return nodes_[n].tag;
      n = d < 0 ? nodes_[n].left : nodes_[n].right;
    }
    return -1;
  }

  // Adds `tag` where the search for it ends (callers insert only tags find() misses)
  // and rebalances the path bottom-up, stopping once a height is unchanged.
  void insert(int tag) {
    std::vector<int> path;          // node indices from the root; links are found again after
    for (int n = root_; n >= 0;) {  // the push_back below, which may move the nodes
      path.push_back(n);
      n = cmp_(tag, nodes_[n].tag) < 0 ? nodes_[n].left : nodes_[n].right;
    }
    const int fresh = int(nodes_.size());
    nodes_.push_back({tag, -1, -1, 1});
    *linkTo(path, path.size()) = fresh;
    for (std::size_t i = path.size(); i-- > 0;) {
      int* at = linkTo(path, i);
      Node& n = nodes_[*at];
      const int hl = height(n.left), hr = height(n.right);
      if (hr - hl < -1) {
        rotateRight(at);
      } else if (hr - hl > 1) {
        rotateLeft(at);
      } else {
        const int h = std::max(hl, hr) + 1;
        if (h == n.height) break;
        n.height = h;
      }
    }
  }

 private:
  struct Node {
    int tag, left, right, height;
  };
  // The link that holds path[i]: the root, or path[i - 1]'s child on path[i]'s side
  // (for i == path.size(), the empty child where the search ended).
  int* linkTo(const std::vector<int>& path, std::size_t i) {
    if (i == 0) return &root_;
    Node& parent = nodes_[path[i - 1]];
    const int child = i < path.size() ? path[i] : -1;
    if (child >= 0) return parent.left == child ? &parent.left : &parent.right;
    return cmp_(nodes_.back().tag, parent.tag) < 0 ? &parent.left : &parent.right;
  }
  int height(int n) const { return n < 0 ? 0 : nodes_[n].height; }
  void fix(int n) {
    nodes_[n].height = std::max(height(nodes_[n].left), height(nodes_[n].right)) + 1;
  }
  // Single rotations; the double rotation when the child leans the other way.
  void turnRight(int* at) {
    const int n = *at, l = nodes_[n].left;
    nodes_[n].left = nodes_[l].right;
    nodes_[l].right = n;
    fix(n), fix(l);
    *at = l;
  }
  void turnLeft(int* at) {
    const int n = *at, r = nodes_[n].right;
    nodes_[n].right = nodes_[r].left;
    nodes_[r].left = n;
    fix(n), fix(r);
    *at = r;
  }
  void rotateRight(int* at) {
    const int l = nodes_[*at].left;
    if (height(nodes_[l].left) < height(nodes_[l].right)) turnLeft(&nodes_[*at].left);
    turnRight(at);
  }
  void rotateLeft(int* at) {
    const int r = nodes_[*at].right;
    if (height(nodes_[r].right) < height(nodes_[r].left)) turnRight(&nodes_[*at].right);
    turnLeft(at);
  }

  Cmp cmp_;
  std::vector<Node> nodes_;
  int root_ = -1;
};

}  // namespace geovm::geo
