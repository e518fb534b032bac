#include "warehouse/inventory.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace m2m {

Inventory::Inventory(const Grid& grid, int num_skus)
    : grid_(&grid),
      num_skus_(num_skus),
      item_(static_cast<std::size_t>(grid.size()), kNoSku),
      reserved_(static_cast<std::size_t>(grid.size()), kNoTask),
      pos_(static_cast<std::size_t>(grid.size()), -1),
      by_sku_(static_cast<std::size_t>(num_skus)) {
  for (const Cell c : grid.storage) add(empty_storage_, c);
  for (const Cell c : grid.stations) add(empty_stations_, c);
}

void Inventory::add(std::vector<Cell>& list, Cell c) {
  pos_[idx(c)] = static_cast<std::int32_t>(list.size());
  list.push_back(c);
}

void Inventory::remove(std::vector<Cell>& list, Cell c) {
  const auto p = static_cast<std::size_t>(pos_[idx(c)]);
  const Cell last = list.back();
  list[p] = last;
  pos_[idx(last)] = static_cast<std::int32_t>(p);
  list.pop_back();
  pos_[idx(c)] = -1;
}

void Inventory::place(Cell c, int sku) {
  const CellKind k = grid_->kind(c);
  if (k != CellKind::Storage && k != CellKind::Station)
    throw std::logic_error("place: cell " + std::to_string(c) +
                           " is not a storage or station cell");
  if (sku < 0 || sku >= num_skus_) throw std::logic_error("place: bad SKU " + std::to_string(sku));
  if (holds_item(c)) throw std::logic_error("place: cell " + std::to_string(c) + " is occupied");
  item_[idx(c)] = sku;
  if (k == CellKind::Storage) {
    remove(empty_storage_, c);
    add(by_sku_[static_cast<std::size_t>(sku)], c);
    ++stored_total_;
  } else {
    remove(empty_stations_, c);
  }
}

int Inventory::take(Cell c) {
  if (!holds_item(c)) throw std::logic_error("take: cell " + std::to_string(c) + " is empty");
  const int sku = item_[idx(c)];
  item_[idx(c)] = kNoSku;
  if (grid_->kind(c) == CellKind::Storage) {
    remove(by_sku_[static_cast<std::size_t>(sku)], c);
    add(empty_storage_, c);
    --stored_total_;
  } else {
    add(empty_stations_, c);
  }
  return sku;
}

void Inventory::reserve(Cell c, int task) {
  const int holder = reserved_[idx(c)];
  if (holder != kNoTask && holder != task)
    throw std::logic_error("reserve: cell " + std::to_string(c) + " is reserved by task " +
                           std::to_string(holder) + ", not free for task " + std::to_string(task));
  reserved_[idx(c)] = task;
}

void Inventory::unreserve(Cell c, int task) {
  if (reserved_[idx(c)] == task) reserved_[idx(c)] = kNoTask;
}

std::vector<Cell> Inventory::unreserved(const std::vector<Cell>& cells, int task) const {
  std::vector<Cell> out;
  out.reserve(cells.size());
  for (const Cell c : cells)
    if (reserved_by(c) == kNoTask || reserved_by(c) == task) out.push_back(c);
  std::sort(out.begin(), out.end());
  return out;
}

double Inventory::fill_pct() const {
  return grid_->storage.empty()
             ? 0.0
             : 100.0 * stored_total_ / static_cast<double>(grid_->storage.size());
}

}  // namespace m2m
