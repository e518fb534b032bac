// ECBS (mapf/ecbs.hpp) and its plugin: hand-checked optimal instances (a swap through a corridor
// pocket, target conflicts), on hundreds of random tiny instances every returned plan valid,
// cost <= w x lower bound, lower bound <= the optimum, and with w = 1 the optimum itself (the
// joint-state oracle of tiny_mapf.hpp), with every high-level heuristic (none, DG, WDG); the
// w and heuristic parameters. The heuristics' parts: tests/test_ecbs_heuristic.cpp.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <limits>

#include "grid/distance_table.hpp"
#include "grid_fixture.hpp"
#include "mapf/corridor_reasoning.hpp"
#include "mapf/dependency_graph.hpp"
#include "mapf/ecbs.hpp"
#include "mapf/ecbs_planner.hpp"
#include "mapf/focal_space_time_search.hpp"
#include "mapf/plan_validation.hpp"
#include "mapf/reservation_table.hpp"
#include "tiny_mapf.hpp"
#include "util/input_error.hpp"
#include "util/rng.hpp"

namespace {

using m2m::Cell;

// Target and corridor reasoning as given (both on unless a test says otherwise; the planner's
// default has corridor reasoning off), and the high-level heuristic.
struct Reasoning {
  bool target = true, corridor = true;
  m2m::HighLevelHeuristic heuristic = m2m::HighLevelHeuristic::kNone;
};

constexpr std::array<m2m::HighLevelHeuristic, 3> kHeuristics{
    m2m::HighLevelHeuristic::kNone, m2m::HighLevelHeuristic::kDg, m2m::HighLevelHeuristic::kWdg};

m2m::PlanResult solve(const m2m::Grid& grid, const std::vector<Cell>& starts,
                      const std::vector<Cell>& goals, double w,
                      std::int64_t nodes = std::numeric_limits<std::int64_t>::max(),
                      bool flex = false, Reasoning reasoning = {}) {
  const m2m::DistanceTable dist(grid);
  m2m::EcbsOptions options{w};
  options.flex = flex;
  options.target_reasoning = reasoning.target;
  options.corridor_reasoning = reasoning.corridor;
  options.heuristic = reasoning.heuristic;
  return m2m::solve_ecbs({&grid, &dist, starts, goals},
                         m2m::Budget{nodes, std::numeric_limits<double>::infinity()}, options);
}

void require_valid(const m2m::Grid& grid, const std::vector<Cell>& starts,
                   const std::vector<Cell>& goals, const m2m::PlanResult& r) {
  REQUIRE(r.success);
  REQUIRE(m2m::validate_plan(grid, starts, goals, r.paths, 0).empty());
}

}  // namespace

TEST_CASE("ECBS: two robots swap through a corridor with one pocket", "[ecbs]") {
  // The robot nearer the pocket steps in (cost 5), the other passes (cost 3): 8.
  const m2m::Grid g = m2m::test::grid_from_rows({"@.@@", "...."});
  const std::vector<Cell> starts{g.at(1, 0), g.at(1, 3)}, goals{g.at(1, 3), g.at(1, 0)};
  REQUIRE(m2m::test::optimal_soc(g, starts, goals) == 8);
  const m2m::PlanResult r = solve(g, starts, goals, 1.0);
  require_valid(g, starts, goals, r);
  CHECK(m2m::sum_of_costs(r.paths) == 8);
  CHECK(r.lower_bound == 8);
}

TEST_CASE("ECBS: target conflicts with a robot resting on its goal", "[ecbs]") {
  // Robot 0's goal (0,2) lies on robot 1's way. Resting there early blocks robot 1, so robot 0
  // waits in the bay below and finishes at t = 3 while robot 1 passes: 3 + 4 = 7. Once with
  // robot 0 on its way to the goal, once starting on it.
  const m2m::Grid g = m2m::test::grid_from_rows({".....", "@@.@@"});
  for (const Cell start0 : {g.at(0, 3), g.at(0, 2)}) {
    const std::vector<Cell> starts{start0, g.at(0, 0)}, goals{g.at(0, 2), g.at(0, 4)};
    REQUIRE(m2m::test::optimal_soc(g, starts, goals) == 7);
    for (const double w : {1.0, 1.5}) {
      const m2m::PlanResult r = solve(g, starts, goals, w);
      require_valid(g, starts, goals, r);
      CHECK(m2m::sum_of_costs(r.paths) <= w * static_cast<double>(r.lower_bound));
      if (w == 1.0) CHECK(m2m::sum_of_costs(r.paths) == 7);
    }
  }
}

