#pragma once
// An upper bound on the tasks per tick a fleet can complete on a warehouse, even with no
// congestion at all, to warn about release rates that can never be served (issue 12).
//
// Every task carries one item between a station and a storage cell (an inbound task from its
// station to an empty storage cell, an outbound one from a storage cell to an empty station), so
// serving it takes at least L = the shortest station-storage distance in moves, plus the pick
// and place ticks, during which one robot and one station are held (a task reserves its
// station while it is allocated). At most min(robots, stations) tasks are thus in progress at
// once, and each lasts at least L + pick + place ticks:
//
//   rate <= min(robots, stations) / (L + pick_ticks + place_ticks)
//
// The bound ignores the approach to the start, so real throughput is lower; a release rate
// above it makes the open-task pool grow without end (up to max_active) whatever the planner.
#include "grid/grid.hpp"

namespace m2m {

struct ServiceRateBound {
  int shortest_trip = 0;  // L: least moves from a station to a storage cell (0: none reachable)
  int in_progress = 0;    // min(robots, stations)
  double tasks_per_tick = 0.0;
};

ServiceRateBound service_rate_bound(const Grid& grid, int robots, int pick_ticks, int place_ticks);

}  // namespace m2m
