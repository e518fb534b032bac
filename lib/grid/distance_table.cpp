#include "grid/distance_table.hpp"

namespace m2m {

DistanceTable::DistanceTable(const Grid& grid)
    : grid_(grid),
      dense_(static_cast<std::size_t>(grid.size()), -1),
      rows_(new std::atomic<const std::uint16_t*>[static_cast<std::size_t>(grid.size())]) {
  for (Cell c = 0; c < grid.size(); ++c) {
    rows_[static_cast<std::size_t>(c)].store(nullptr, std::memory_order_relaxed);
    if (!grid.passable(c)) continue;
    dense_[static_cast<std::size_t>(c)] = static_cast<std::int32_t>(passable_cells_.size());
    passable_cells_.push_back(c);
  }
}

DistanceTable::~DistanceTable() = default;

const std::uint16_t* DistanceTable::build_row(Cell target) const {
  std::lock_guard<std::mutex> lock(build_mutex_);
  auto& slot = rows_[static_cast<std::size_t>(target)];
  if (const std::uint16_t* r = slot.load(std::memory_order_acquire)) return r;
  const std::size_t n = passable_cells_.size();
  auto row = std::make_unique<std::uint16_t[]>(n);
  std::fill(row.get(), row.get() + n, static_cast<std::uint16_t>(kUnreachable));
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
  const std::uint16_t* published = row.get();
  storage_.push_back(std::move(row));
  slot.store(published, std::memory_order_release);
  return published;
}

void DistanceTable::build_endpoint_rows() const {
  for (Cell c = 0; c < grid_.size(); ++c)
    if (grid_.is_endpoint(c)) row(c);
}

std::size_t DistanceTable::rows_built() const {
  std::lock_guard<std::mutex> lock(build_mutex_);
  return storage_.size();
}

std::size_t DistanceTable::bytes() const {
  return rows_built() * passable_cells_.size() * sizeof(std::uint16_t);
}

}  // namespace m2m