TEST_CASE("ECBS: one goal on the way of two robots (target reasoning forbids it to both)",
          "[ecbs]") {
  // Robot 0 waits in the bay below its goal (0,2) until robots 1 and 2 have passed it (t = 1 and
  // t = 2), then steps up at t = 3: 3 + 3 + 3 = 9. Resting on the goal early is a target conflict
  // with both; its "finishes by t" child forbids the goal to robots 1 and 2 at once.
  const m2m::Grid g = m2m::test::grid_from_rows({".....", "@@.@@"});
  const std::vector<Cell> starts{g.at(1, 2), g.at(0, 1), g.at(0, 0)};
  const std::vector<Cell> goals{g.at(0, 2), g.at(0, 4), g.at(0, 3)};
  REQUIRE(m2m::test::optimal_soc(g, starts, goals) == 9);
  for (const double w : {1.0, 1.2, 2.0}) {
    const m2m::PlanResult r = solve(g, starts, goals, w);
    require_valid(g, starts, goals, r);
    const long long cost = m2m::sum_of_costs(r.paths);
    CHECK(r.lower_bound <= 9);
    CHECK(static_cast<double>(cost) <= w * static_cast<double>(r.lower_bound) + 1e-9);
    if (w == 1.0) CHECK(cost == 9);
  }
}

TEST_CASE("ECBS: robots queueing into a dead-end aisle with goals one behind the other", "[ecbs]") {
  // The aisle (column 2, rows 1-3) is 1 wide and closed at the bottom; robot 0's goal is the
  // deepest cell, robot 1's the one above it. Robot 1 starts nearer (on robot 0's way), so it
  // must let robot 0 in first: the pattern of the restricted maps' aisles
  // (results/planners/one_shot_ecbs_pp.md).
  const m2m::Grid g = m2m::test::grid_from_rows({".....", "@@.@@", "@@.@@", "@@.@@"});
  const std::vector<Cell> starts{g.at(0, 0), g.at(0, 1)}, goals{g.at(3, 2), g.at(2, 2)};
  const long long optimum = m2m::test::optimal_soc(g, starts, goals);
  // Robot 1 steps aside to (0,3), lets robot 0 pass and follows it in: 5 + 5.
  REQUIRE(optimum == 10);
  for (const double w : {1.0, 1.2}) {
    const m2m::PlanResult r = solve(g, starts, goals, w);
    require_valid(g, starts, goals, r);
    const long long cost = m2m::sum_of_costs(r.paths);
    CHECK(static_cast<double>(cost) <= w * static_cast<double>(r.lower_bound) + 1e-9);
    CHECK(r.lower_bound <= optimum);
    if (w == 1.0) CHECK(cost == optimum);
  }
}

TEST_CASE("ECBS with flex distribution: a robot waits for another to leave a dead-end aisle",
          "[ecbs]") {
  // The aisle (column 1, rows 1-5) is closed at the bottom. Robot 1 starts at its deepest cell
  // and leaves to the right; robot 0 comes from the left to robot 1's start and must wait five
  // steps while robot 1 comes out (6 + 5, and 6): the lifelong pattern of a robot heading for a
  // pickup cell that another robot is leaving. Robot 2 goes the long way round (18). Robot 0's
  // own bound leaves it one step of slack (floor(1.2 x 6) = 7), so plain ECBS delays it a few
  // steps per split; with flex it may take the slack the others leave (floor(1.2 x 30) - 30 = 6).
  const m2m::Grid g =
      m2m::test::grid_from_rows({"...........", "@.@@@@@@@@.", "@.@@@@@@@@.", "@.@@@@@@@@.",
                                 "@.@@@@@@@@.", "@.@@@@@@@@.", "@@@@@@@@@@.", "..........."});
  const std::vector<Cell> starts{g.at(0, 0), g.at(5, 1), g.at(7, 0)};
  const std::vector<Cell> goals{g.at(5, 1), g.at(0, 2), g.at(0, 9)};
  REQUIRE(m2m::test::optimal_soc(g, starts, goals) == 11 + 6 + 18);
  const Reasoning target_only{true, false};
  const m2m::PlanResult plain = solve(g, starts, goals, 1.2, 100000, false, target_only);
  const m2m::PlanResult flex = solve(g, starts, goals, 1.2, 100000, true, target_only);
  const m2m::PlanResult corridor = solve(g, starts, goals, 1.2);  // corridor reasoning on
  for (const m2m::PlanResult* r : {&plain, &flex, &corridor}) {
    require_valid(g, starts, goals, *r);
    const long long cost = m2m::sum_of_costs(r->paths);
    CHECK(cost >= 35);
    CHECK(r->lower_bound <= 35);
    CHECK(static_cast<double>(cost) <= 1.2 * static_cast<double>(r->lower_bound) + 1e-9);
  }
  // Plain ECBS splits robot 0's delay over eight nodes; flex resolves it in the root's children,
  // and so does corridor reasoning's dead-end split (robot 1 must come out past the stretch that
  // robot 0 must go into: one split on who goes first).
  CHECK(plain.nodes == 9);
  CHECK(flex.nodes == 2);
  CHECK(corridor.nodes == 2);
}

