#include "grid/distance_table.hpp"

#include <algorithm>

namespace m2m {

DistanceTable::DistanceTable(const Grid& grid, std::size_t cache_bytes)
    : grid_(grid),
      dense_(static_cast<std::size_t>(grid.size()), -1),
      pinned_(new std::atomic<const std::uint16_t*>[static_cast<std::size_t>(grid.size())]) {
  for (Cell c = 0; c < grid.size(); ++c) {
    pinned_[static_cast<std::size_t>(c)].store(nullptr, std::memory_order_relaxed);
    if (!grid.passable(c)) continue;
    dense_[static_cast<std::size_t>(c)] = static_cast<std::int32_t>(passable_cells_.size());
    passable_cells_.push_back(c);
  }
  const std::size_t row_bytes = std::max<std::size_t>(1, passable_cells_.size()) * 2;
  const std::size_t rows = cache_bytes / row_bytes;
  pinned_capacity_ = rows - rows / 8;
  cache_slots_ = std::max<std::size_t>(1, rows - pinned_capacity_);
  cache_slot_of_.assign(static_cast<std::size_t>(grid.size()), -1);
}

DistanceTable::~DistanceTable() = default;

void DistanceTable::fill_row(Cell target, std::uint16_t* row) const {
  const std::size_t n = passable_cells_.size();
  std::fill(row, row + n, static_cast<std::uint16_t>(kUnreachable));
  // BFS from the target; the grid is undirected, so d(target, c) = d(c, target).
  std::vector<Cell> queue;
  queue.reserve(n);
  queue.push_back(target);
  row[static_cast<std::size_t>(dense_[static_cast<std::size_t>(target)])] = 0;
  std::array<Cell, 4> nb;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = queue[head];
    const std::uint16_t d = row[static_cast<std::size_t>(dense_[static_cast<std::size_t>(c)])];
    const int k = grid_.neighbors(c, nb);
    for (int i = 0; i < k; ++i) {
      auto& e = row[static_cast<std::size_t>(dense_[static_cast<std::size_t>(nb[i])])];
      if (e != kUnreachable) continue;
      e = static_cast<std::uint16_t>(d + 1);
      queue.push_back(nb[i]);
    }
  }
}

const std::uint16_t* DistanceTable::pin(Cell target) const {
  auto& slot = pinned_[static_cast<std::size_t>(target)];
  if (const std::uint16_t* r = slot.load(std::memory_order_acquire)) return r;
  if (pinned_storage_.size() >= pinned_capacity_) return nullptr;
  auto row = std::make_unique<std::uint16_t[]>(passable_cells_.size());
  fill_row(target, row.get());
  const std::uint16_t* published = row.get();
  pinned_storage_.push_back(std::move(row));
  slot.store(published, std::memory_order_release);
  return published;
}

const std::uint16_t* DistanceTable::pinned_row(Cell to) const {
  if (const std::uint16_t* r =
          pinned_[static_cast<std::size_t>(to)].load(std::memory_order_acquire))
    return r;
  std::lock_guard<std::mutex> lock(mutex_);
  return pin(to);
}

int DistanceTable::lookup_slow(Cell from, Cell to) const {
  const auto from_index = static_cast<std::size_t>(dense_[static_cast<std::size_t>(from)]);
  std::lock_guard<std::mutex> lock(mutex_);
  if (const std::uint16_t* r = pin(to)) return r[from_index];
  std::int32_t& slot = cache_slot_of_[static_cast<std::size_t>(to)];
  if (slot < 0) {
    std::size_t s = 0;
    if (cache_rows_.size() < cache_slots_) {
      s = cache_rows_.size();
      cache_rows_.push_back(std::make_unique<std::uint16_t[]>(passable_cells_.size()));
      cache_target_.push_back(kNoCell);
      cache_referenced_.push_back(0);
    } else {
      // Clock: skip (and clear) recently read slots; the first unreferenced one is the victim.
      while (cache_referenced_[cache_hand_]) {
        cache_referenced_[cache_hand_] = 0;
        cache_hand_ = (cache_hand_ + 1) % cache_slots_;
      }
      s = cache_hand_;
      cache_hand_ = (cache_hand_ + 1) % cache_slots_;
      cache_slot_of_[static_cast<std::size_t>(cache_target_[s])] = -1;
      ++evictions_;
    }
    fill_row(to, cache_rows_[s].get());
    cache_target_[s] = to;
    slot = static_cast<std::int32_t>(s);
  }
  const auto s = static_cast<std::size_t>(slot);
  cache_referenced_[s] = 1;
  return cache_rows_[s][from_index];
}

void DistanceTable::build_endpoint_rows() const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (Cell c = 0; c < grid_.size(); ++c)
    if (grid_.is_endpoint(c) && !pin(c)) return;
}

std::size_t DistanceTable::rows_built() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return pinned_storage_.size() + cache_rows_.size();
}

std::size_t DistanceTable::bytes() const {
  return rows_built() * passable_cells_.size() * sizeof(std::uint16_t);
}

std::size_t DistanceTable::evictions() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return evictions_;
}

}  // namespace m2m
