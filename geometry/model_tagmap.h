// TagMap<T>: the model's entities by tag, in ascending tag order, with the part of
// std::map's interface the model and its readers use (find, count, at, operator[],
// emplace, try_emplace, erase, iteration over pair<const int, T>). Entities live in
// blocks of a pool (no allocation per entity, never moved: references stay valid as in
// a std::map); tags 0..N-1 are found through a dense array, the rare others (negative,
// or far beyond the count of entities) through a std::map. Inserting may invalidate
// iterators (never references); erasing invalidates only the erased one's.
#pragma once
#include <algorithm>
#include <climits>
#include <cstddef>
#include <iterator>
#include <map>
#include <memory>
#include <new>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

namespace geovm::geo {

template <class T>
class TagMap {
 public:
  using key_type = int;
  using mapped_type = T;
  using value_type = std::pair<const int, T>;
  using size_type = std::size_t;

 private:
  using Sparse = std::map<int, value_type*>;

  // Ascending order: the sparse negative tags, the dense array, the sparse tags above it.
  template <bool Const>
  class Iter {
    using Owner = std::conditional_t<Const, const TagMap, TagMap>;

   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = TagMap::value_type;
    using difference_type = std::ptrdiff_t;
    using reference = std::conditional_t<Const, const value_type&, value_type&>;
    using pointer = std::conditional_t<Const, const value_type*, value_type*>;

    Iter() = default;
    Iter(Owner* m, bool dense, size_t i, typename Sparse::const_iterator s)
        : m_(m), dense_(dense), i_(i), s_(s) {}
    operator Iter<true>() const { return Iter<true>(m_, dense_, i_, s_); }

    reference operator*() const { return dense_ ? *m_->dense_[i_] : *s_->second; }
    pointer operator->() const { return &**this; }
    Iter& operator++() {
      if (dense_) {
        *this = m_->fromDense(i_ + 1);
      } else {
        const int k = s_->first;
        ++s_;
        if (k < 0 && (s_ == m_->sparse_.end() || s_->first >= 0)) *this = m_->fromDense(0);
      }
      return *this;
    }
    Iter operator++(int) {
      Iter r = *this;
      ++*this;
      return r;
    }
    friend bool operator==(const Iter& a, const Iter& b) {
      return a.dense_ == b.dense_ && (a.dense_ ? a.i_ == b.i_ : a.s_ == b.s_);
    }

   private:
    friend class TagMap;
    Owner* m_ = nullptr;
    bool dense_ = false;
    size_t i_ = 0;
    typename Sparse::const_iterator s_;
  };

 public:
  using iterator = Iter<false>;
  using const_iterator = Iter<true>;

  TagMap() = default;
  TagMap(const TagMap& o) {
    for (const value_type& kv : o) emplace(kv.first, kv.second);
  }
  TagMap(TagMap&& o) noexcept { swap(o); }
  TagMap& operator=(const TagMap& o) {
    if (this != &o) {
      TagMap copy(o);
      swap(copy);
    }
    return *this;
  }
  TagMap& operator=(TagMap&& o) noexcept {
    TagMap gone(std::move(o));
    swap(gone);
    return *this;
  }
  ~TagMap() { destroyAll(); }
  void swap(TagMap& o) noexcept {
    dense_.swap(o.dense_);
    sparse_.swap(o.sparse_);
    std::swap(size_, o.size_);
    blocks_.swap(o.blocks_);
    free_.swap(o.free_);
    std::swap(used_, o.used_);
    std::swap(blockSize_, o.blockSize_);
  }

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }

  iterator begin() { return firstFrom(this); }
  iterator end() { return iterator(this, false, 0, sparse_.end()); }
  const_iterator begin() const { return firstFrom(this); }
  const_iterator end() const { return const_iterator(this, false, 0, sparse_.end()); }

  value_type* lookup(int k) const {
    if (k >= 0 && size_t(k) < dense_.size()) return dense_[k];
    if (sparse_.empty()) return nullptr;
    auto it = sparse_.find(k);
    return it == sparse_.end() ? nullptr : it->second;
  }
  size_t count(int k) const { return lookup(k) ? 1 : 0; }
  iterator find(int k) { return findIn(this, k); }
  const_iterator find(int k) const { return findIn(this, k); }
  T& at(int k) { return const_cast<T&>(std::as_const(*this).at(k)); }
  const T& at(int k) const {
    value_type* v = lookup(k);
    if (!v) throw std::out_of_range("map::at");
    return v->second;
  }
  T& operator[](int k) { return try_emplace(k).first->second; }
  // The largest tag (the map must not be empty).
  int maxKey() const {
    if (!sparse_.empty() && sparse_.rbegin()->first >= 0) return sparse_.rbegin()->first;
    for (size_t i = dense_.size(); i-- > 0;)
      if (dense_[i]) return int(i);
    return sparse_.rbegin()->first;
  }

