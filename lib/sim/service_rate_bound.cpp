#include "sim/service_rate_bound.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace m2m {

namespace {

// Shortest distance from any station to any storage cell: one BFS from all stations at once.
int shortest_station_storage_trip(const Grid& grid) {
  std::vector<int> dist(static_cast<std::size_t>(grid.size()), -1);
  std::vector<char> storage(static_cast<std::size_t>(grid.size()), 0);
  for (const Cell c : grid.storage) storage[static_cast<std::size_t>(c)] = 1;
  std::vector<Cell> queue(grid.stations.begin(), grid.stations.end());
  for (const Cell c : queue) dist[static_cast<std::size_t>(c)] = 0;
  std::array<Cell, 4> nb;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = queue[head];
    const int d = dist[static_cast<std::size_t>(c)];
    if (storage[static_cast<std::size_t>(c)]) return d;  // BFS order: the first is the nearest
    const int k = grid.neighbors(c, nb);
    for (int i = 0; i < k; ++i) {
      int& e = dist[static_cast<std::size_t>(nb[i])];
      if (e >= 0) continue;
      e = d + 1;
      queue.push_back(nb[i]);
    }
  }
  return 0;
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