TEST_CASE("ECBS low level: conflicts after the conflict horizon are not counted", "[ecbs]") {
  // Robot B steps into robot A's row at (0,3) at t = 3 only, where A's shortest path is then.
  // Counting every conflict, A's focal search (w = 1.5) avoids it; with a horizon of 2 (windowed
  // ECBS, window 2) the conflict does not count and A keeps its shortest path.
  const m2m::Grid g = m2m::test::grid_from_rows({".....", "....."});
  const m2m::DistanceTable dist(g);
  const m2m::Path b{g.at(1, 3), g.at(1, 3), g.at(1, 3), g.at(0, 3), g.at(1, 3)};
  m2m::ReservationTable soft(g.size());
  soft.add(1, &b);
  m2m::FocalSpaceTimeSearch low(g, dist);
  const m2m::AgentConstraints none;
  const double inf = std::numeric_limits<double>::infinity();
  const m2m::FocalPath all = low.find_path(g.at(0, 0), g.at(0, 4), none, soft, 1.5);
  const m2m::FocalPath early =
      low.find_path(g.at(0, 0), g.at(0, 4), none, soft, 1.5, nullptr, inf, 0, 2);
  const m2m::Path straight{g.at(0, 0), g.at(0, 1), g.at(0, 2), g.at(0, 3), g.at(0, 4)};
  CHECK(early.path == straight);
  REQUIRE(all.path.size() >= 5);
  CHECK(all.path[3] != g.at(0, 3));
  CHECK(all.path.back() == g.at(0, 4));
  CHECK(static_cast<int>(all.path.size()) - 1 <= 6);  // within w x 4
  CHECK(all.lower_bound == 4);
  CHECK(early.lower_bound == 4);
}

TEST_CASE("ECBS fails within its budget on an unsolvable instance", "[ecbs]") {
  // Two robots must pass each other in a corridor without a pocket.
  const m2m::Grid g = m2m::test::grid_from_rows({"...."});
  const std::vector<Cell> starts{g.at(0, 0), g.at(0, 3)}, goals{g.at(0, 3), g.at(0, 0)};
  const m2m::PlanResult r = solve(g, starts, goals, 1.2, 200);
  CHECK_FALSE(r.success);
  CHECK(r.nodes == 200);
}

TEST_CASE("ECBS on random tiny instances: valid, within w of its bound, optimal with w = 1",
          "[ecbs]") {
  m2m::Rng rng(11);
  int solved = 0, unsolvable = 0;
  for (int k = 0; k < 300; ++k) {
    const int agents = k % 3 == 0 ? 3 : 2;
    const int h = static_cast<int>(m2m::uniform_int(rng, 2, 3));
    const int w = static_cast<int>(m2m::uniform_int(rng, 3, agents == 3 ? 4 : 5));
    const m2m::test::TinyInstance instance = m2m::test::random_tiny_instance(rng, agents, h, w);
    if (instance.starts.empty()) continue;
    const m2m::Grid& g = instance.grid;
    const std::vector<Cell>&starts = instance.starts, &goals = instance.goals;
    const long long optimum = m2m::test::optimal_soc(g, starts, goals);
    INFO("instance " << k << ": " << agents << " robots, optimum " << optimum);
    for (const auto heuristic : kHeuristics)
      for (const auto& [weight, flex] : {std::pair{1.0, false}, std::pair{1.5, false},
                                         std::pair{1.0, true}, std::pair{1.5, true}}) {
        INFO("w " << weight << ", flex " << flex << ", heuristic "
                  << m2m::high_level_heuristic_name(heuristic));
        // The hardest solvable instance here needs 4,606 nodes with w = 1; an unsolvable one
        // would exhaust any budget (its constraint tree is infinite).
        const m2m::PlanResult r = solve(g, starts, goals, weight, optimum < 0 ? 100 : 20000, flex,
                                        Reasoning{true, true, heuristic});
        if (optimum < 0) {
          CHECK_FALSE(r.success);
          continue;
        }
        require_valid(g, starts, goals, r);
        const long long cost = m2m::sum_of_costs(r.paths);
        CHECK(r.lower_bound <= optimum);
        CHECK(cost >= optimum);
        CHECK(static_cast<double>(cost) <= weight * static_cast<double>(r.lower_bound) + 1e-9);
        if (weight == 1.0) CHECK(cost == optimum);
      }
    (optimum < 0 ? unsolvable : solved) += 1;
  }
  CHECK(solved >= 150);  // the instances are mostly solvable, some not
  CHECK(unsolvable >= 5);
}

