#include "sim/service_rate_bound.hpp"

#include <algorithm>
#include <vector>

#include "grid/multi_source_bfs.hpp"

namespace m2m {

namespace {

// Shortest distance from any station to any storage cell: one search from all stations at once,
// which ends at the first storage cell it reaches (0 when none is reachable).
int shortest_station_storage_trip(const Grid& grid) {
  std::vector<char> storage(static_cast<std::size_t>(grid.size()), 0);
  for (const Cell c : grid.storage) storage[static_cast<std::size_t>(c)] = 1;
  int trip = 0;
  MultiSourceBfs(grid).run(grid.stations, [&](Cell c, int d) {
    if (!storage[static_cast<std::size_t>(c)]) return false;
    trip = d;
    return true;
  });
  return trip;
}

}  // namespace

ServiceRateBound service_rate_bound(const Grid& grid, int robots, int pick_ticks, int place_ticks) {
  ServiceRateBound b;
  b.shortest_trip = shortest_station_storage_trip(grid);
  b.in_progress = std::min(robots, static_cast<int>(grid.stations.size()));
  if (b.shortest_trip > 0)
    b.tasks_per_tick =
        static_cast<double>(b.in_progress) / (b.shortest_trip + pick_ticks + place_ticks);
  return b;
}

}  // namespace m2m
