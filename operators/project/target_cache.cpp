#include "project/target_cache.hpp"

#include <algorithm>
#include <deque>
#include <mutex>
#include <tuple>

namespace hexforge::operators {

using namespace kernel;

namespace {

constexpr std::size_t kBvhs = 2;       // ~100 MB each at 1M triangles
constexpr std::size_t kFeatureSets = 8;

template <class Key, class Value>
class Newest {
 public:
  explicit Newest(std::size_t capacity) : capacity_(capacity) {}
  template <class Make>
  std::shared_ptr<const Value> get(const Key& key, Make&& make) {
    {
      const std::lock_guard lock(mutex_);
      for (const auto& [k, v] : entries_)
        if (k == key) return v;
    }
    // Built outside the lock: another thread may build the same, which costs time only.
    std::shared_ptr<const Value> made = make();
    const std::lock_guard lock(mutex_);
    entries_.emplace_front(key, made);
    if (entries_.size() > capacity_) entries_.pop_back();
    return made;
  }

 private:
  std::size_t capacity_;
  std::mutex mutex_;
  std::deque<std::pair<Key, std::shared_ptr<const Value>>> entries_;
};

}  // namespace

std::shared_ptr<const spatial::TriangleBvh> targetBvh(const Target& target, const std::vector<Vec3>& placedPoints) {
  static Newest<std::pair<BlobDigest, Placement>, spatial::TriangleBvh> cache(kBvhs);
  return cache.get({target.surfaceDigest, target.placement}, [&] {
    return std::make_shared<const spatial::TriangleBvh>(placedPoints, target.surface->triangles);
  });
}

std::shared_ptr<const spatial::SharpFeatures> targetFeatures(const Target& target, double angle) {
  static Newest<std::pair<BlobDigest, double>, spatial::SharpFeatures> cache(kFeatureSets);
  return cache.get({target.surfaceDigest, angle}, [&] {
    return std::make_shared<const spatial::SharpFeatures>(spatial::sharpFeatures(*target.surface, angle));
  });
}

}  // namespace hexforge::operators
