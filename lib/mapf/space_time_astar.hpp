#pragma once
// The low level of PBS (Ma et al. 2019; DESIGN.md §2 "Path finding"): space-time A* for one robot
// from its start (t = 0) to its goal, with the exact DistanceTable as heuristic, avoiding the paths
// of higher-priority robots (`hard`): no vertex conflict, no swap, and target conflicts both ways:
//  - a hard robot resting at the end of its path blocks that cell forever after;
//  - the robot may only finish (arrive at its goal and stay) at time t if no hard robot occupies
//    the goal at any time >= t.
// Ties between equal f = g + h break by fewer conflicts with `soft` (robots of no priority
// relation), then larger g. Constraints and soft conflicts count only up to `window` (RHCR's
// bounded horizon, Li et al. 2021); the path always reaches the goal.
//
// The search is finite without a guessed horizon: after the time T by which every robot of both
// tables has settled, the world is static, so states (cell, t) with t > T are merged into
// (cell, T + 1) in the closed set. An unreachable goal makes the open list run dry.
//
// Most low-level calls that fail in PBS fail because a higher-priority robot comes to rest in an
// aisle or corridor and seals the goal off at some time. Such a search would otherwise visit every
// (cell, t) before T. It is cut short by a deadline per cell, computed once per call: latest(c) =
// the latest time at which a robot at c can still reach the goal when only the resting robots are
// obstacles (a resting robot blocks its cell from its arrival on). States (c, t > latest(c)) are
// dead; latest(start) < 0 fails at once. (Full mode only: in a window the blocks end at w.)
#include <cstdint>
#include <limits>
#include <vector>

#include "grid/distance_table.hpp"
#include "grid/grid.hpp"
#include "mapf/low_level_search.hpp"
#include "mapf/planner.hpp"
#include "mapf/reservation_table.hpp"
#include "mapf/search_heap.hpp"
#include "mapf/state_index.hpp"
#include "util/budget.hpp"

namespace m2m {

class SpaceTimeAStar : public LowLevelSearch {
 public:
  SpaceTimeAStar(const Grid& grid, const DistanceTable& dist);

 private:
  Path search(Cell start, Cell goal, const ReservationTable& hard, const ReservationTable& soft,
              int window, const Stopwatch* clock, double time_limit_s) override;
  struct Node {
    Cell cell;
    int t;
    int f;
    int conflicts;
    int parent;
  };
  // Fills latest_ for `goal` (see above).
  void compute_latest(Cell goal, const ReservationTable& hard);

  const Grid& grid_;
  const DistanceTable& dist_;
  std::vector<Node> nodes_;
  SearchHeap heap_;
  std::vector<char> closed_;
  StateIndex index_;  // closed/open index on (cell, time) keys
  std::vector<int> latest_, blocked_from_;
  std::vector<std::pair<int, Cell>> latest_heap_;
  std::vector<Cell> bfs_queue_;
};

}  // namespace m2m
