#pragma once
// A map with its distance table: built once per map and shared read-only between all runs of a
// sweep (DESIGN.md §3). Not movable, since the table refers to the grid.
#include <memory>

#include "grid/distance_table.hpp"
#include "grid/grid.hpp"

namespace m2m {

struct Warehouse {
  // `distance_cache_bytes` bounds the distance rows kept (grid/distance_table.hpp).
  explicit Warehouse(Grid g, std::size_t distance_cache_bytes = DistanceTable::kDefaultCacheBytes)
      : grid(std::move(g)), dist(grid, distance_cache_bytes) {}
  Warehouse(const Warehouse&) = delete;
  Warehouse& operator=(const Warehouse&) = delete;

  const Grid grid;
  const DistanceTable dist;
};

}  // namespace m2m