TEST_CASE("ECBS with each reasoning switch on random tiny instances: optimal with w = 1",
          "[ecbs][reasoning]") {
  // The oracle test above, once per combination of target and corridor reasoning and high-level
  // heuristic: the splits must lose no solution and the heuristics must not overestimate (w = 1:
  // the optimum), and the certificate must hold (cost <= w x bound).
  m2m::Rng rng(25);
  int solved = 0;
  for (int k = 0; k < 200; ++k) {
    const int agents = k % 3 == 0 ? 3 : 2;
    const int h = static_cast<int>(m2m::uniform_int(rng, 2, 3));
    const int w = static_cast<int>(m2m::uniform_int(rng, 3, agents == 3 ? 4 : 5));
    const m2m::test::TinyInstance instance = m2m::test::random_tiny_instance(rng, agents, h, w);
    if (instance.starts.empty()) continue;
    const m2m::Grid& g = instance.grid;
    const std::vector<Cell>&starts = instance.starts, &goals = instance.goals;
    const long long optimum = m2m::test::optimal_soc(g, starts, goals);
    if (optimum < 0) continue;
    INFO("instance " << k << ": " << agents << " robots, optimum " << optimum);
    for (const bool target : {false, true})
      for (const bool corridor : {false, true})
        for (const auto heuristic : kHeuristics)
          for (const double weight : {1.0, 1.5}) {
            INFO("target " << target << ", corridor " << corridor << ", heuristic "
                           << m2m::high_level_heuristic_name(heuristic) << ", w " << weight);
            const m2m::PlanResult r = solve(g, starts, goals, weight, 20000, false,
                                            Reasoning{target, corridor, heuristic});
            require_valid(g, starts, goals, r);
            const long long cost = m2m::sum_of_costs(r.paths);
            CHECK(r.lower_bound <= optimum);
            CHECK(static_cast<double>(cost) <= weight * static_cast<double>(r.lower_bound) + 1e-9);
            if (weight == 1.0) CHECK(cost == optimum);
          }
    ++solved;
  }
  CHECK(solved >= 100);
}

