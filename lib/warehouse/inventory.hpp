#pragma once
// What every storage and station cell holds (nothing, or one item of a SKU) and which task has
// reserved it (DESIGN.md §1). Per-SKU lists of stored cells and the lists of empty storage and
// station cells are kept up to date, so the live start/destination sets of tasks cost O(answer).
#include <cstdint>
#include <vector>

#include "grid/grid.hpp"

namespace m2m {

inline constexpr int kNoSku = -1;
inline constexpr int kNoTask = -1;

class Inventory {
 public:
  Inventory(const Grid& grid, int num_skus);

  int num_skus() const { return num_skus_; }
  const Grid& grid() const { return *grid_; }
  int item(Cell c) const { return item_[idx(c)]; }  // SKU, or kNoSku
  bool holds_item(Cell c) const { return item(c) != kNoSku; }
  int reserved_by(Cell c) const { return reserved_[idx(c)]; }  // task id, or kNoTask
  bool reserved(Cell c) const { return reserved_by(c) != kNoTask; }

  // Puts an item on an empty storage or station cell; throws std::logic_error otherwise.
  void place(Cell c, int sku);
  // Takes the item from c and returns its SKU; throws std::logic_error if c is empty.
  int take(Cell c);
  // Reserves c for `task`; throws std::logic_error if another task holds it.
  void reserve(Cell c, int task);
  // Releases c if `task` holds it (no-op otherwise).
  void unreserve(Cell c, int task);

  // Storage cells holding an item of `sku`, empty storage cells, empty station cells
  // (unordered; reservations are not filtered out here).
  const std::vector<Cell>& storage_with(int sku) const {
    return by_sku_[static_cast<std::size_t>(sku)];
  }
  const std::vector<Cell>& empty_storage() const { return empty_storage_; }
  const std::vector<Cell>& empty_stations() const { return empty_stations_; }

  // The cells of `cells` that no task other than `task` has reserved, in increasing order.
  std::vector<Cell> unreserved(const std::vector<Cell>& cells, int task = kNoTask) const;

  int stored(int sku) const { return static_cast<int>(storage_with(sku).size()); }
  int stored_total() const { return stored_total_; }
  // Storage fill in percent (0..100), as the task stream's feedback control uses it.
  double fill_pct() const;

 private:
  static std::size_t idx(Cell c) { return static_cast<std::size_t>(c); }
  // Unordered set of cells with O(1) insert/erase through a position index per cell.
  void add(std::vector<Cell>& list, Cell c);
  void remove(std::vector<Cell>& list, Cell c);

  const Grid* grid_;
  int num_skus_;
  std::vector<int> item_, reserved_;
  std::vector<std::int32_t> pos_;  // position of a cell in the one list that holds it
  std::vector<std::vector<Cell>> by_sku_;
  std::vector<Cell> empty_storage_, empty_stations_;
  int stored_total_ = 0;
};

}  // namespace m2m
