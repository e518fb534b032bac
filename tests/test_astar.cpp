// The low level of PBS (mapf/space_time_astar.hpp): shortest paths, avoiding higher-priority
// paths, both kinds of target conflict, the soft-conflict tie-break, windows, and failure on an
// unreachable goal without a guessed horizon.
#include <catch2/catch.hpp>

#include "grid/distance_table.hpp"
#include "grid_fixture.hpp"
#include "mapf/plan_validation.hpp"
#include "mapf/reservation_table.hpp"
#include "mapf/space_time_astar.hpp"

namespace {

using m2m::Cell;
using m2m::Path;

m2m::Grid make_grid(const std::vector<std::string>& rows) {
  return m2m::test::grid_from_rows(rows);
}

struct Fixture {
  explicit Fixture(const std::vector<std::string>& rows)
      : grid(make_grid(rows)),
        dist(grid),
        astar(grid, dist),
        hard(grid.size()),
        soft(grid.size()) {}
  Cell at(int r, int c) const { return grid.at(r, c); }
  m2m::Grid grid;
  m2m::DistanceTable dist;
  m2m::SpaceTimeAStar astar;
  m2m::ReservationTable hard, soft;
};

}  // namespace

TEST_CASE("space-time A* alone finds a shortest path", "[pbs]") {
  Fixture f({".....", ".@@@.", "....."});
  const Path p = f.astar.find_path(f.at(0, 0), f.at(2, 4), f.hard, f.soft);
  REQUIRE(p.size() == 7);  // distance 6 around the wall
  CHECK(p.front() == f.at(0, 0));
  CHECK(p.back() == f.at(2, 4));
  CHECK(m2m::validate_plan(f.grid, {f.at(0, 0)}, {f.at(2, 4)}, {p}, 0) == "");
  // Start = goal: the path is the start alone.
  CHECK(f.astar.find_path(f.at(1, 0), f.at(1, 0), f.hard, f.soft) == Path{f.at(1, 0)});
}

TEST_CASE("space-time A* avoids vertex and swap conflicts with a higher-priority path", "[pbs]") {
  // 1-wide corridor with a pocket at (1,1). The hard robot walks (0,4) -> (0,0); ours walks
  // (0,0) -> (0,4) and must wait in the pocket: it is there at t3 (when the hard robot is at
  // (0,1)), back at (0,1) at t4, then at (0,4) at t7.
  Fixture f({".....", "@.@@@"});
  const Path hard_path = {f.at(0, 4), f.at(0, 3), f.at(0, 2), f.at(0, 1), f.at(0, 0)};
  f.hard.add(1, &hard_path);
  const Path p = f.astar.find_path(f.at(0, 0), f.at(0, 4), f.hard, f.soft);
  REQUIRE(p.size() == 8);
  CHECK(p[3] == f.at(1, 1));
  CHECK(p[4] == f.at(0, 1));
  CHECK(m2m::validate_plan(f.grid, {f.at(0, 0), f.at(0, 4)}, {f.at(0, 4), f.at(0, 0)},
                           {p, hard_path}, 0) == "");
}

TEST_CASE("space-time A*: a robot resting at its goal blocks that cell forever", "[pbs]") {
  // The hard robot arrives at (0,2) at t=1 and stays. The straight path (0,0)->(0,4) would pass
  // (0,2) at t=2; the detour through row 1 has length 6.
  Fixture f({".....", "....."});
  const Path hard_path = {f.at(0, 1), f.at(0, 2)};
  f.hard.add(1, &hard_path);
  const Path p = f.astar.find_path(f.at(0, 0), f.at(0, 4), f.hard, f.soft);
  REQUIRE(p.size() == 7);
  CHECK(std::find(p.begin(), p.end(), f.at(0, 2)) == p.end());
  CHECK(m2m::validate_plan(f.grid, {f.at(0, 0), f.at(0, 1)}, {f.at(0, 4), f.at(0, 2)},
                           {p, hard_path}, 20) == "");
}

TEST_CASE("space-time A*: no finishing at a goal a higher-priority robot passes later", "[pbs]") {
  // Our goal (0,1) is one step away, but the hard robot passes it at t=3 (on its way to (1,1)),
  // so we may finish only at t >= 4: cost 4, and we are not at (0,1) at t=3.
  Fixture f({".....", "....."});
  const Path hard_path = {f.at(0, 4), f.at(0, 3), f.at(0, 2), f.at(0, 1), f.at(1, 1)};
  f.hard.add(1, &hard_path);
  const Path p = f.astar.find_path(f.at(0, 0), f.at(0, 1), f.hard, f.soft);
  REQUIRE(p.size() == 5);
  CHECK(p[3] != f.at(0, 1));
  CHECK(p.back() == f.at(0, 1));
  CHECK(m2m::validate_plan(f.grid, {f.at(0, 0), f.at(0, 4)}, {f.at(0, 1), f.at(1, 1)},
                           {p, hard_path}, 20) == "");
}

