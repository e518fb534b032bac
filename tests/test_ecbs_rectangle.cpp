// Rectangle reasoning of ECBS (EcbsOptions::rectangle_reasoning, mapf/rectangle_reasoning.hpp):
// the rectangle and barriers of a hand-checked crossing, the checks that refuse a rectangle, the
// split's soundness against the joint-state oracle of tiny_mapf.hpp on random grids where robots
// cross at right angles (w = 1: the optimum; w > 1: within w of the bound, the bound below the
// optimum), and the plugin switch.
#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "ecbs_oracle.hpp"
#include "grid/distance_table.hpp"
#include "grid_fixture.hpp"
#include "mapf/ecbs.hpp"
#include "mapf/plan_validation.hpp"
#include "mapf/planner.hpp"
#include "mapf/rectangle_reasoning.hpp"
#include "tiny_mapf.hpp"
#include "util/rng.hpp"

namespace {

using m2m::Cell;

constexpr m2m::test::EcbsSwitch<&m2m::EcbsOptions::rectangle_reasoning> solve;

m2m::Path path_of(const m2m::Grid& g, const std::vector<std::pair<int, int>>& cells) {
  m2m::Path p;
  for (const auto& [r, c] : cells) p.push_back(g.at(r, c));
  return p;
}

std::vector<std::pair<Cell, int>> cells_of(const m2m::Grid& g, const m2m::BarrierConstraint& b) {
  std::vector<std::pair<Cell, int>> out;
  m2m::append_barrier_cells(g, b, out);
  return out;
}

// An h x w grid with obstacles of probability `density`, robot 0 (and 2) from the bottom row to
// the top row, robot 1 from the left column to the right column: crossings at right angles. When
// `aligned`, robots 0 and 1 are as far from the cell where robot 0's column meets robot 1's row,
// so that their shortest paths reach it at the same time.
m2m::test::TinyInstance random_crossing(m2m::Rng& rng, int agents, int h, int w, double density,
                                        bool aligned) {
  std::vector<std::string> rows(static_cast<std::size_t>(h), std::string(w, '.'));
  for (auto& row : rows)
    for (char& ch : row)
      if (m2m::uniform_real(rng) < density) ch = '@';
  m2m::test::TinyInstance out{m2m::test::grid_from_rows(rows), {}, {}};
  const m2m::Grid& g = out.grid;
  const auto any = [&](int n) { return static_cast<int>(m2m::uniform_int(rng, 0, n - 1)); };
  const int col0 = any(std::min(w - 1, h - 1)) + 1;
  const int row1 = aligned ? h - 1 - col0 : any(h);
  for (int a = 0; a < agents; ++a) {
    const bool vertical = a % 2 == 0;
    const Cell s = vertical ? g.at(h - 1, a == 0 ? col0 : any(w)) : g.at(a == 1 ? row1 : any(h), 0);
    const Cell t = vertical ? g.at(0, any(w)) : g.at(any(h), w - 1);
    if (!g.passable(s) || !g.passable(t) ||
        std::find(out.starts.begin(), out.starts.end(), s) != out.starts.end() ||
        std::find(out.goals.begin(), out.goals.end(), t) != out.goals.end()) {
      out.starts.clear();
      out.goals.clear();
      return out;
    }
    out.starts.push_back(s);
    out.goals.push_back(t);
  }
  return out;
}

}  // namespace

TEST_CASE("Rectangle reasoning: the rectangle and barriers of a right-angle crossing",
          "[ecbs][rectangle]") {
  // Robot 0 climbs from (4,1) to (0,3), robot 1 runs from (3,0) to (1,4); both reach (3,1) at
  // time 1. Rows 0-3 x columns 1-4 pass every check: robot 0 gets the barrier on row 0, robot 1
  // the one on column 4, each at the times a shortest path would be there.
  const m2m::Grid g = m2m::test::grid_from_rows({".....", ".....", ".....", ".....", "....."});
  const m2m::DistanceTable dist(g);
  const m2m::RectangleReasoning rectangles(g, dist);
  const m2m::Path p0 = path_of(g, {{4, 1}, {3, 1}, {2, 1}, {1, 1}, {0, 1}, {0, 2}, {0, 3}});
  const m2m::Path p1 = path_of(g, {{3, 0}, {3, 1}, {3, 2}, {3, 3}, {3, 4}, {2, 4}, {1, 4}});
  const auto cut = rectangles.split(0, p0.front(), p0, 1, p1.front(), p1, g.at(3, 1), 1);
  REQUIRE(cut);
  const auto& [up, right] = *cut;
  CHECK(up.agent == 0);
  CHECK(cells_of(g, up) == std::vector<std::pair<Cell, int>>{
                               {g.at(0, 1), 4}, {g.at(0, 2), 5}, {g.at(0, 3), 6}, {g.at(0, 4), 7}});
  CHECK(right.agent == 1);
  CHECK(cells_of(g, right) ==
        std::vector<std::pair<Cell, int>>{
            {g.at(3, 4), 4}, {g.at(2, 4), 5}, {g.at(1, 4), 6}, {g.at(0, 4), 7}});
  // The same crossing with the robots' roles swapped in the call: the same barriers.
  const auto swapped = rectangles.split(1, p1.front(), p1, 0, p0.front(), p0, g.at(3, 1), 1);
  REQUIRE(swapped);
  CHECK(swapped->first.agent == 0);
  CHECK(cells_of(g, swapped->first) == cells_of(g, up));
  CHECK(cells_of(g, swapped->second) == cells_of(g, right));
}

