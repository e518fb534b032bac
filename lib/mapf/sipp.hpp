#pragma once
// Safe-interval path planning (SIPP, Phillips & Likhachev, ICRA 2011), PBS's default low level
// (issue 11; the public PBS of Ma et al. 2019 uses it too), with the contract of
// low_level_search.hpp, the same as the space-time A*'s (space_time_astar.hpp).
//
// The algorithm. A cell's safe intervals are the maximal time intervals in which no hard robot is
// there (ReservationTable::safe_intervals). A search state is (cell, safe interval); its g is the
// earliest arrival time, which dominates every later arrival in the same interval because the
// robot can wait there. A successor of (u, [lo_u, hi_u], g) is every safe interval [lo_v, hi_v]
// of a neighbour v that overlaps [g + 1, hi_u + 1]; the robot leaves u at max(g, lo_v - 1), the
// earliest departure that lands inside the interval. A swap with a hard robot is only possible
// when the robot leaves u at hi_u (the swapping robot enters u at hi_u + 1), so that one
// departure is checked against the table's edges. The goal is reached in the goal's last safe
// interval (the one lasting forever); the heuristic is the exact DistanceTable, so the first such
// state popped is optimal and the cost equals space-time A*'s (the [sipp] oracle test checks it).
// The number of states is the number of safe intervals, so an unreachable goal fails quickly.
//
// Ties among shortest paths. The simulation serves a robot on its FIRST visit of its goal, not at
// the path's end (sim/simulation.cpp serve()), so of the shortest paths the one that first visits
// the goal earliest is preferred: a state carries that visit time, and each safe interval keeps two
// states, the earliest arrival that has visited the goal (ties: earlier visit, then fewer
// conflicts) and the earliest that has not (an unvisited state never dominates a visited one, so
// a path that passes the goal, steps aside for a hard robot and returns is kept). Keeping only the
// earliest arrival lost 1-5% of lifelong throughput against the space-time A*, whose deep-first
// tie-break reaches the goal early by itself (docs/PLANNERS.md). The earliest arrival per interval
// is always kept, so the cost stays optimal. The heap breaks ties in f by soft conflicts (robots of
// no priority relation) first, then by the first visit: a transition counts the soft robots met
// while waiting at u, at v on arrival and swapped with on the way, so the count is a heuristic,
// not the minimum over all shortest paths.
#include <cstdint>
#include <limits>
#include <vector>

#include "grid/distance_table.hpp"
#include "grid/grid.hpp"
#include "mapf/low_level_search.hpp"
#include "mapf/planner.hpp"
#include "mapf/reservation_table.hpp"
#include "mapf/search_heap.hpp"
#include "util/budget.hpp"

namespace m2m {

class Sipp : public LowLevelSearch {
 public:
  Sipp(const Grid& grid, const DistanceTable& dist);

 private:
  Path search(Cell start, Cell goal, const ReservationTable& hard, const ReservationTable& soft,
              int window, const Stopwatch* clock, double time_limit_s) override;
  struct Node {
    Cell cell;
    int interval;  // index into intervals_
    int t;         // arrival time
    int conflicts;
    int visit;  // first arrival at the goal, or max int
    int parent;
  };
  // The safe intervals of c in this search, computed on first use: [first, first + count) in
  // intervals_.
  std::pair<int, int> intervals_of(Cell c, const ReservationTable& hard, int window);

  const Grid& grid_;
  const DistanceTable& dist_;
  std::vector<Node> nodes_;
  SearchHeap heap_;
  std::vector<char> closed_;             // by node
  std::vector<TimeInterval> intervals_;  // this search's safe intervals, grouped by cell
  std::vector<int> best_;  // by 2 * interval (+1: not visited the goal): earliest arrival, or -1
  std::vector<std::uint32_t> cell_stamp_;
  std::vector<int> cell_first_, cell_count_;
  std::uint32_t stamp_ = 0;
};

}  // namespace m2m
