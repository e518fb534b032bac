// Safe-interval path planning (mapf/sipp.hpp) and the safe intervals of the reservation table:
// hand-checked corridor cases (waiting inside a safe interval, goal holding, a swap forbidden,
// windows), an oracle test against space-time A* (both exact: equal costs under the same hard
// constraints on hundreds of random tiny instances), and PBS on SIPP against the validator.
#include <catch2/catch.hpp>

#include "grid/distance_table.hpp"
#include "grid_fixture.hpp"
#include "mapf/pbs.hpp"
#include "mapf/plan_validation.hpp"
#include "mapf/reservation_table.hpp"
#include "mapf/sipp.hpp"
#include "mapf/space_time_astar.hpp"
#include "util/rng.hpp"

namespace {

using m2m::Cell;
using m2m::Path;

struct Fixture {
  explicit Fixture(const std::vector<std::string>& rows)
      : grid(m2m::test::grid_from_rows(rows)),
        dist(grid),
        sipp(grid, dist),
        hard(grid.size()),
        soft(grid.size()) {}
  Cell at(int r, int c) const { return grid.at(r, c); }
  m2m::Grid grid;
  m2m::DistanceTable dist;
  m2m::Sipp sipp;
  m2m::ReservationTable hard, soft;
};

std::vector<std::pair<int, int>> intervals(const m2m::ReservationTable& table, Cell c, int limit) {
  std::vector<m2m::TimeInterval> out;
  table.safe_intervals(c, limit, out);
  std::vector<std::pair<int, int>> pairs;
  for (const auto& i : out) pairs.emplace_back(i.lo, i.hi);
  return pairs;
}

constexpr int kForever = m2m::ReservationTable::kForever;

}  // namespace

TEST_CASE("reservation table: safe intervals merge overlapping robots and honour the limit",
          "[sipp]") {
  const m2m::Grid grid = m2m::test::grid_from_rows({"....."});
  m2m::ReservationTable table(grid.size());
  // Robot 0 passes (0,2) at t = 2 and rests at (0,4) from t = 4; robot 1 waits at (0,2) over
  // t = 2..3 (overlapping robot 0) and leaves.
  const Path a = {grid.at(0, 0), grid.at(0, 1), grid.at(0, 2), grid.at(0, 3), grid.at(0, 4)};
  const Path b = {grid.at(0, 3), grid.at(0, 3), grid.at(0, 2),
                  grid.at(0, 2), grid.at(0, 1), grid.at(0, 0)};
  table.add(0, &a);
  table.add(1, &b);
  using V = std::vector<std::pair<int, int>>;
  CHECK(intervals(table, grid.at(0, 2), kForever) == V{{0, 1}, {4, kForever}});
  CHECK(intervals(table, grid.at(0, 4), kForever) == V{{0, 3}});          // rests there forever
  CHECK(intervals(table, grid.at(0, 4), 6) == V{{0, 3}, {7, kForever}});  // window 6
  CHECK(intervals(table, grid.at(0, 0), kForever) == V{{1, 4}});          // b rests from t = 5
  CHECK(intervals(table, grid.at(0, 3), 1) == V{{2, kForever}});          // b there at t 0..1 only
  CHECK(intervals(table, grid.at(0, 2), 1) == V{{0, kForever}});          // nothing before t = 2
  CHECK(table.occupied_count(grid.at(0, 2), 0, 1) == 0);
  CHECK(table.occupied_count(grid.at(0, 2), 3, 9) == 1);
  CHECK(table.occupied_count(grid.at(0, 2), 2, 2) == 2);
}

