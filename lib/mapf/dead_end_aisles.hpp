#pragma once
// The dead-end aisles of a grid: maximal chains of cells that end in a cell with one passable
// neighbour and are entered only from one junction. The restricted warehouse maps are built of
// them (1-wide storage aisles closed at one end), and two robots whose goals lie in one aisle can
// never pass each other inside it. Aisle reasoning (mapf/ecbs.hpp) decides the order in which
// such robots enter.
//
// An aisle is found from its dead end d (one passable neighbour) by walking through cells with
// exactly two passable neighbours; the first cell with three or four is the junction J, the
// chain cell next to it the entrance. Depth counts from the entrance (1) to the dead end. A
// chain whose far end is another dead end (a component that is just a path) has no junction and
// no aisle.
#include <vector>

#include "grid/grid.hpp"

namespace m2m {

class DeadEndAisles {
 public:
  struct Aisle {
    Cell junction = kNoCell;  // outside the aisle, next to its entrance
    Cell entrance = kNoCell;  // the aisle cell next to the junction (depth 1)
  };

  explicit DeadEndAisles(const Grid& grid);

  // The aisle holding cell c, or -1.
  int aisle_of(Cell c) const { return aisle_[static_cast<std::size_t>(c)]; }
  // The depth of c in its aisle (1 at the entrance), 0 outside every aisle.
  int depth(Cell c) const { return depth_[static_cast<std::size_t>(c)]; }
  const Aisle& aisle(int k) const { return aisles_[static_cast<std::size_t>(k)]; }
  int count() const { return static_cast<int>(aisles_.size()); }

 private:
  std::vector<int> aisle_, depth_;
  std::vector<Aisle> aisles_;
};

}  // namespace m2m