TEST_CASE("ECBS corridor reasoning: two robots cross a corridor in opposite directions",
          "[ecbs][reasoning]") {
  // Two 2-wide rooms joined by a 1-wide corridor of four cells (row 1, columns 2-5). Robot 0
  // crosses left to right, robot 1 right to left: one waits in its room until the other is
  // through. Plain CBS splits once per time step of the wait; the corridor split decides the
  // order at once.
  const m2m::Grid g = m2m::test::grid_from_rows({"..@@@@..", "........", "..@@@@.."});
  const std::vector<Cell> starts{g.at(1, 0), g.at(1, 7)}, goals{g.at(1, 7), g.at(1, 0)};
  const long long optimum = m2m::test::optimal_soc(g, starts, goals);
  REQUIRE(optimum > 0);
  const m2m::PlanResult on = solve(g, starts, goals, 1.0, 20000, false, Reasoning{true, true});
  const m2m::PlanResult off = solve(g, starts, goals, 1.0, 20000, false, Reasoning{true, false});
  require_valid(g, starts, goals, on);
  require_valid(g, starts, goals, off);
  CHECK(m2m::sum_of_costs(on.paths) == optimum);
  CHECK(m2m::sum_of_costs(off.paths) == optimum);
  CHECK(on.lower_bound == optimum);
  CHECK(on.nodes < off.nodes);

  // The split itself: robot 0 enters at (1,1) and leaves at (1,6), k = 5 steps; robot 0 can be at
  // (1,6) at t = 6 at the earliest (no way round), robot 1 at (1,1) at t = 6.
  const m2m::DistanceTable dist(g);
  m2m::CorridorReasoning corridors(g, dist);
  m2m::Path p0, p1;
  for (int c = 0; c <= 7; ++c) p0.push_back(g.at(1, c));
  for (int c = 7; c >= 0; --c) p1.push_back(g.at(1, c));
  // They would swap between (1,3) and (1,4) during t = 3 -> 4.
  const auto cut = corridors.split(0, p0, 1, p1, g.at(1, 3), g.at(1, 4), 3);
  REQUIRE(cut);
  CHECK(cut->first.agent == 0);
  CHECK(cut->first.cell == g.at(1, 6));
  CHECK(cut->first.lo == 0);
  CHECK(cut->first.hi == 6 + 5);  // robot 1's earliest time at (1,1) plus the corridor
  CHECK(cut->second.agent == 1);
  CHECK(cut->second.cell == g.at(1, 1));
  CHECK(cut->second.hi == 6 + 5);
  // A conflict in a room is not a corridor conflict.
  CHECK_FALSE(corridors.split(0, p0, 1, p1, g.at(1, 0), -1, 0));
}

TEST_CASE("ECBS corridor reasoning in a dead-end aisle: one robot comes out, one goes in",
          "[ecbs][reasoning]") {
  // An aisle below (0,2), three cells deep. Robot 0 leaves the bottom (3,2) for (0,0); robot 1
  // comes from (0,4) to (2,2), which robot 0 must pass: robot 0 first (5), then robot 1 (6).
  const m2m::Grid g = m2m::test::grid_from_rows({".....", "@@.@@", "@@.@@", "@@.@@"});
  const std::vector<Cell> starts{g.at(3, 2), g.at(0, 4)}, goals{g.at(0, 0), g.at(2, 2)};
  REQUIRE(m2m::test::optimal_soc(g, starts, goals) == 11);
  for (const bool corridor : {false, true}) {
    const m2m::PlanResult r = solve(g, starts, goals, 1.0, 20000, false, Reasoning{true, corridor});
    require_valid(g, starts, goals, r);
    CHECK(m2m::sum_of_costs(r.paths) == 11);
  }
  // The split of their swap between (1,2) and (0,2) during t = 2 -> 3: the stretch from the
  // entrance (0,2) to robot 1's goal (2,2), k = 2. Robot 0 not at (0,2) up to robot 1's
  // earliest time at (2,2) (4) + 2; robot 1 not at (2,2) up to robot 0's at (0,2) (3) + 2.
  const m2m::DistanceTable dist(g);
  m2m::CorridorReasoning corridors(g, dist);
  const m2m::Path p0{g.at(3, 2), g.at(2, 2), g.at(1, 2), g.at(0, 2), g.at(0, 1), g.at(0, 0)};
  const m2m::Path p1{g.at(0, 4), g.at(0, 3), g.at(0, 2), g.at(1, 2), g.at(2, 2)};
  const auto cut = corridors.split(0, p0, 1, p1, g.at(1, 2), g.at(0, 2), 2);
  REQUIRE(cut);
  CHECK(cut->first.agent == 0);
  CHECK(cut->first.cell == g.at(0, 2));
  CHECK(cut->first.hi == 6);
  CHECK(cut->second.agent == 1);
  CHECK(cut->second.cell == g.at(2, 2));
  CHECK(cut->second.hi == 5);
}