TEST_CASE("SIPP waits inside a safe interval for a crossing robot", "[sipp]") {
  // A plus: the hard robot crosses the centre (1,1) downwards at t = 1 and rests at (2,1); ours
  // crosses from (1,0) to (1,2). Straight through would meet it at the centre at t = 1, so ours
  // waits one tick at its start: cost 3.
  Fixture f({"@.@", "...", "@.@"});
  const Path hard_path = {f.at(0, 1), f.at(1, 1), f.at(2, 1)};
  f.hard.add(1, &hard_path);
  const Path p = f.sipp.find_path(f.at(1, 0), f.at(1, 2), f.hard, f.soft);
  CHECK(p == Path{f.at(1, 0), f.at(1, 0), f.at(1, 1), f.at(1, 2)});
  CHECK(m2m::validate_plan(f.grid, {f.at(1, 0), f.at(0, 1)}, {f.at(1, 2), f.at(2, 1)},
                           {p, hard_path}, 0) == "");
  // Constraints only up to the window: with w = 0 the crossing at t = 1 is not seen.
  CHECK(f.sipp.find_path(f.at(1, 0), f.at(1, 2), f.hard, f.soft, 0).size() == 3);
  // Alone: the straight path; start = goal: the start alone.
  m2m::ReservationTable none(f.grid.size());
  CHECK(f.sipp.find_path(f.at(1, 0), f.at(1, 2), none, none).size() == 3);
  CHECK(f.sipp.find_path(f.at(1, 0), f.at(1, 0), none, none) == Path{f.at(1, 0)});
}

TEST_CASE("SIPP holds the goal: it finishes only after the last hard visit", "[sipp]") {
  // 3 x 4 open grid. Ours: (0,0) -> (0,1), distance 1. The hard robot walks through (0,1) at
  // t = 4 and rests at (0,3): ours may finish at t = 5 at the earliest.
  Fixture f({"....", "....", "...."});
  const Path hard_path = {f.at(2, 3), f.at(2, 2), f.at(2, 1), f.at(1, 1),
                          f.at(0, 1), f.at(0, 2), f.at(0, 3)};
  f.hard.add(1, &hard_path);
  const Path p = f.sipp.find_path(f.at(0, 0), f.at(0, 1), f.hard, f.soft);
  REQUIRE(p.size() == 6);
  CHECK(p[4] == f.at(0, 0));
  // Of the shortest paths, the one that visits the goal first: at t = 1, then it steps back to
  // its start before the hard robot comes (the simulation serves on the first visit).
  CHECK(p[1] == f.at(0, 1));
  CHECK(m2m::validate_plan(f.grid, {f.at(0, 0), f.at(2, 3)}, {f.at(0, 1), f.at(0, 3)},
                           {p, hard_path}, 0) == "");
  // Within a window of 3 the later visit is not seen: the direct step.
  CHECK(f.sipp.find_path(f.at(0, 0), f.at(0, 1), f.hard, f.soft, 3).size() == 2);
  // A hard robot resting on the goal forever: no path (and no search through the grid).
  CHECK(f.sipp.find_path(f.at(0, 0), f.at(0, 3), f.hard, f.soft).empty());
  // In a window of 10 it blocks the goal up to t = 10 only: finish at t = 11.
  CHECK(f.sipp.find_path(f.at(0, 0), f.at(0, 3), f.hard, f.soft, 10).size() == 12);
}

TEST_CASE("SIPP never swaps with a hard robot", "[sipp]") {
  // The hard robot steps (0,1) -> (0,0) at t = 0 -> 1 and rests there. Ours, (0,0) -> (0,1),
  // must leave its start at t = 0 (it is unsafe from t = 1 on); the direct step is a swap.
  Fixture line({".."});
  const Path back = {line.at(0, 1), line.at(0, 0)};
  line.hard.add(1, &back);
  CHECK(line.sipp.find_path(line.at(0, 0), line.at(0, 1), line.hard, line.soft).empty());
  // On a 2 x 2 grid it goes around instead: (1,0) at t = 1, (1,1) at t = 2, (0,1) at t = 3.
  Fixture square({"..", ".."});
  const Path back2 = {square.at(0, 1), square.at(0, 0)};
  square.hard.add(1, &back2);
  const Path p = square.sipp.find_path(square.at(0, 0), square.at(0, 1), square.hard, square.soft);
  CHECK(p == Path{square.at(0, 0), square.at(1, 0), square.at(1, 1), square.at(0, 1)});
}