  template <class... Args>
  std::pair<iterator, bool> try_emplace(int k, Args&&... args) {
    if (lookup(k)) return {find(k), false};
    value_type* v = slot();
    try {
      new (v) value_type(std::piecewise_construct, std::forward_as_tuple(k),
                         std::forward_as_tuple(std::forward<Args>(args)...));
    } catch (...) {
      free_.push_back(v);
      throw;
    }
    link(k, v);
    return {find(k), true};
  }
  // The hint is ignored (tags are found directly).
  template <class... Args>
  iterator try_emplace(const_iterator, int k, Args&&... args) {
    return try_emplace(k, std::forward<Args>(args)...).first;
  }
  template <class V>
  std::pair<iterator, bool> emplace(int k, V&& v) {
    return try_emplace(k, std::forward<V>(v));
  }

  size_t erase(int k) {
    value_type* v = lookup(k);
    if (!v) return 0;
    if (k >= 0 && size_t(k) < dense_.size())
      dense_[k] = nullptr;
    else
      sparse_.erase(k);
    release(v);
    return 1;
  }
  iterator erase(iterator it) {
    iterator next = std::next(it);  // stays valid: a dense index, or another map node
    erase(it->first);
    return next;
  }
  template <class Pred>
  friend size_t erase_if(TagMap& m, Pred pred) {
    std::vector<int> gone;
    for (const value_type& kv : m)
      if (pred(kv)) gone.push_back(kv.first);
    for (int k : gone) m.erase(k);
    return gone.size();
  }
  void clear() {
    TagMap empty;
    swap(empty);
  }

 private:
  static constexpr size_t kSlack = 1024;  // dense tags may run this far beyond 4 x count
  struct BlockFree {
    void operator()(value_type* p) const {
      ::operator delete(p, std::align_val_t(alignof(value_type)));
    }
  };
  using Block = std::unique_ptr<value_type, BlockFree>;

  std::vector<value_type*> dense_;  // by tag: tags 0 .. dense_.size() - 1
  Sparse sparse_;                   // other tags (never in the dense range)
  size_t size_ = 0;
  std::vector<Block> blocks_;      // raw storage; the last one is filled up to used_
  std::vector<value_type*> free_;  // slots of erased entities
  size_t used_ = 0, blockSize_ = 0;

  template <class Self>
  static auto firstFrom(Self* m) {
    using It = std::conditional_t<std::is_const_v<Self>, const_iterator, iterator>;
    if (!m->sparse_.empty() && m->sparse_.begin()->first < 0)
      return It(m, false, 0, m->sparse_.begin());
    return It(m->fromDense(0));
  }
  template <class Self>
  static auto findIn(Self* m, int k) {
    using It = std::conditional_t<std::is_const_v<Self>, const_iterator, iterator>;
    if (k >= 0 && size_t(k) < m->dense_.size())
      return m->dense_[k] ? It(m, true, size_t(k), m->sparse_.end())
                          : It(m, false, 0, m->sparse_.end());
    return It(m, false, 0, m->sparse_.find(k));
  }
  // The first entity at dense index >= i, else the first sparse tag above the dense range.
  iterator fromDense(size_t i) const {
    auto* self = const_cast<TagMap*>(this);
    for (; i < dense_.size(); ++i)
      if (dense_[i]) return iterator(self, true, i, sparse_.end());
    return iterator(self, false, 0,
                    sparse_.lower_bound(int(std::min<size_t>(dense_.size(), INT_MAX))));
  }

  value_type* slot() {
    if (!free_.empty()) {
      value_type* v = free_.back();
      free_.pop_back();
      return v;
    }
    if (blocks_.empty() || used_ == blockSize_) {
      blockSize_ = std::min<size_t>(blockSize_ ? 2 * blockSize_ : 8, 4096);
      void* raw =
          ::operator new(blockSize_ * sizeof(value_type), std::align_val_t(alignof(value_type)));
      blocks_.emplace_back(static_cast<value_type*>(raw));
      used_ = 0;
    }
    return blocks_.back().get() + used_++;
  }
  void release(value_type* v) {
    v->~value_type();
    free_.push_back(v);
    --size_;
  }
  // Files a constructed entity under tag k, growing the dense range when k is near it.
  void link(int k, value_type* v) {
    ++size_;
    if (k >= 0 && size_t(k) >= dense_.size() && size_t(k) < 4 * size_ + kSlack) {
      const size_t n = std::max({size_t(k) + 1, dense_.size() + dense_.size() / 2, size_t(16)});
      const size_t old = dense_.size();
      dense_.resize(std::min(n, 4 * size_ + kSlack), nullptr);
      // Sparse tags now in the dense range move there.
      auto from = sparse_.lower_bound(int(old)), to = sparse_.lower_bound(int(dense_.size()));
      for (auto it = from; it != to; ++it) dense_[it->first] = it->second;
      sparse_.erase(from, to);
    }
    if (k >= 0 && size_t(k) < dense_.size())
      dense_[k] = v;
    else
      sparse_.emplace(k, v);
  }
  void destroyAll() {
    for (value_type& kv : *this) kv.~value_type();
    blocks_.clear();
  }
};

}  // namespace geovm::geo
