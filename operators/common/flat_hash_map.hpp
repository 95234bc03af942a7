#pragma once
// An open-addressing hash map (linear probing, power-of-two capacity, no erase) for the
// operators' per-operation lookups: tens of thousands of inserts and finds where
// std::unordered_map spends most of its time allocating nodes. Keys need == and a hash
// functor; a key equal to `empty` must never be inserted.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace hexforge::operators {

// For integer keys (ids, packed faces): Fibonacci hashing, the high bits folded down so
// the power-of-two mask sees them.
struct IdHash {
  std::size_t operator()(std::uint64_t k) const {
    const std::uint64_t h = k * 0x9E3779B97F4A7C15ull;
    return std::size_t(h ^ (h >> 29));
  }
};

template <class Key, class Value, class Hash>
class FlatHashMap {
 public:
  explicit FlatHashMap(Key empty) : empty_(empty) { slots_.assign(16, {empty_, Value{}}); }

  void reserve(std::size_t n) {
    std::size_t capacity = slots_.size();
    while (capacity < 2 * n) capacity *= 2;
    if (capacity != slots_.size()) rehash(capacity);
  }
  // Inserts or overwrites.
  void insert(const Key& k, const Value& v) {
    if (2 * (size_ + 1) > slots_.size()) rehash(2 * slots_.size());
    auto& slot = probe(k);
    if (slot.first == empty_) ++size_;
    slot = {k, v};
  }
  const Value* find(const Key& k) const {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = Hash{}(k) & mask;; i = (i + 1) & mask) {
      if (slots_[i].first == k) return &slots_[i].second;
      if (slots_[i].first == empty_) return nullptr;
    }
  }
  std::size_t size() const { return size_; }

 private:
  std::pair<Key, Value>& probe(const Key& k) {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = Hash{}(k) & mask;; i = (i + 1) & mask)
      if (slots_[i].first == k || slots_[i].first == empty_) return slots_[i];
  }
  void rehash(std::size_t capacity) {
    std::vector<std::pair<Key, Value>> old(capacity, {empty_, Value{}});
    old.swap(slots_);
    for (const auto& s : old)
      if (!(s.first == empty_)) probe(s.first) = s;
  }

  Key empty_;
  std::size_t size_ = 0;
  std::vector<std::pair<Key, Value>> slots_;
};

}  // namespace hexforge::operators