TEST_CASE(
    "Rectangle reasoning: no rectangle off shortest paths, for parallel moves, or where a "
    "robot can enter from the side",
    "[ecbs][rectangle]") {
  const m2m::Grid g = m2m::test::grid_from_rows({".....", ".....", ".....", ".....", "....."});
  const m2m::DistanceTable dist(g);
  const m2m::RectangleReasoning rectangles(g, dist);
  const m2m::Path p1 = path_of(g, {{3, 0}, {3, 1}, {3, 2}, {3, 3}, {3, 4}, {2, 4}, {1, 4}});
  // Robot 0 waited once: at (3,1) at time 2 is not a shortest path from its start.
  const m2m::Path waited = path_of(g, {{4, 1}, {4, 1}, {3, 1}, {2, 1}, {1, 1}, {0, 1}});
  const m2m::Path late1 = path_of(g, {{3, 0}, {3, 0}, {3, 1}, {3, 2}, {3, 3}, {3, 4}});
  CHECK_FALSE(rectangles.split(0, waited.front(), waited, 1, late1.front(), late1, g.at(3, 1), 2));
  // Both enter (3,1) along row 3: robot 0 from the right.
  const m2m::Path parallel = path_of(g, {{3, 2}, {3, 1}, {3, 0}});
  CHECK_FALSE(rectangles.split(0, parallel.front(), parallel, 1, p1.front(), p1, g.at(3, 1), 1));
  // Both reach (3,1) at time 2 on shortest paths at right angles, but robot 1 comes down from
  // (2,0) and robot 0 from (4,0) below the row: every rectangle of two cells or more has a cell
  // a robot's shortest paths enter from a side the argument does not allow.
  const m2m::Path from_below = path_of(g, {{4, 0}, {4, 1}, {3, 1}, {2, 1}, {1, 1}, {0, 1}});
  const m2m::Path from_above = path_of(g, {{2, 0}, {3, 0}, {3, 1}, {3, 2}, {3, 3}, {3, 4}});
  CHECK_FALSE(rectangles.split(0, from_below.front(), from_below, 1, from_above.front(), from_above,
                               g.at(3, 1), 2));
}

TEST_CASE("ECBS rectangle reasoning: one split resolves the crossing", "[ecbs][rectangle]") {
  const m2m::Grid g = m2m::test::grid_from_rows({".....", ".....", ".....", ".....", "....."});
  const std::vector<Cell> starts{g.at(4, 1), g.at(3, 0)}, goals{g.at(0, 3), g.at(1, 4)};
  REQUIRE(m2m::test::optimal_soc(g, starts, goals) == 13);
  for (const bool target : {false, true}) {
    const m2m::PlanResult on = solve(g, starts, goals, 1.0, true, target);
    const m2m::PlanResult off = solve(g, starts, goals, 1.0, false, target);
    REQUIRE(on.success);
    REQUIRE(off.success);
    REQUIRE(m2m::validate_plan(g, starts, goals, on.paths, 0).empty());
    CHECK(m2m::sum_of_costs(on.paths) == 13);
    CHECK(m2m::sum_of_costs(off.paths) == 13);
    CHECK(on.lower_bound == 13);
    CHECK(on.nodes == 2);    // the root and the first child
    CHECK(off.nodes == 37);  // vertex splits, one cell of the crossing at a time
  }
}

