#pragma once
// Exact shortest-path distances (unit moves, 4-connected) from any cell to any passable target
// cell, by one BFS per target. Rows are computed lazily on first use and cached; a row stores one
// 16-bit entry per passable cell, so all 9,129 endpoint rows of the 125x150 maps fit in about
// 250 MB. Lookups are O(1); the table is safe to share read-only between threads (a row is
// published once, under a lock, through an atomic pointer).
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include "grid/grid.hpp"

namespace m2m {

class DistanceTable {
 public:
  static constexpr int kUnreachable = std::numeric_limits<std::uint16_t>::max();

  explicit DistanceTable(const Grid& grid);
  ~DistanceTable();
  DistanceTable(const DistanceTable&) = delete;
  DistanceTable& operator=(const DistanceTable&) = delete;

  // Shortest-path length from `from` to `to` (both passable); kUnreachable if disconnected.
  int operator()(Cell from, Cell to) const {
    return row(to)[static_cast<std::size_t>(dense_[static_cast<std::size_t>(from)])];
  }
  // Builds the rows of every endpoint (storage, station, home) now, e.g. before sharing the table.
  void build_endpoint_rows() const;
  // Rows built so far and their memory.
  std::size_t rows_built() const;
  std::size_t bytes() const;
  const Grid& grid() const { return grid_; }

 private:
  const std::uint16_t* row(Cell target) const {
    const std::uint16_t* r =
        rows_[static_cast<std::size_t>(target)].load(std::memory_order_acquire);
    return r ? r : build_row(target);
  }
  const std::uint16_t* build_row(Cell target) const;

  const Grid& grid_;
  std::vector<std::int32_t> dense_;   // cell -> index among passable cells (-1 for obstacles)
  std::vector<Cell> passable_cells_;  // dense index -> cell
  mutable std::unique_ptr<std::atomic<const std::uint16_t*>[]> rows_;
  mutable std::mutex build_mutex_;
  mutable std::vector<std::unique_ptr<std::uint16_t[]>> storage_;
};

}  // namespace m2m
