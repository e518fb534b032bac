// Prioritized planning with random restarts (mapf/prioritized_planning.hpp) and the `pp` plugin:
// a target conflict that the fixed first order cannot solve and a restart can; on random tiny
// instances every plan valid and never cheaper than the optimum (tiny_mapf.hpp); the same seed
// gives the same plans; the deadlock fallback's substitute goals; the plugin's parameters; the
// windowed recovery of a lifelong round that no full-horizon order solves.
#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <numeric>

#include "grid/distance_table.hpp"
#include "grid_fixture.hpp"
#include "mapf/plan_validation.hpp"
#include "mapf/pp_planner.hpp"
#include "mapf/prioritized_planning.hpp"
#include "tiny_mapf.hpp"
#include "util/input_error.hpp"
#include "util/rng.hpp"
#include "window_validation.hpp"

namespace {

using m2m::Cell;

std::unique_ptr<m2m::Planner> make_pp(const std::string& yaml) {
  m2m::PlannerRegistry registry("planner");
  m2m::register_builtin_planners(registry);
  return registry.make("pp", YAML::Load(yaml), "cfg.yaml", "planner");
}

}  // namespace

TEST_CASE("pp: a restart solves what the nearest-first order cannot", "[pp]") {
  // Robot 0 (nearer its goal, so first) rests at (0,2) from t = 1 and seals robot 1's way; with
  // robot 1 first, robot 0 waits in the bay below.
  const m2m::Grid g = m2m::test::grid_from_rows({".....", "@@.@@"});
  const m2m::DistanceTable dist(g);
  const m2m::PlanningProblem problem{&g, &dist, {g.at(0, 3), g.at(0, 0)}, {g.at(0, 2), g.at(0, 4)}};
  const m2m::Budget clockless{1, std::numeric_limits<double>::infinity()};
  const m2m::PlanResult once = make_pp("{budget: {iterations: 1}}")->plan(problem, clockless);
  CHECK_FALSE(once.success);
  CHECK(once.nodes == 0);
  const m2m::Budget ten{10, std::numeric_limits<double>::infinity()};
  const m2m::PlanResult r = make_pp("{seed: 3}")->plan(problem, ten);
  REQUIRE(r.success);
  CHECK(r.nodes >= 1);  // restarts
  CHECK(m2m::validate_plan(g, problem.starts, problem.goals, r.paths, 0).empty());
  CHECK(m2m::sum_of_costs(r.paths) == 7);
  CHECK(r.valid_for == std::numeric_limits<int>::max());
}

TEST_CASE("pp on random tiny instances: valid, never below the optimum, reproducible", "[pp]") {
  m2m::Rng rng(5);
  auto first = make_pp("{seed: 9}"), second = make_pp("{seed: 9}");
  const m2m::Budget budget{20, std::numeric_limits<double>::infinity()};
  int solved = 0;
  for (int k = 0; k < 300; ++k) {
    const int agents = k % 3 == 0 ? 3 : 2;
    const m2m::test::TinyInstance instance = m2m::test::random_tiny_instance(rng, agents, 3, 4);
    if (instance.starts.empty()) continue;
    const m2m::Grid& g = instance.grid;
    const std::vector<Cell>&starts = instance.starts, &goals = instance.goals;
    const m2m::DistanceTable dist(g);
    const m2m::PlanningProblem problem{&g, &dist, starts, goals};
    const m2m::PlanResult a = first->plan(problem, budget), b = second->plan(problem, budget);
    INFO("instance " << k);
    REQUIRE(a.success == b.success);
    CHECK(a.paths == b.paths);
    if (!a.success) continue;
    ++solved;
    REQUIRE(m2m::validate_plan(g, starts, goals, a.paths, 0).empty());
    const long long optimum = m2m::test::optimal_soc(g, starts, goals);
    REQUIRE(optimum >= 0);
    CHECK(m2m::sum_of_costs(a.paths) >= optimum);
  }
  CHECK(solved >= 150);
}

TEST_CASE("Fallback: a robot that cannot reach its goal holds the nearest free cell", "[pp]") {
  // Robot 0 (first) rests on (0,2) from t = 2 and seals the corridor; robot 1 cannot pass it to
  // (0,1), so it keeps its start, the nearest cell it can hold.
  const m2m::Grid g = m2m::test::grid_from_rows({"...."});
  const m2m::DistanceTable dist(g);
  const m2m::PlanningProblem problem{&g, &dist, {g.at(0, 0), g.at(0, 3)}, {g.at(0, 2), g.at(0, 1)}};
  const m2m::PrioritizedPlan plan =
      m2m::plan_prioritized_fallback(problem, {0, 1}, m2m::Budget{}, 64, 16);
  REQUIRE(plan.result.success);
  CHECK(plan.substituted == 1);
  CHECK(plan.goals == std::vector<Cell>{g.at(0, 2), g.at(0, 3)});
  CHECK(plan.result.paths[1] == m2m::Path{g.at(0, 3)});
  CHECK(m2m::validate_plan(g, problem.starts, plan.goals, plan.result.paths, 0).empty());
}

TEST_CASE("pp plugin: budget and seed, echoed; bad values rejected", "[pp]") {
  const auto p = make_pp("{budget: {iterations: 7}, seed: 4}");
  CHECK(p->params()["seed"] == 4);
  CHECK(p->params()["budget"]["iterations"] == 7);
  CHECK(p->budget().iterations == 7);
  CHECK_THROWS_WITH(make_pp("{seed: -1}"), Catch::Contains("planner.seed"));
  CHECK_THROWS_WITH(make_pp("{restarts: 3}"), Catch::Contains("restarts"));
}

TEST_CASE("pp: recover() plans a round no order solves with the fallback window", "[pp]") {
  // Two robots that must pass each other in a 1-wide corridor (they meet at t = 4..5): no full
  // plan exists; with a window the second robot keeps clear of the first for W ticks.
  const m2m::Grid g = m2m::test::grid_from_rows({".........."});
  const m2m::DistanceTable dist(g);
  const m2m::PlanningProblem problem{&g, &dist, {g.at(0, 0), g.at(0, 9)}, {g.at(0, 8), g.at(0, 1)}};
  const std::string low = GENERATE(as<std::string>{}, "sipp", "astar");
  const m2m::Budget budget{20, std::numeric_limits<double>::infinity()};
  for (const int w : {2, 6}) {
    const auto pp = make_pp("{fallback_window: " + std::to_string(w) + ", low_level: " + low + "}");
    INFO("low level " << low << ", window " << w);
    CHECK_FALSE(pp->plan(problem, budget).success);
    const m2m::PlanResult r = pp->recover(problem, budget);
    REQUIRE(r.success);
    CHECK(r.valid_for == w);
    for (std::size_t i = 0; i < 2; ++i) {
      CHECK(r.paths[i].front() == problem.starts[i]);
      CHECK(r.paths[i].back() == problem.goals[i]);
    }
    CHECK(m2m::test::validate_window(g, problem.starts, r.paths, w) == "");
  }
  CHECK_FALSE(make_pp("{fallback_window: 0}")->recover(problem, budget).success);
}

TEST_CASE("pp plugin: low_level and fallback_window echoed and checked", "[pp]") {
  const auto p = make_pp("{}");
  CHECK(p->params()["fallback_window"] == 10);
  CHECK(p->params()["low_level"] == "sipp");
  CHECK_THROWS_WITH(make_pp("{low_level: dfs}"),
                    Catch::Contains("planner.low_level") && Catch::Contains("astar"));
  CHECK_THROWS_WITH(make_pp("{fallback_window: -1}"), Catch::Contains("planner.fallback_window"));
}
