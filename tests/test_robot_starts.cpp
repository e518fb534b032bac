// Robot start cells: homes first, then free travel cells, all distinct (robot_starts.hpp).
#include <catch2/catch.hpp>
#include <set>

#include "grid/layouts.hpp"
#include "sim/robot_starts.hpp"

using namespace m2m;

TEST_CASE("Robots start on distinct homes, then on free travel cells", "[sim]") {
  const Grid grid = load_map_spec("restricted").grid;  // 93 homes, 207 free cells
  REQUIRE(robot_capacity(grid) == 300);
  for (const int count : {1, 40, 93, 94, 200, 300}) {
    Rng rng(7);
    const std::vector<Cell> starts = draw_robot_starts(grid, count, rng);
    REQUIRE(starts.size() == static_cast<std::size_t>(count));
    CHECK(std::set<Cell>(starts.begin(), starts.end()).size() == starts.size());
    for (int i = 0; i < count; ++i) {
      const CellKind want = i < 93 ? CellKind::Home : CellKind::Free;
      CHECK(grid.kind(starts[static_cast<std::size_t>(i)]) == want);
    }
  }
  // A larger fleet keeps the smaller fleet's draw as its prefix (so runs with robots <= homes
  // are unchanged by the free-cell extension).
  Rng a(11), b(11);
  const auto small = draw_robot_starts(grid, 40, a);
  const auto large = draw_robot_starts(grid, 250, b);
  CHECK(std::vector<Cell>(large.begin(), large.begin() + 40) == small);
  Rng c(3);
  CHECK_THROWS_WITH(draw_robot_starts(grid, 301, c),
                    "301 robots do not fit the 93 home cells and 207 free travel cells of map "
                    "'restricted-27x50'");
}