TEST_CASE("SIPP breaks ties by fewer soft conflicts", "[sipp]") {
  // Two shortest paths around a block, (0,0) -> (2,2): over the top row or down the left column.
  // A soft robot rests at (0,1) (on the top route); the search takes the other one.
  Fixture f({"...", ".@.", "..."});
  const Path soft_path = {f.at(0, 1)};
  f.soft.add(1, &soft_path);
  const Path p = f.sipp.find_path(f.at(0, 0), f.at(2, 2), f.hard, f.soft);
  REQUIRE(p.size() == 5);
  CHECK(p[1] == f.at(1, 0));
  CHECK(f.sipp.last_conflicts() == 0);
}

namespace {

// A random walk of `len` steps (waits included) from `from`.
Path random_walk(const m2m::Grid& grid, Cell from, int len, m2m::Rng& rng) {
  Path p = {from};
  for (int s = 0; s < len; ++s) {
    std::array<Cell, 4> nb;
    const int k = grid.neighbors(p.back(), nb);
    const auto pick = static_cast<int>(m2m::uniform_int(rng, 0, k));
    p.push_back(pick == k ? p.back() : nb[static_cast<std::size_t>(pick)]);
  }
  return p;
}

Cell at_time(const Path& p, int t) {
  return p[static_cast<std::size_t>(std::min<int>(t, static_cast<int>(p.size()) - 1))];
}

// Whether `p` (which then rests at its end) avoids every hard path up to the window: no vertex
// conflict, no swap.
bool respects(const Path& p, const std::vector<Path>& hard, int window) {
  int end = static_cast<int>(p.size());
  for (const Path& h : hard) end = std::max(end, static_cast<int>(h.size()));
  end = std::min(end, window);
  for (const Path& h : hard)
    for (int t = 0; t <= end; ++t) {
      if (at_time(p, t) == at_time(h, t)) return false;
      if (t > 0 && at_time(p, t) == at_time(h, t - 1) && at_time(p, t - 1) == at_time(h, t))
        return false;
    }
  return true;
}

}  // namespace

TEST_CASE("SIPP oracle: the same cost as space-time A* under the same constraints", "[sipp]") {
  int found = 0, none = 0, windowed = 0;
  for (int seed = 1; seed <= 600; ++seed) {
    m2m::Rng rng(static_cast<std::uint64_t>(seed));
    const int h = static_cast<int>(m2m::uniform_int(rng, 2, 6));
    const int w = static_cast<int>(m2m::uniform_int(rng, 2, 7));
    std::vector<std::string> rows(static_cast<std::size_t>(h),
                                  std::string(static_cast<std::size_t>(w), '.'));
    for (auto& r : rows)
      for (char& ch : r)
        if (m2m::uniform_real(rng) < 0.2) ch = '@';
    const m2m::Grid grid = m2m::test::grid_from_rows(rows);
    std::vector<Cell> free;
    for (Cell c = 0; c < grid.size(); ++c)
      if (grid.passable(c)) free.push_back(c);
    if (free.size() < 3) continue;
    auto any = [&] {
      return free[static_cast<std::size_t>(
          m2m::uniform_int(rng, 0, static_cast<std::int64_t>(free.size()) - 1))];
    };
    const Cell start = any(), goal = any();
    // Hard and soft robots on random walks; hard ones never on the start at t = 0 (PBS starts
    // are distinct). They may collide among themselves, as PBS's unrelated robots do.
    std::vector<Path> hard_paths, soft_paths;
    const int nh = static_cast<int>(m2m::uniform_int(rng, 0, 4));
    for (int i = 0; i < nh; ++i) {
      Cell from = any();
      if (from == start) continue;
      hard_paths.push_back(
          random_walk(grid, from, static_cast<int>(m2m::uniform_int(rng, 0, 12)), rng));
    }
    for (int i = 0; i < 2; ++i) soft_paths.push_back(random_walk(grid, any(), 6, rng));
    const int window = m2m::uniform_int(rng, 0, 2) == 0
                           ? static_cast<int>(m2m::uniform_int(rng, 0, 8))
                           : m2m::Sipp::kNoWindow;
    const m2m::DistanceTable dist(grid);
    m2m::ReservationTable hard(grid.size()), soft(grid.size());
    for (std::size_t i = 0; i < hard_paths.size(); ++i)
      hard.add(static_cast<int>(i), &hard_paths[i]);
    for (std::size_t i = 0; i < soft_paths.size(); ++i)
      soft.add(static_cast<int>(i), &soft_paths[i]);
    m2m::Sipp sipp(grid, dist);
    m2m::SpaceTimeAStar astar(grid, dist);
    const Path s = sipp.find_path(start, goal, hard, soft, window);
    const Path a = astar.find_path(start, goal, hard, soft, window);
    INFO("seed " << seed << " window " << window);
    REQUIRE(s.size() == a.size());
    if (s.empty()) {
      ++none;
      continue;
    }
    ++found;
    windowed += window != m2m::Sipp::kNoWindow;
    CHECK(s.front() == start);
    CHECK(s.back() == goal);
    CHECK(m2m::validate_plan(grid, {start}, {goal}, {s}, 0) == "");  // moves along edges
    CHECK(respects(s, hard_paths, window));
    // Goal holding: no hard robot at the goal after the finish (within the window).
    for (const Path& hp : hard_paths)
      for (int t = static_cast<int>(s.size()) - 1;
           t <= std::min(window, static_cast<int>(hp.size()) + 1); ++t)
        CHECK(at_time(hp, t) != goal);
  }
  INFO(found << " found, " << none << " without a path, " << windowed << " windowed");
  CHECK(found >= 300);
  CHECK(none >= 20);
  CHECK(windowed >= 50);
}

