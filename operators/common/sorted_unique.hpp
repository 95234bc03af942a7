#pragma once
// Ascending, distinct: the order refineHexes wants, and the one way the operators dedupe
// id lists (hexes, vertices).

#include <algorithm>
#include <vector>

namespace hexforge::operators {

template <class T>
std::vector<T> sortedUnique(std::vector<T> ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

}  // namespace hexforge::operators
