// PIBT (mapf/pibt.hpp) and the `pibt` planner plugin: hand-checked steps (priority inheritance,
// backtracking, no swaps, the dead-end swap operation), random lifelong steps checked by the
// simulator's tick validation, a one-shot instance stepped to completion and checked by
// validate_plan, determinism, and the plugin's contract (paths of two cells, valid for one tick,
// window > 1 rejected).
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "grid/distance_table.hpp"
#include "grid/layouts.hpp"
#include "grid_fixture.hpp"
#include "mapf/pibt.hpp"
#include "mapf/pibt_planner.hpp"
#include "mapf/plan_validation.hpp"
#include "sim/tick_validation.hpp"
#include "util/input_error.hpp"

using namespace m2m;

namespace {

// A seed whose first two tie-breakers rank robot 0 above robot 1 (checked where used), so that a
// first step plans robot 0 first.
constexpr std::uint64_t kZeroFirst = 2;

// Distinct random cells among the passable ones.
std::vector<Cell> distinct_cells(const Grid& grid, std::size_t n, Rng& rng) {
  std::vector<Cell> free;
  for (Cell c = 0; c < grid.size(); ++c)
    if (grid.passable(c)) free.push_back(c);
  for (std::size_t i = 0; i < n; ++i)
    std::swap(free[i],
              free[static_cast<std::size_t>(uniform_int(
                  rng, static_cast<std::int64_t>(i), static_cast<std::int64_t>(free.size()) - 1))]);
  free.resize(n);
  return free;
}

}  // namespace

TEST_CASE("A robot pushes a parked robot along a corridor by priority inheritance", "[pibt]") {
  const Grid g = test::grid_from_rows({"....."});
  const DistanceTable d(g);
  Pibt pibt(g, d, {}, kZeroFirst);
  // Robot 0 at column 0 heads for column 4; robot 1 is parked on its goal, column 1.
  const std::vector<Cell> next = pibt.step({0, 1}, {4, 1});
  REQUIRE(pibt.priorities()[0] > pibt.priorities()[1]);
  CHECK(next == std::vector<Cell>{1, 2});
}

TEST_CASE("A pushed robot backtracks from a cell it cannot free", "[pibt]") {
  // Column 1 of row 0 is a dead end holding robot 2 on its goal. Robot 1, pushed off (1,1) by
  // robot 0, cannot push robot 2 into its own cell and so goes right.
  const Grid g = test::grid_from_rows({"@.@", "..."});
  const DistanceTable d(g);
  Pibt pibt(g, d, {}, kZeroFirst);
  const Cell left = g.at(1, 0), mid = g.at(1, 1), right = g.at(1, 2), top = g.at(0, 1);
  const std::vector<Cell> next = pibt.step({left, mid, top}, {right, mid, top});
  REQUIRE(pibt.priorities()[0] > pibt.priorities()[1]);
  CHECK(next == std::vector<Cell>{mid, right, top});
}

TEST_CASE("Two robots wanting each other's cells never swap", "[pibt]") {
  const Grid g = test::grid_from_rows({".."});
  const DistanceTable d(g);
  for (const bool swap : {false, true}) {
    Pibt pibt(g, d, PibtOptions{swap}, kZeroFirst);
    for (int t = 0; t < 5; ++t) CHECK(pibt.step({0, 1}, {1, 0}) == std::vector<Cell>{0, 1});
  }
}

TEST_CASE("The swap operation leads a robot out of a dead-end aisle; plain PIBT waits forever",
          "[pibt]") {
  // A one-wide aisle (column 1, rows 1-3) below a corridor. Robot 0 must reach the aisle's end,
  // where robot 1 stands; robot 1 must leave for the corridor's left end. Robot 0 ranks first
  // (kZeroFirst) and, neither being on its goal, stays first: plain PIBT keeps it waiting in front
  // of robot 1, which has nowhere to go.
  const Grid g = test::grid_from_rows({"...", "@.@", "@.@", "@.@"});
  const DistanceTable d(g);
  const std::vector<Cell> goals{g.at(3, 1), g.at(0, 0)};
  for (const bool swap : {false, true}) {
    Pibt pibt(g, d, PibtOptions{swap}, kZeroFirst);
    std::vector<Cell> cells{g.at(2, 1), g.at(3, 1)};
    int reached = -1;
    for (int t = 0; t < 50 && reached < 0; ++t) {
      const std::vector<Cell> next = pibt.step(cells, goals);
      REQUIRE(validate_tick(g, cells, next).empty());
      cells = next;
      if (cells == goals) reached = t + 1;
    }
    if (swap) {
      // Out together (2 ticks), robot 0 steps aside at the junction (1), robot 1 out of the way
      // and robot 0 back down the aisle (3 + 1).
      CHECK(reached > 0);
      CHECK(reached <= 10);
    } else {
      CHECK(reached < 0);
      CHECK(cells == std::vector<Cell>{g.at(2, 1), g.at(3, 1)});
    }
  }
}

