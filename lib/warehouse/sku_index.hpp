#pragma once
// Nearest same-SKU item queries for M2M-wSKU (paper §IV-C): one KD-tree per SKU over the storage
// cells holding that SKU, in the L1 metric, updated on every pick and drop.
//
// Two update strategies, selectable for measurement (bench/m2m_bench.cpp, SkuIndex/*):
//  - Dynamic: nanoflann's KDTreeSingleIndexDynamicAdaptor (logarithmic forest of trees; add is
//    an insertion, remove is lazy);
//  - Rebuild: one static KDTreeSingleIndexAdaptor per SKU, rebuilt on the first query after a
//    change.
// At the paper's sizes (30 SKUs, 30% fill: a few to a few dozen items per SKU) Rebuild is the
// faster one: one pick + one drop + 100 queries take 7.0 us vs 63 us (27x50), 15.8 vs 60 us
// (61x100), 24.8 vs 60 us (125x150) (bench SkuIndex/*, results/table4.md); the dynamic forest
// pays for visiting its log2(capacity) trees on every query. Rebuild is the default.
#include <memory>
#include <vector>

#include "grid/grid.hpp"
#include "warehouse/inventory.hpp"

namespace m2m {

enum class SkuIndexMode { Dynamic, Rebuild };

class SkuIndex {
 public:
  SkuIndex(const Grid& grid, int num_skus, SkuIndexMode mode = SkuIndexMode::Rebuild);
  ~SkuIndex();
  SkuIndex(SkuIndex&&) noexcept;
  SkuIndex& operator=(SkuIndex&&) noexcept;

  // Rebuilds every tree from the inventory's stored items.
  void rebuild(const Inventory& inventory);
  // Adds an item of `sku` at c; throws std::logic_error if c already holds an indexed item.
  void add(Cell c, int sku);
  // Removes the item of `sku` at c; throws std::logic_error if there is none.
  void remove(Cell c, int sku);

  int count(int sku) const;
  // L1 distance from c to the k-th nearest stored item of `sku` (k = 1 nearest, 2 second-nearest;
  // an item at c itself counts, at distance 0); -1 if fewer than k items are stored.
  int kth_nearest_distance(Cell c, int sku, int k) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace m2m