TEST_CASE("PBS on SIPP and on A*: valid plans of equal quality on random instances", "[sipp]") {
  // Random open 8 x 8 grids with 8 robots: both low levels solve, validate, and the costs are
  // within a few percent of each other in total (the searches differ in tie-breaking only).
  long long soc_sipp = 0, soc_astar = 0;
  int both = 0;
  for (int seed = 1; seed <= 60; ++seed) {
    m2m::Rng rng(static_cast<std::uint64_t>(seed));
    std::vector<std::string> rows(8, std::string(8, '.'));
    for (auto& r : rows)
      for (char& ch : r)
        if (m2m::uniform_real(rng) < 0.15) ch = '@';
    const m2m::Grid grid = m2m::test::grid_from_rows(rows);
    const m2m::DistanceTable dist(grid);
    std::vector<Cell> cells;
    for (Cell c = 0; c < grid.size(); ++c)
      if (grid.passable(c)) cells.push_back(c);
    auto draw = [&] {
      std::vector<Cell> pool = cells, out;
      while (out.size() < 8) {
        const auto j = static_cast<std::size_t>(
            m2m::uniform_int(rng, 0, static_cast<std::int64_t>(pool.size()) - 1));
        out.push_back(pool[j]);
        pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(j));
      }
      return out;
    };
    const std::vector<Cell> starts = draw(), goals = draw();
    const m2m::Budget budget{3000, std::numeric_limits<double>::infinity()};
    const m2m::PlanResult s =
        m2m::solve_pbs({&grid, &dist, starts, goals}, budget, {0, m2m::PbsLowLevel::kSipp});
    const m2m::PlanResult a =
        m2m::solve_pbs({&grid, &dist, starts, goals}, budget, {0, m2m::PbsLowLevel::kAStar});
    INFO("seed " << seed);
    if (s.success) CHECK(m2m::validate_plan(grid, starts, goals, s.paths, 0) == "");
    if (a.success) CHECK(m2m::validate_plan(grid, starts, goals, a.paths, 0) == "");
    const m2m::PlanResult w =
        m2m::solve_pbs({&grid, &dist, starts, goals}, budget, {4, m2m::PbsLowLevel::kSipp});
    if (w.success) {
      for (std::size_t i = 0; i < starts.size(); ++i) CHECK(w.paths[i].back() == goals[i]);
    }
    if (s.success && a.success) {
      ++both;
      soc_sipp += m2m::sum_of_costs(s.paths);
      soc_astar += m2m::sum_of_costs(a.paths);
    }
  }
  INFO("both solved " << both << ", SOC sipp " << soc_sipp << " astar " << soc_astar);
  CHECK(both >= 40);
  CHECK(soc_sipp * 100 <= soc_astar * 103);
  CHECK(soc_astar * 100 <= soc_sipp * 103);
}
