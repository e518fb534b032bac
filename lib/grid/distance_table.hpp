#pragma once
// Exact shortest-path distances (unit moves, 4-connected) from any cell to any passable target
// cell, by one BFS per target. Rows are computed lazily on first use; a row stores one 16-bit entry
// per passable cell (all 9,129 endpoint rows of the 125x150 maps: about 250 MB; every row of the
// 123x321 MovingAI warehouse-20-40-10-2-1: 974 MiB).
//
// Memory is bounded by a byte budget (`cache_bytes`, default 1 GiB, the runner's
// `distance_cache_mb`). Seven eighths of it hold pinned rows: built once, published through an
// atomic pointer and kept for the table's life, so a lookup of a pinned row is one acquire load
// and two indexed reads with no lock, and the table is safe to share read-only between threads.
// Once the pinned part is full, further rows go to a small cache of the remaining eighth (at
// least one row) with clock (second-chance) eviction; a lookup there holds a mutex while it finds,
// or rebuilds, the row and reads the entry, so no reader ever sees a row being replaced. Goals in
// these simulations are uniform over the storage cells, so which rows get pinned hardly matters;
// the clock cache serves the rows a robot reads tick after tick while it travels to one goal.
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
  static constexpr std::size_t kDefaultCacheBytes = std::size_t{1} << 30;

  explicit DistanceTable(const Grid& grid, std::size_t cache_bytes = kDefaultCacheBytes);
  ~DistanceTable();
  DistanceTable(const DistanceTable&) = delete;
  DistanceTable& operator=(const DistanceTable&) = delete;

  // Shortest-path length from `from` to `to` (both passable); kUnreachable if disconnected.
  int operator()(Cell from, Cell to) const {
    const std::uint16_t* r = pinned_[static_cast<std::size_t>(to)].load(std::memory_order_acquire);
    return r ? r[static_cast<std::size_t>(dense_[static_cast<std::size_t>(from)])]
             : lookup_slow(from, to);
  }
  // The row of `to`, built first if needed, indexed by dense_index(from): row[dense_index(from)]
  // == (*this)(from, to). nullptr when the row is not pinned (the pinned part is full): a row of
  // the clock cache can be replaced at any time, so read those through operator(). For callers
  // that read one row at many cells (one acquire load instead of one per lookup).
  const std::uint16_t* pinned_row(Cell to) const;
  std::int32_t dense_index(Cell c) const { return dense_[static_cast<std::size_t>(c)]; }
  // Builds the rows of every endpoint (storage, station, home) now, e.g. before sharing the
  // table; stops when the pinned part of the budget is full.
  void build_endpoint_rows() const;
  // Rows held now (pinned + cached) and their memory; rows evicted from the clock cache so far.
  std::size_t rows_built() const;
  std::size_t bytes() const;
  std::size_t evictions() const;
  std::size_t pinned_capacity() const { return pinned_capacity_; }
  const Grid& grid() const { return grid_; }

 private:
  int lookup_slow(Cell from, Cell to) const;
  void fill_row(Cell target, std::uint16_t* row) const;
  const std::uint16_t* pin(
      Cell target) const;  // under mutex_; nullptr when the pinned part is full

  const Grid& grid_;
  std::vector<std::int32_t> dense_;   // cell -> index among passable cells (-1 for obstacles)
  std::vector<Cell> passable_cells_;  // dense index -> cell
  std::size_t pinned_capacity_ = 0;   // rows
  mutable std::unique_ptr<std::atomic<const std::uint16_t*>[]> pinned_;
  mutable std::mutex mutex_;
  mutable std::vector<std::unique_ptr<std::uint16_t[]>> pinned_storage_;
  // The clock cache: slots of one row each, the target held by each slot (kNoCell: empty), the
  // slot of each target (-1: none), second-chance bits and the hand.
  std::size_t cache_slots_ = 0;
  mutable std::vector<std::unique_ptr<std::uint16_t[]>> cache_rows_;
  mutable std::vector<Cell> cache_target_;
  mutable std::vector<std::int32_t> cache_slot_of_;
  mutable std::vector<char> cache_referenced_;
  mutable std::size_t cache_hand_ = 0;
  mutable std::size_t evictions_ = 0;
};

}  // namespace m2m