TEST_CASE("ECBS low level: a range constraint keeps the robot off a cell for a time span",
          "[ecbs][reasoning]") {
  // Not at (0,2) during [0, 4]: the robot can pass it at t = 5 at the earliest and arrives at
  // (0,4) at t = 7; a range on the start at t = 0 leaves no path.
  const m2m::Grid g = m2m::test::grid_from_rows({"....."});
  const m2m::DistanceTable dist(g);
  const m2m::ReservationTable soft(g.size());
  m2m::FocalSpaceTimeSearch low(g, dist);
  m2m::AgentConstraints c;
  c.range.emplace_back(g.at(0, 2), 0, 4);
  const m2m::FocalPath p = low.find_path(g.at(0, 0), g.at(0, 4), c, soft, 1.0);
  REQUIRE(p.path.size() == 8);
  for (int t = 0; t <= 4; ++t) CHECK(p.path[static_cast<std::size_t>(t)] != g.at(0, 2));
  CHECK(p.lower_bound == 7);
  m2m::AgentConstraints on_start;
  on_start.range.emplace_back(g.at(0, 0), 0, 2);
  CHECK(low.find_path(g.at(0, 0), g.at(0, 4), on_start, soft, 1.0).path.empty());
  // A range over the goal delays the finish past it.
  m2m::AgentConstraints on_goal;
  on_goal.range.emplace_back(g.at(0, 4), 3, 9);
  CHECK(low.find_path(g.at(0, 0), g.at(0, 4), on_goal, soft, 1.0).path.size() == 11);
}

TEST_CASE("ecbs plugin: target and corridor reasoning switches, echoed, unknown keys rejected",
          "[ecbs][reasoning]") {
  m2m::PlannerRegistry registry("planner");
  m2m::register_builtin_planners(registry);
  const auto defaults = registry.make("ecbs", YAML::Load("{}"), "cfg.yaml", "planner");
  CHECK(defaults->params()["target_reasoning"] == true);
  CHECK(defaults->params()["corridor_reasoning"] == false);
  const auto off =
      registry.make("ecbs", YAML::Load("{target_reasoning: false, corridor_reasoning: true}"),
                    "cfg.yaml", "planner");
  CHECK(off->params()["target_reasoning"] == false);
  CHECK(off->params()["corridor_reasoning"] == true);
  CHECK_THROWS_WITH(
      registry.make("ecbs", YAML::Load("{corridor_reasoning: maybe}"), "cfg.yaml", "planner"),
      Catch::Contains("planner.corridor_reasoning") && Catch::Contains("true or false"));
  CHECK_THROWS_WITH(
      registry.make("ecbs", YAML::Load("{mutex_reasoning: true}"), "cfg.yaml", "planner"),
      Catch::Contains("unknown key 'planner.mutex_reasoning'") &&
          Catch::Contains("corridor_reasoning") && Catch::Contains("target_reasoning"));
}

TEST_CASE("ecbs plugin: w in [1, 10], echoed", "[ecbs]") {
  m2m::PlannerRegistry registry("planner");
  m2m::register_builtin_planners(registry);
  const auto p = registry.make("ecbs", YAML::Load("{w: 1.5}"), "cfg.yaml", "planner");
  CHECK(p->params()["w"] == 1.5);
  CHECK(p->params()["budget"]["time_limit_s"] == 1.0);
  for (const char* bad : {"{w: 0.9}", "{w: 10.5}", "{w: abc}"})
    CHECK_THROWS_WITH(registry.make("ecbs", YAML::Load(bad), "cfg.yaml", "planner"),
                      Catch::Contains("planner.w") && Catch::Contains("cfg.yaml"));
  CHECK_THROWS_WITH(registry.make("ecbs", YAML::Load("{w: 0.9}"), "cfg.yaml", "planner"),
                    Catch::Contains("[1, 10]"));
}

namespace {

// Solves with fixed paths (PlanningProblem::fixed) and the given low-level order.
m2m::PlanResult solve_around(const m2m::Grid& grid, const std::vector<Cell>& starts,
                             const std::vector<Cell>& goals, const std::vector<m2m::Path>& fixed,
                             m2m::FocalOrder order = m2m::FocalOrder::kTight,
                             std::int64_t nodes = 20000,
                             m2m::HighLevelHeuristic heuristic = m2m::HighLevelHeuristic::kNone) {
  const m2m::DistanceTable dist(grid);
  m2m::PlanningProblem problem{&grid, &dist, starts, goals};
  problem.fixed = fixed;
  m2m::EcbsOptions options{1.0};
  options.low_level_order = order;
  options.heuristic = heuristic;
  return m2m::solve_ecbs(problem, m2m::Budget{nodes, std::numeric_limits<double>::infinity()},
                         options);
}

// The planned robots and the fixed ones together form a valid joint plan.
void require_valid_with(const m2m::Grid& grid, const std::vector<Cell>& starts,
                        const std::vector<Cell>& goals, const std::vector<m2m::Path>& fixed,
                        const m2m::PlanResult& r) {
  REQUIRE(r.success);
  std::vector<Cell> all_starts = starts, all_goals = goals;
  std::vector<m2m::Path> all = r.paths;
  for (const m2m::Path& p : fixed) {
    all_starts.push_back(p.front());
    all_goals.push_back(p.back());
    all.push_back(p);
  }
  REQUIRE(m2m::validate_plan(grid, all_starts, all_goals, all, 0).empty());
}

}  // namespace