TEST_CASE("ECBS rectangle reasoning on random crossings: optimal with w = 1, within w of the bound",
          "[ecbs][rectangle]") {
  m2m::Rng rng(37);
  m2m::test::SwitchTally tally;
  int instances = 0;
  for (int k = 0; k < 400; ++k) {
    const int agents = k % 3 == 0 ? 3 : 2;
    const int h = static_cast<int>(m2m::uniform_int(rng, 3, agents == 3 ? 4 : 7));
    const int w = static_cast<int>(m2m::uniform_int(rng, 3, agents == 3 ? 4 : 7));
    const double density = k % 4 == 0 ? 0.15 : 0.0;
    const m2m::test::TinyInstance instance =
        random_crossing(rng, agents, h, w, density, k % 2 == 0);
    if (instance.starts.empty()) continue;
    const m2m::Grid& g = instance.grid;
    const std::vector<Cell>&starts = instance.starts, &goals = instance.goals;
    const long long optimum = m2m::test::optimal_soc(g, starts, goals);
    if (optimum < 0) continue;
    ++instances;
    INFO("instance " << k << ": " << agents << " robots, optimum " << optimum);
    m2m::test::check_switch<&m2m::EcbsOptions::rectangle_reasoning>(g, starts, goals, optimum,
                                                                    tally);
  }
  // Seed 37: 273 instances, 2,184 solved runs of 2,184, 106 whose search the split changed, 94 of
  // them to fewer nodes (a longer run of 4,039 instances: 1,470 changed, 1,372 fewer).
  CHECK(instances == 273);
  CHECK(tally.solved == 2184);
  CHECK(tally.changed == 106);
  CHECK(tally.fewer == 94);
}

TEST_CASE("ECBS rectangle reasoning on random tiny instances: optimal with w = 1",
          "[ecbs][rectangle]") {
  // Starts and goals anywhere, obstacles of density 0.2 (tiny_mapf.hpp): starts inside the
  // rectangle, walls beside it, robots that cross it twice.
  m2m::Rng rng(41);
  int solved = 0, changed = 0;
  for (int k = 0; k < 1500; ++k) {
    const int agents = k % 3 == 0 ? 3 : 2;
    const int h = static_cast<int>(m2m::uniform_int(rng, 3, agents == 3 ? 4 : 6));
    const int w = static_cast<int>(m2m::uniform_int(rng, 3, agents == 3 ? 4 : 6));
    const m2m::test::TinyInstance instance = m2m::test::random_tiny_instance(rng, agents, h, w);
    if (instance.starts.empty()) continue;
    const m2m::Grid& g = instance.grid;
    const long long optimum = m2m::test::optimal_soc(g, instance.starts, instance.goals);
    if (optimum < 0) continue;
    INFO("instance " << k << ": " << agents << " robots, optimum " << optimum);
    for (const double weight : {1.0, 1.5}) {
      const m2m::PlanResult r = solve(g, instance.starts, instance.goals, weight, true, true);
      if (!m2m::test::check_against_optimum(g, instance.starts, instance.goals, r, weight, optimum))
        continue;
      ++solved;
      changed +=
          solve(g, instance.starts, instance.goals, weight, false, true).nodes != r.nodes ? 1 : 0;
    }
  }
  // Seed 41: 2,562 solved runs, 14 changed (5,000 instances: 8,517 and 35).
  CHECK(solved == 2562);
  CHECK(changed == 14);
}

TEST_CASE(
    "ecbs plugin: aisle_reasoning (default true) and rectangle_reasoning (echoed only when "
    "given) checked and listed",
    "[ecbs][aisle][rectangle]") {
  m2m::PlannerRegistry registry("planner");
  m2m::register_builtin_planners(registry);
  const auto defaults = registry.make("ecbs", YAML::Load("{}"), "cfg.yaml", "planner");
  CHECK(defaults->params()["aisle_reasoning"] == true);
  CHECK_FALSE(defaults->params().contains("rectangle_reasoning"));
  for (const std::string key : {"aisle_reasoning", "rectangle_reasoning"}) {
    INFO(key);
    const auto off =
        registry.make("ecbs", YAML::Load("{" + key + ": false}"), "cfg.yaml", "planner");
    CHECK(off->params()[key] == false);
    const auto on = registry.make("ecbs", YAML::Load("{" + key + ": true}"), "cfg.yaml", "planner");
    CHECK(on->params()[key] == true);
    CHECK_THROWS_WITH(registry.make("ecbs", YAML::Load("{" + key + ": 2}"), "cfg.yaml", "planner"),
                      Catch::Contains("planner." + key) && Catch::Contains("true or false"));
    CHECK_THROWS_WITH(
        registry.make("ecbs", YAML::Load("{" + key + "s: true}"), "cfg.yaml", "planner"),
        Catch::Contains("unknown key 'planner." + key + "s'") && Catch::Contains(key));
    CHECK(registry.find("ecbs")->description.find("(" + key + ")") != std::string::npos);
  }
}
