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
//
// The order split (aisle reasoning; docs/ECBS.md): robots x and y whose goals lie in one aisle,
// y's deeper, both starting outside it. A robot's final entry is its last move from J to the
// entrance. At y's final entry x cannot be inside the aisle (it would be deeper than y, which
// never leaves again, and could never get past y to its shallower goal), so in every plan x's
// final entry comes after y's. When the current paths have x's final entry no later than y's,
// at t_y: either x enters after t_y (it is at J at some time >= t_y), or it enters by t_y (never
// at J from t_y on), and then y entered by t_y - 1 (never at J from t_y - 1 on). The current
// paths break both: x is inside from its entry <= t_y on, and y is at J at t_y - 1. Splitting on
// t_y rather than x's own entry time sends x behind y's current entry in one split; on x's time,
// x's entry moved by one step per split (27x50 / 40, seed 11 #1: 38 nodes on x's time, 11 on
// t_y).
#include <optional>
#include <vector>

#include "grid/grid.hpp"
#include "mapf/planner.hpp"

namespace m2m {

// The two children of an order split: x at `junction` at some time >= t | x not at `junction`
// from t on and y not from t - 1 on.
struct AisleOrderSplit {
  int x = -1, y = -1;
  Cell junction = kNoCell;
  int t = 0;
};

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

  // The order split of robots a and b (starts, goals and current paths; above), or empty when
  // their goals are not in one aisle, either starts inside it, or the deeper goal's robot
  // already makes its final entry first.
  std::optional<AisleOrderSplit> order_split(int a, Cell start_a, Cell goal_a, const Path& path_a,
                                             int b, Cell start_b, Cell goal_b,
                                             const Path& path_b) const;

 private:
  std::vector<int> aisle_, depth_;
  std::vector<Aisle> aisles_;
};

}  // namespace m2m