TEST_CASE("ECBS around fixed paths: wait for a fixed robot, finish after its last visit",
          "[ecbs][fixed]") {
  // . . . . . .   cells 0-5
  // @ . @ @ @ @   cell 7: a bay below 1
  // The fixed robot walks 4 -> 3 -> 2 -> 1 and into the bay (t = 4), where it rests for good.
  const m2m::Grid g = m2m::test::grid_from_rows({"......", "@.@@@@"});
  const std::vector<m2m::Path> fixed{{4, 3, 2, 1, 7}};
  for (const auto order : {m2m::FocalOrder::kTight, m2m::FocalOrder::kOriginal}) {
    // From 0 to 5: nowhere to let it pass but 0 itself; leave at t = 3 (it is at 1 until then,
    // into the bay at 4): 1 at 4 ... 5 at 8.
    m2m::PlanResult r = solve_around(g, {0}, {5}, fixed, order);
    require_valid_with(g, {0}, {5}, fixed, r);
    CHECK(m2m::sum_of_costs(r.paths) == 8);
    // To 3, which it passes at t = 1: the same wait, then 3 at t = 6.
    r = solve_around(g, {0}, {3}, fixed, order);
    require_valid_with(g, {0}, {3}, fixed, r);
    CHECK(m2m::sum_of_costs(r.paths) == 6);
    // To the bay, where it rests: no plan.
    CHECK_FALSE(solve_around(g, {0}, {7}, fixed, order, 50).success);
  }
}

TEST_CASE(
    "ECBS low level, original order: a robot that must leave its goal again reaches it "
    "first and waits on it",
    "[ecbs][fixed]") {
  // The fixed robot stays on 5 until t = 2, then walks left through the goal 2 (t = 5) and into
  // the bay below 1 (t = 7). The robot, from 0 to 2, arrives at t = 8 at the earliest, either
  // way: wait at 0 and follow, or go to 2 at once, wait there and back off to 0 in time. The
  // original order (plain h) does the latter: it stands on the goal at t = 2, which is where
  // CENTRAL's free robots pick tasks up (mapd/central_ma.hpp).
  const m2m::Grid g = m2m::test::grid_from_rows({"......", "@.@@@@"});
  const std::vector<m2m::Path> fixed{{5, 5, 5, 4, 3, 2, 1, 7}};
  const m2m::PlanResult original = solve_around(g, {0}, {2}, fixed, m2m::FocalOrder::kOriginal);
  require_valid_with(g, {0}, {2}, fixed, original);
  CHECK(m2m::sum_of_costs(original.paths) == 8);
  CHECK(original.paths[0][2] == 2);
  const m2m::PlanResult tight = solve_around(g, {0}, {2}, fixed, m2m::FocalOrder::kTight);
  require_valid_with(g, {0}, {2}, fixed, tight);
  CHECK(m2m::sum_of_costs(tight.paths) == 8);
}

TEST_CASE("ECBS around fixed paths on random tiny instances: valid with them, optimal with w = 1",
          "[ecbs][fixed]") {
  // Three robots solved optimally; then the third's path is fixed and the other two planned
  // around it. Their old paths fit around it, so the new plan costs at most what they cost; and
  // no less, since the old plan was optimal for all three.
  m2m::Rng rng(17);
  int checked = 0;
  for (int k = 0; k < 100; ++k) {
    const int h = static_cast<int>(m2m::uniform_int(rng, 2, 3));
    const int w = static_cast<int>(m2m::uniform_int(rng, 3, 4));
    const m2m::test::TinyInstance instance = m2m::test::random_tiny_instance(rng, 3, h, w);
    if (instance.starts.empty()) continue;
    const m2m::Grid& g = instance.grid;
    const m2m::PlanResult all = solve(g, instance.starts, instance.goals, 1.0, 2000);
    if (!all.success) continue;
    const std::vector<m2m::Path> fixed{all.paths[2]};
    const std::vector<Cell> starts{instance.starts[0], instance.starts[1]};
    const std::vector<Cell> goals{instance.goals[0], instance.goals[1]};
    for (const auto order : {m2m::FocalOrder::kTight, m2m::FocalOrder::kOriginal})
      for (const auto heuristic : kHeuristics) {
        INFO("instance " << k << ", order " << static_cast<int>(order) << ", heuristic "
                         << m2m::high_level_heuristic_name(heuristic));
        const m2m::PlanResult r = solve_around(g, starts, goals, fixed, order, 20000, heuristic);
        require_valid_with(g, starts, goals, fixed, r);
        CHECK(m2m::sum_of_costs(r.paths) ==
              m2m::path_cost(all.paths[0]) + m2m::path_cost(all.paths[1]));
      }
    ++checked;
  }
  CHECK(checked >= 40);
}

