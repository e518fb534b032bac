// DistanceTable (grid/distance_table.hpp) under a byte budget: pinned rows up to 7/8 of it, then a
// clock cache. Every distance must be exact whatever the budget, evictions included, also when
// two threads read one table at once; the rows held never exceed the budget.
#include <catch2/catch.hpp>
#include <thread>
#include <vector>

#include "grid/distance_table.hpp"
#include "grid/layouts.hpp"
#include "util/rng.hpp"

using namespace m2m;

namespace {

std::vector<Cell> passable_cells(const Grid& g) {
  std::vector<Cell> out;
  for (Cell c = 0; c < g.size(); ++c)
    if (g.passable(c)) out.push_back(c);
  return out;
}

// Random (from, to) pairs, checked against an unbounded table; returns the mismatches.
int mismatches(const DistanceTable& bounded, const DistanceTable& exact,
               const std::vector<Cell>& cells, std::uint64_t seed, int lookups) {
  Rng rng(seed);
  int bad = 0;
  const auto n = static_cast<std::int64_t>(cells.size()) - 1;
  for (int k = 0; k < lookups; ++k) {
    const Cell a = cells[static_cast<std::size_t>(uniform_int(rng, 0, n))];
    const Cell b = cells[static_cast<std::size_t>(uniform_int(rng, 0, n))];
    bad += bounded(a, b) != exact(a, b);
  }
  return bad;
}

}  // namespace

TEST_CASE("A distance table under a small budget stays exact and bounded", "[distance]") {
  const Grid g = make_layout("restricted", 27, 50);
  const std::vector<Cell> cells = passable_cells(g);
  const std::size_t row_bytes = cells.size() * sizeof(std::uint16_t);
  const DistanceTable exact(g);
  // 16 rows: 14 pinned, 2 in the clock cache; the lookups touch hundreds of targets.
  const DistanceTable bounded(g, 16 * row_bytes);
  CHECK(bounded.pinned_capacity() == 14);
  CHECK(mismatches(bounded, exact, cells, 1, 20000) == 0);
  CHECK(bounded.rows_built() == 16);
  CHECK(bounded.bytes() == 16 * row_bytes);
  CHECK(bounded.evictions() > 1000);
  bounded.build_endpoint_rows();  // the pinned part is full already: nothing more is built
  CHECK(bounded.rows_built() == 16);
}

TEST_CASE("A budget below two rows still answers every lookup", "[distance]") {
  const Grid g = make_layout("open", 27, 50);
  const std::vector<Cell> cells = passable_cells(g);
  const DistanceTable exact(g);
  const DistanceTable tiny(g, 1);
  CHECK(tiny.pinned_capacity() == 0);
  CHECK(mismatches(tiny, exact, cells, 2, 2000) == 0);
  CHECK(tiny.rows_built() == 1);
}

TEST_CASE("The default budget pins every endpoint row of the paper's maps", "[distance]") {
  const Grid g = make_layout("open", 61, 100);
  const DistanceTable table(g);
  table.build_endpoint_rows();
  const std::size_t endpoints = g.storage.size() + g.stations.size() + g.homes.size();
  CHECK(table.rows_built() == endpoints);
  CHECK(table.evictions() == 0);
}

TEST_CASE("Two threads reading one bounded table see exact distances", "[distance]") {
  const Grid g = make_layout("restricted", 27, 50);
  const std::vector<Cell> cells = passable_cells(g);
  const DistanceTable exact(g);
  exact.build_endpoint_rows();
  const DistanceTable bounded(g, 24 * cells.size() * sizeof(std::uint16_t));
  int bad[2] = {0, 0};
  std::thread a([&] { bad[0] = mismatches(bounded, exact, cells, 3, 20000); });
  std::thread b([&] { bad[1] = mismatches(bounded, exact, cells, 4, 20000); });
  a.join();
  b.join();
  CHECK(bad[0] == 0);
  CHECK(bad[1] == 0);
}

TEST_CASE("A pinned row reads the same distances as the lookup, and is withheld when unpinned",
          "[distance]") {
  const Grid g = make_layout("restricted", 27, 50);
  const std::vector<Cell> cells = passable_cells(g);
  const DistanceTable table(g);
  const DistanceTable tiny(g, 1);
  for (const Cell to : {cells.front(), cells[cells.size() / 2], cells.back()}) {
    const std::uint16_t* row = table.pinned_row(to);
    REQUIRE(row != nullptr);
    CHECK(table.pinned_row(to) == row);  // built once
    int mismatched = 0;
    for (const Cell from : cells) mismatched += row[table.dense_index(from)] != table(from, to);
    CHECK(mismatched == 0);
    CHECK(tiny.pinned_row(to) == nullptr);  // no pinned part: a cached row may be replaced
  }
}