TEST_CASE("Random lifelong PIBT steps are always legal ticks", "[pibt]") {
  const Grid maze =
      test::grid_from_rows({"......", ".@@.@.", "...@..", "@.@...", "...@@.", ".@...."}, "maze");
  const Grid restricted = make_layout("restricted", 27, 50);
  struct Case {
    const Grid* grid;
    std::size_t robots;
  };
  for (const Case c : {Case{&maze, 12}, Case{&restricted, 60}}) {
    for (const bool swap : {false, true}) {
      DYNAMIC_SECTION(c.grid->name << ", swap " << swap) {
        const Grid& g = *c.grid;
        const DistanceTable d(g);
        Rng rng(11);
        Pibt pibt(g, d, PibtOptions{swap}, 3);
        std::vector<Cell> cells = distinct_cells(g, c.robots, rng);
        std::vector<Cell> goals = distinct_cells(g, c.robots, rng);
        int arrivals = 0;
        for (int t = 0; t < 300; ++t) {
          const std::vector<Cell> next = pibt.step(cells, goals);
          const std::string error = validate_tick(g, cells, next);
          if (!error.empty()) FAIL("step " << t << ": " << error);
          cells = next;
          // Lifelong: an arrived robot gets a fresh random goal (goals need not be distinct).
          for (std::size_t i = 0; i < cells.size(); ++i)
            if (cells[i] == goals[i]) {
              ++arrivals;
              goals[i] = distinct_cells(g, 1, rng)[0];
            }
        }
        // Plain PIBT gets stuck in the maze's dead ends; with the swap robots keep arriving.
        if (swap) CHECK(arrivals > static_cast<int>(c.robots));
      }
    }
  }
}

TEST_CASE("A one-shot instance stepped repeatedly reaches every goal with a valid plan", "[pibt]") {
  const Grid g = test::grid_from_rows(
      {"........", "..@@....", "........", "....@@..", "..@.....", "........"}, "open");
  const DistanceTable d(g);
  Rng rng(5);
  const std::vector<Cell> starts = distinct_cells(g, 16, rng);
  const std::vector<Cell> goals = distinct_cells(g, 16, rng);
  Pibt pibt(g, d, {}, 9);
  std::vector<Path> paths(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) paths[i] = {starts[i]};
  std::vector<Cell> cells = starts;
  int t = 0;
  for (; t < 200 && cells != goals; ++t) {
    cells = pibt.step(cells, goals);
    for (std::size_t i = 0; i < cells.size(); ++i) paths[i].push_back(cells[i]);
  }
  REQUIRE(cells == goals);
  CHECK(t <= 200);
  CHECK(validate_plan(g, starts, goals, paths, t) == "");
}

TEST_CASE("Same seed gives the same PIBT steps", "[pibt]") {
  const Grid g = make_layout("restricted", 27, 50);
  const DistanceTable d(g);
  auto run = [&](std::uint64_t seed) {
    Rng rng(2);
    std::vector<Cell> cells = distinct_cells(g, 40, rng);
    const std::vector<Cell> goals = distinct_cells(g, 40, rng);
    Pibt pibt(g, d, {}, seed);
    std::vector<std::vector<Cell>> history;
    for (int t = 0; t < 50; ++t) history.push_back(cells = pibt.step(cells, goals));
    return history;
  };
  CHECK(run(4) == run(4));
  CHECK(run(4) != run(5));
}

TEST_CASE("A fleet of another size starts PIBT's priorities over", "[pibt]") {
  const Grid g = test::grid_from_rows({"....."});
  const DistanceTable d(g);
  Pibt pibt(g, d, {}, 1);
  pibt.step({0, 1}, {4, 3});
  pibt.step({1, 2}, {4, 3});
  REQUIRE(pibt.priorities().size() == 2);
  CHECK(pibt.priorities()[0] >= 1.0);
  pibt.step({0, 1, 2}, {0, 1, 2});
  REQUIRE(pibt.priorities().size() == 3);
  for (const double p : pibt.priorities()) CHECK(p < 1.0);
}

TEST_CASE("The pibt planner returns one tick: [start, next] for every robot", "[pibt]") {
  PlannerRegistry registry("planner");
  register_builtin_planners(registry);
  const auto planner = registry.make("pibt", YAML::Node(), "test", "planner");
  CHECK(planner->params() == nlohmann::json{{"window", 1}, {"swap", true}, {"seed", 0}});
  const Grid g = test::grid_from_rows({".....", ".@@@."});
  const DistanceTable d(g);
  // Robot 0 on its goal; robot 1 heading right along the top row.
  const PlanningProblem problem{&g, &d, {g.at(1, 0), g.at(0, 1)}, {g.at(1, 0), g.at(0, 4)}};
  const PlanResult r = planner->plan(problem, planner->budget());
  REQUIRE(r.success);
  CHECK(r.valid_for == 1);
  CHECK(r.paths == std::vector<Path>{{g.at(1, 0), g.at(1, 0)}, {g.at(0, 1), g.at(0, 2)}});
}

TEST_CASE("pibt rejects windows of more than one tick", "[pibt]") {
  PlannerRegistry registry("planner");
  register_builtin_planners(registry);
  CHECK_THROWS_WITH(registry.make("pibt", YAML::Load("{window: 5}"), "cfg.yaml", "planner"),
                    Catch::Contains("planner.window") && Catch::Contains("expected 1") &&
                        Catch::Contains("got 5"));
  CHECK_NOTHROW(registry.make("pibt", YAML::Load("{window: 1, swap: false, seed: 3}"), "cfg.yaml",
                              "planner"));
}