TEST_CASE("Planners other than ECBS reject fixed paths", "[ecbs][fixed]") {
  const m2m::Grid g = m2m::test::grid_from_rows({"....."});
  const m2m::DistanceTable dist(g);
  m2m::PlanningProblem problem{&g, &dist, {0}, {2}};
  problem.fixed = {{4, 3}};
  m2m::PlannerRegistry registry("planner");
  m2m::register_builtin_planners(registry);
  for (const char* name : {"pbs", "pp", "pibt"}) {
    INFO(name);
    const auto planner = registry.make(name, YAML::Node(), "test", "planner");
    CHECK_THROWS_AS(planner->plan(problem, m2m::Budget{}), std::invalid_argument);
  }
}

TEST_CASE("ECBS heuristics: the bound of the search on the corridor-pocket swap",
          "[ecbs][heuristic]") {
  // Alone each robot needs 3 steps; together one steps into the pocket and back out: 5 + 3 = 8.
  // The pair's optimum is 2 above the sum of the single optima, so WDG's h at the root is 2
  // (the edge weight) and DG's is 1 (one edge, one vertex to cover); the root LB is 8 or 7
  // instead of 6.
  const m2m::Grid g = m2m::test::grid_from_rows({"@.@@", "...."});
  const std::vector<Cell> starts{g.at(1, 0), g.at(1, 3)}, goals{g.at(1, 3), g.at(1, 0)};
  REQUIRE(m2m::test::optimal_soc(g, starts, goals) == 8);

  // The whole search: with w = 2 the plan found early may cost up to twice the bound, and the
  // bound it reports is the root's (all heuristics: the optimum 8 with w = 1).
  for (const auto& [kind, lb] :
       {std::pair{m2m::HighLevelHeuristic::kNone, 6}, std::pair{m2m::HighLevelHeuristic::kDg, 7},
        std::pair{m2m::HighLevelHeuristic::kWdg, 8}}) {
    INFO(m2m::high_level_heuristic_name(kind));
    const m2m::PlanResult r =
        solve(g, starts, goals, 2.0, 20000, false, Reasoning{true, false, kind});
    require_valid(g, starts, goals, r);
    CHECK(r.lower_bound == lb);
    const m2m::PlanResult optimal =
        solve(g, starts, goals, 1.0, 20000, false, Reasoning{true, false, kind});
    require_valid(g, starts, goals, optimal);
    CHECK(m2m::sum_of_costs(optimal.paths) == 8);
    CHECK(optimal.lower_bound == 8);
  }
}

TEST_CASE("ecbs plugin: heuristic none|dg|wdg, echoed, unknown names rejected",
          "[ecbs][heuristic]") {
  m2m::PlannerRegistry registry("planner");
  m2m::register_builtin_planners(registry);
  CHECK(registry.make("ecbs", YAML::Load("{}"), "cfg.yaml", "planner")->params()["heuristic"] ==
        "none");
  for (const char* name : {"none", "dg", "wdg"})
    CHECK(registry
              .make("ecbs", YAML::Load(std::string("{heuristic: ") + name + "}"), "cfg.yaml",
                    "planner")
              ->params()["heuristic"] == name);
  CHECK_THROWS_WITH(registry.make("ecbs", YAML::Load("{heuristic: foo}"), "cfg.yaml", "planner"),
                    Catch::Contains("planner.heuristic") && Catch::Contains("none, dg, wdg"));
  CHECK_THROWS_AS(registry.make("ecbs", YAML::Load("{heuristic: foo}"), "cfg.yaml", "planner"),
                  m2m::InputError);
}
