#pragma once
// The projection's one way to move a vertex: towards where it should go, the step halved
// (up to `halvings` times, else the vertex stays) until no hex around it would fall below
// the quality floor, or below what it had when it already was; never inverting one that
// was not. With `free` the whole step is taken, whatever it does to the hexes (the run
// then records that it may invert elements).

#include <array>
#include <vector>

#include "hexforge/kernel/transaction.hpp"

namespace hexforge::operators {

class GuardedMoves {
 public:
  GuardedMoves(kernel::Transaction& tx, double floor, bool free, int halvings = 5)
      : tx_(tx), floor_(floor), free_(free), halvings_(halvings) {}
  // The fraction of the step taken: 1, 1/2, … or 0 (the vertex stayed).
  double move(kernel::VertexId v, const kernel::Vec3& to);
  std::size_t moved() const { return moved_; }
  std::size_t held() const { return held_; }  // moves that could take no step at all

 private:
  struct Around {
    kernel::HexId hex;
    int corner;
    double before;
    std::array<kernel::Vec3, 8> corners;
  };
  std::vector<Around> around_;  // scratch, kept between moves
  kernel::Transaction& tx_;
  double floor_;
  bool free_;
  int halvings_;
  std::size_t moved_ = 0, held_ = 0;
};

}  // namespace hexforge::operators
