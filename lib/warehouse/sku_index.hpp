#pragma once
// Nearest same-SKU item queries for M2M-wSKU (paper §IV-C): one KD-tree per SKU over the storage
// cells holding that SKU, in the L1 metric, updated on every pick and drop.
#include <memory>
#include <vector>

#include "grid/grid.hpp"
#include "warehouse/inventory.hpp"

namespace m2m {

class SkuIndex {
 public:
  SkuIndex(const Grid& grid, int num_skus);
  ~SkuIndex();
  SkuIndex(SkuIndex&&) noexcept;
  SkuIndex& operator=(SkuIndex&&) noexcept;

  // Rebuilds every tree from the inventory's stored items.
  void rebuild(const Inventory& inventory);
  void add(Cell c, int sku);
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