TEST_CASE("space-time A* fails when a higher-priority robot rests at the goal", "[pbs]") {
  Fixture f({"....."});
  const Path hard_path = {f.at(0, 3), f.at(0, 4)};
  f.hard.add(1, &hard_path);
  CHECK(f.astar.find_path(f.at(0, 0), f.at(0, 4), f.hard, f.soft).empty());
}

TEST_CASE("space-time A* fails, without looping, when the goal is walled off", "[pbs]") {
  // A 1-wide corridor: the hard robot comes to rest at (0,2), between us and our goal. The merged
  // time layers make the open list run dry.
  Fixture f({"......."});
  const Path hard_path = {f.at(0, 4), f.at(0, 3), f.at(0, 2)};
  f.hard.add(1, &hard_path);
  CHECK(f.astar.find_path(f.at(0, 0), f.at(0, 6), f.hard, f.soft).empty());
  CHECK(f.astar.expansions() < 100);
}

TEST_CASE("space-time A* breaks f ties by fewer soft conflicts", "[pbs]") {
  // Open 3x3; (0,0) -> (2,2) has six shortest paths. A soft robot sits at (1,1) forever and
  // another at (0,1): the chosen path must avoid both (down the left column, then right).
  Fixture f({"...", "...", "..."});
  const Path s1 = {f.at(1, 1)}, s2 = {f.at(0, 1)};
  f.soft.add(1, &s1);
  f.soft.add(2, &s2);
  const Path p = f.astar.find_path(f.at(0, 0), f.at(2, 2), f.hard, f.soft);
  CHECK(p == Path{f.at(0, 0), f.at(1, 0), f.at(2, 0), f.at(2, 1), f.at(2, 2)});
  CHECK(f.astar.last_conflicts() == 0);
}

TEST_CASE("space-time A* with a window ignores higher-priority paths after it", "[pbs]") {
  // 1-wide corridor, the hard robot rests at (0,2) from t=2 on. With w = 3 we may pass it after
  // t = 3 (the plan is only promised collision-free up to w): wait at (0,1)... in fact we must
  // not be at (0,2) at t <= 3, so the shortest such path reaches (0,2) at t=4 and (0,4) at t=6.
  Fixture f({"....."});
  const Path hard_path = {f.at(0, 4), f.at(0, 3), f.at(0, 2)};
  f.hard.add(1, &hard_path);
  const Path p = f.astar.find_path(f.at(0, 0), f.at(0, 4), f.hard, f.soft, 3);
  REQUIRE(p.size() == 7);
  CHECK(p[4] == f.at(0, 2));
  for (int t = 0; t <= 3; ++t) CHECK(p[static_cast<std::size_t>(t)] != f.at(0, 2));
  // Without the window there is no path at all.
  CHECK(f.astar.find_path(f.at(0, 0), f.at(0, 4), f.hard, f.soft).empty());
}

TEST_CASE("space-time A*: a corridor sealed by a robot coming to rest", "[pbs]") {
  //  . . . . . .    the hard robot waits in the pocket (1,2) and steps up into the corridor
  //  @ @ . @ @ @    cell (0,2), where it rests: from then on the corridor is sealed.
  Fixture f({"......", "@@.@@@"});
  // Sealed from t=3: we pass (0,2) at t=2, just in time (shortest path, length 5).
  const Path late = {f.at(1, 2), f.at(1, 2), f.at(1, 2), f.at(0, 2)};
  f.hard.add(1, &late);
  const Path p = f.astar.find_path(f.at(0, 0), f.at(0, 5), f.hard, f.soft);
  CHECK(p.size() == 6);
  // Sealed from t=2: we cannot be past (0,2) in time; the per-cell deadlines (latest(start) =
  // -1) fail the search before any expansion.
  f.hard.clear();
  const Path early = {f.at(1, 2), f.at(1, 2), f.at(0, 2)};
  f.hard.add(1, &early);
  const std::int64_t before = f.astar.expansions();
  CHECK(f.astar.find_path(f.at(0, 0), f.at(0, 5), f.hard, f.soft).empty());
  CHECK(f.astar.expansions() == before);
}
