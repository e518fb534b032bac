// The SKU index (paper §IV-C): nanoflann L1 KD-trees against brute force.
#include <algorithm>
#include <catch2/catch.hpp>
#include <map>

#include "util/rng.hpp"
#include "warehouse/inventory.hpp"
#include "warehouse/sku_index.hpp"

namespace m2m {
namespace {

Grid storage_grid(int height, int width) {
  Grid g;
  g.height = height;
  g.width = width;
  g.cells.assign(static_cast<std::size_t>(height * width), CellKind::Storage);
  finalize_grid(g);
  return g;
}

int brute_kth(const Grid& g, const std::map<Cell, int>& items, Cell c, int sku, int k) {
  std::vector<int> d;
  for (const auto& [cell, s] : items)
    if (s == sku) d.push_back(g.manhattan(c, cell));
  if (static_cast<int>(d.size()) < k) return -1;
  std::sort(d.begin(), d.end());
  return d[static_cast<std::size_t>(k - 1)];
}

void check_all(const Grid& g, const SkuIndex& index, const std::map<Cell, int>& items, int skus,
               Rng& rng) {
  for (int sku = 0; sku < skus; ++sku) {
    int n = 0;
    for (const auto& kv : items) n += kv.second == sku;
    REQUIRE(index.count(sku) == n);
  }
  for (int q = 0; q < 25; ++q) {
    const Cell c = static_cast<Cell>(uniform_int(rng, 0, g.size() - 1));
    const int sku = static_cast<int>(uniform_int(rng, 0, skus - 1));
    for (int k = 1; k <= 3; ++k)
      REQUIRE(index.kth_nearest_distance(c, sku, k) == brute_kth(g, items, c, sku, k));
  }
}

}  // namespace

TEST_CASE("SkuIndex distances equal brute force through adds and removes", "[sku]") {
  for (const SkuIndexMode mode : {SkuIndexMode::Dynamic, SkuIndexMode::Rebuild}) {
    Rng rng(mode == SkuIndexMode::Dynamic ? 1 : 2);
    for (int round = 0; round < 20; ++round) {
      const Grid g = storage_grid(static_cast<int>(uniform_int(rng, 1, 30)),
                                  static_cast<int>(uniform_int(rng, 1, 40)));
      const int skus = static_cast<int>(uniform_int(rng, 1, 6));
      SkuIndex index(g, skus, mode);
      std::map<Cell, int> items;
      for (int op = 0; op < 300; ++op) {
        const Cell c = static_cast<Cell>(uniform_int(rng, 0, g.size() - 1));
        const auto it = items.find(c);
        if (it == items.end()) {
          const int sku = static_cast<int>(uniform_int(rng, 0, skus - 1));
          index.add(c, sku);
          items[c] = sku;
        } else {
          index.remove(c, it->second);
          items.erase(it);
        }
        if (op % 20 == 0) check_all(g, index, items, skus, rng);
      }
      check_all(g, index, items, skus, rng);
    }
  }
}

TEST_CASE("SkuIndex by hand: the item itself is the nearest", "[sku]") {
  const Grid g = storage_grid(5, 5);
  SkuIndex index(g, 2);
  index.add(g.at(0, 0), 0);
  index.add(g.at(2, 3), 0);
  index.add(g.at(4, 4), 1);
  CHECK(index.kth_nearest_distance(g.at(0, 0), 0, 1) == 0);
  CHECK(index.kth_nearest_distance(g.at(0, 0), 0, 2) == 5);
  CHECK(index.kth_nearest_distance(g.at(0, 0), 0, 3) == -1);
  CHECK(index.kth_nearest_distance(g.at(0, 0), 1, 1) == 8);
  CHECK(index.count(0) == 2);
  CHECK_THROWS_AS(index.add(g.at(0, 0), 1), std::logic_error);
  CHECK_THROWS_AS(index.remove(g.at(1, 1), 0), std::logic_error);
  index.remove(g.at(0, 0), 0);
  CHECK(index.kth_nearest_distance(g.at(0, 0), 0, 1) == 5);
  CHECK(index.count(1) == 1);
}

TEST_CASE("SkuIndex rebuilds from an inventory", "[sku]") {
  const Grid g = storage_grid(6, 7);
  Inventory inventory(g, 3);
  Rng rng(3);
  std::map<Cell, int> items;
  for (const Cell c : g.storage)
    if (uniform_real(rng) < 0.4) {
      const int sku = static_cast<int>(uniform_int(rng, 0, 2));
      inventory.place(c, sku);
      items[c] = sku;
    }
  for (const SkuIndexMode mode : {SkuIndexMode::Dynamic, SkuIndexMode::Rebuild}) {
    SkuIndex index(g, 3, mode);
    index.add(g.at(0, 0), 2);  // dropped by the rebuild
    index.rebuild(inventory);
    check_all(g, index, items, 3, rng);
  }
}

}  // namespace m2m
