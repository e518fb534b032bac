// The service-rate bound (sim/service_rate_bound.hpp) on hand-made grids, against the values
// worked out by hand.
#include <catch2/catch.hpp>

#include "sim/service_rate_bound.hpp"

using namespace m2m;

namespace {

// One row per string: 's' station, 'e' storage, '@' obstacle, '.' free.
Grid grid_of(const std::vector<std::string>& rows) {
  Grid g;
  g.height = static_cast<int>(rows.size());
  g.width = static_cast<int>(rows[0].size());
  for (const std::string& row : rows)
    for (const char ch : row)
      g.cells.push_back(ch == 's'   ? CellKind::Station
                        : ch == 'e' ? CellKind::Storage
                        : ch == '@' ? CellKind::Obstacle
                                    : CellKind::Free);
  finalize_grid(g);
  return g;
}

}  // namespace

TEST_CASE("The service-rate bound: min(robots, stations) over the shortest trip + pick + place",
          "[release_bound]") {
  // Stations in column 0, storage in column 4: the shortest trip is 4 moves.
  const Grid g = grid_of({"s...e", "s...e", "....e"});
  const ServiceRateBound b = service_rate_bound(g, 5, 0, 0);
  CHECK(b.shortest_trip == 4);
  CHECK(b.in_progress == 2);  // two stations
  CHECK(b.tasks_per_tick == 0.5);
  const ServiceRateBound one = service_rate_bound(g, 1, 1, 3);
  CHECK(one.in_progress == 1);
  CHECK(one.tasks_per_tick == 1.0 / 8.0);
  // No storage reachable from a station: no bound.
  CHECK(service_rate_bound(grid_of({"s@e"}), 3, 0, 0).shortest_trip == 0);
}
