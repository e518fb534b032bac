#pragma once
// The paths of other robots as the low level of PBS sees them (DESIGN.md §2 "Path finding"). The
// reservation structure decides PBS's speed on the 1-wide aisles of the restricted maps, so it is
// flat: per cell a short list of occupancy intervals [t0, t1] (a robot waiting at a cell is one
// interval), the last interval of a path lasting forever (goal holding: a robot that has arrived
// stays). Queries scan one cell's list, which holds a handful of entries in practice.
#include <limits>
#include <utility>
#include <vector>

#include "grid/grid.hpp"
#include "mapf/planner.hpp"

namespace m2m {

// A closed time interval [lo, hi]; hi = ReservationTable::kForever for "from lo on".
struct TimeInterval {
  int lo, hi;
};

class ReservationTable {
 public:
  static constexpr int kForever = std::numeric_limits<int>::max();

  explicit ReservationTable(int num_cells);

  // Empties the table; costs the number of cells touched since the last clear.
  void clear();
  // Adds robot `agent`'s path. The table keeps a pointer: the path must outlive its use.
  void add(int agent, const Path* path);

  // Robots at cell c at time t.
  int vertex_count(Cell c, int t) const;
  // Robots moving to -> from during t -> t+1 (they would swap with a move from -> to).
  int edge_count(Cell from, Cell to, int t) const;
  // The last time <= limit at which some robot is at c (limit if one rests there by then); -1 if
  // none.
  int last_occupied(Cell c, int limit) const;
  // Robots at cell c at some time in [t0, t1].
  int occupied_count(Cell c, int t0, int t1) const;
  // Appends to `out`, in increasing order, the maximal intervals of times at which no robot is at
  // c (SIPP's safe intervals, Phillips & Likhachev 2011), counting only occupancy at times <=
  // limit: the last interval always lasts forever unless a robot rests at c from a time <= limit
  // on with limit = kForever.
  void safe_intervals(Cell c, int limit, std::vector<TimeInterval>& out) const;
  // The time by which every robot of the table has reached its last cell (0 when empty): after it
  // nothing changes.
  int settle_time() const { return settle_time_; }
  bool empty() const { return touched_.empty(); }
  // (cell, t0) for every robot resting at its last cell from t0 on.
  const std::vector<std::pair<Cell, int>>& resting() const { return resting_; }

 private:
  struct Entry {
    int t0, t1;
    int agent;
  };
  Cell position(int agent, int t) const;

  std::vector<std::vector<Entry>> cells_;
  std::vector<Cell> touched_;
  std::vector<const Path*> paths_;  // by agent id
  std::vector<std::pair<Cell, int>> resting_;
  int settle_time_ = 0;
};

}  // namespace m2m
