// Planning rounds that do not fail (issue 11, lifelong): when the full-horizon search fails, PBS
// and ECBS search again with a finite conflict window W (RHCR, Li et al. 2021) and return a plan
// valid for W ticks. The instance: two robots that must pass each other in a 1-wide corridor,
// which no plan can do (full-horizon search fails), while a plan for the ticks before they meet
// exists.
#include <yaml-cpp/yaml.h>

#include <catch2/catch.hpp>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>

#include "grid/distance_table.hpp"
#include "grid_fixture.hpp"
#include "mapf/ecbs.hpp"
#include "mapf/ecbs_planner.hpp"
#include "mapf/pbs_planner.hpp"
#include "mapf/plan_validation.hpp"
#include "util/input_error.hpp"
#include "window_validation.hpp"

namespace {

using m2m::Cell;
using m2m::test::validate_window;

struct Corridor {
  m2m::Grid grid = m2m::test::grid_from_rows({".........."});
  m2m::DistanceTable dist{grid};
  // Robot 0 from the west end to the second cell from the east end, robot 1 from the east end
  // to the second cell from the west end: they meet at t = 4..5.
  std::vector<Cell> starts{grid.at(0, 0), grid.at(0, 9)};
  std::vector<Cell> goals{grid.at(0, 8), grid.at(0, 1)};
  m2m::PlanningProblem problem() const { return {&grid, &dist, starts, goals}; }
};

void check_windowed(const Corridor& c, const m2m::PlanResult& r, int w) {
  REQUIRE(r.success);
  CHECK(r.valid_for == w);
  REQUIRE(r.paths.size() == 2);
  for (std::size_t i = 0; i < 2; ++i) {
    CHECK(r.paths[i].front() == c.starts[i]);
    CHECK(r.paths[i].back() == c.goals[i]);  // paths still lead to the goals
  }
  CHECK(validate_window(c.grid, c.starts, r.paths, w) == "");
}

}  // namespace

std::unique_ptr<m2m::Planner> make_pbs(const std::string& yaml) {
  m2m::PlannerRegistry registry("planner");
  m2m::register_pbs_planner(registry);
  return registry.make("pbs", YAML::Load(yaml), "cfg.yaml", "planner");
}

TEST_CASE("PBS: recover() solves a round full PBS cannot, with the fallback window",
          "[lifelong_plan]") {
  const Corridor c;
  const std::string low = GENERATE(as<std::string>{}, "sipp", "astar");
  const std::string common = "budget: {iterations: 1000}, low_level: " + low;
  const auto w2 = make_pbs("{fallback_window: 2, " + common + "}");
  const m2m::PlanResult full = w2->plan(c.problem(), w2->budget());
  CHECK_FALSE(full.success);
  CHECK(full.nodes < 1000);  // the tree is exhausted, not the budget
  // W = 2: the robots meet after the window, so the windowed root is the plan.
  const m2m::PlanResult r2 = w2->recover(c.problem(), w2->budget());
  check_windowed(c, r2, 2);
  CHECK(r2.nodes == 1);
  // W = 6: the meeting is inside the window; one robot gives way, which needs a split.
  const auto w6 = make_pbs("{fallback_window: 6, " + common + "}");
  const m2m::PlanResult r6 = w6->recover(c.problem(), w6->budget());
  check_windowed(c, r6, 6);
  CHECK(r6.nodes > 1);
  // Off (0), and in windowed mode (which never needs it): recover() fails.
  CHECK_FALSE(make_pbs("{fallback_window: 0, " + common + "}")->recover(c.problem(), {}).success);
  CHECK_FALSE(make_pbs("{window: 5, " + common + "}")->recover(c.problem(), {}).success);
}

TEST_CASE("PBS plugin: fallback_window is read, echoed and range-checked", "[lifelong_plan]") {
  CHECK(make_pbs("{}")->params()["fallback_window"] == 10);  // on by default
  CHECK(make_pbs("{fallback_window: 4}")->params()["fallback_window"] == 4);
  CHECK_THROWS_WITH(make_pbs("{fallback_window: -1}"), Catch::Contains("fallback_window"));
}

TEST_CASE("ECBS: a round unsolved within fallback_after nodes is solved with the window",
          "[lifelong_plan]") {
  const Corridor c;
  const double inf = std::numeric_limits<double>::infinity();
  m2m::EcbsOptions options;
  const m2m::PlanResult full = m2m::solve_ecbs(c.problem(), {100, inf}, options);
  CHECK_FALSE(full.success);
  CHECK(full.valid_for == std::numeric_limits<int>::max());
  options.fallback_after = 100;
  for (const int w : {2, 6}) {
    INFO("window " << w);
    options.fallback_window = w;
    const m2m::PlanResult r = m2m::solve_ecbs(c.problem(), {1000, inf}, options);
    check_windowed(c, r, w);
    // The bound certifies the relaxed (windowed) problem.
    CHECK(r.lower_bound > 0);
    CHECK(static_cast<double>(m2m::sum_of_costs(r.paths)) <= options.w * r.lower_bound);
    if (w == 2) {
      CHECK(r.nodes == full.nodes + 1);  // the windowed root is the plan
      // ... and it is the full-horizon root, reused: no low-level search after the full attempt.
      CHECK(r.low_level_calls == full.low_level_calls);
    }
    if (w == 6) CHECK(r.nodes > full.nodes + 1);
  }
  // A round solved at full horizon keeps its full, certified plan.
  m2m::PlanningProblem easy = c.problem();
  easy.goals = {c.grid.at(0, 3), c.grid.at(0, 6)};
  const m2m::PlanResult solved = m2m::solve_ecbs(easy, {1000, inf}, options);
  REQUIRE(solved.success);
  CHECK(solved.valid_for == std::numeric_limits<int>::max());
  CHECK(m2m::validate_plan(c.grid, easy.starts, easy.goals, solved.paths, 20) == "");
  CHECK(m2m::sum_of_costs(solved.paths) == 3 + 3);
}

TEST_CASE("ECBS plugin: fallback_window and fallback_after are read and range-checked",
          "[lifelong_plan]") {
  m2m::PlannerRegistry registry("planner");
  m2m::register_ecbs_planner(registry);
  const auto def = registry.make("ecbs", YAML::Load("{}"), "cfg.yaml", "planner");
  CHECK(def->params()["fallback_window"] == 0);  // off by default: `m2m plan` stays full
  const auto on = registry.make("ecbs", YAML::Load("{fallback_window: 10, fallback_after: 50}"),
                                "cfg.yaml", "planner");
  CHECK(on->params()["fallback_window"] == 10);
  CHECK(on->params()["fallback_after"] == 50);
  CHECK_THROWS_WITH(
      registry.make("ecbs", YAML::Load("{fallback_after: -1}"), "cfg.yaml", "planner"),
      Catch::Contains("fallback_after"));
}

TEST_CASE("ECBS: the windowed fallback gets what is left of the call's budget",
          "[lifelong_plan][ecbs]") {
  // The full-horizon attempt spends its `fallback_after` nodes; the windowed search has the
  // remaining nodes only, so the call expands at most the budget's nodes in all.
  const Corridor c;
  const double inf = std::numeric_limits<double>::infinity();
  m2m::EcbsOptions options;
  options.fallback_after = 100;
  options.fallback_window = 6;
  const m2m::PlanResult ample = m2m::solve_ecbs(c.problem(), {1000, inf}, options);
  check_windowed(c, ample, 6);
  const std::int64_t windowed = ample.nodes - 100;  // the nodes the windowed search needs
  REQUIRE(windowed > 1);
  const m2m::PlanResult exact = m2m::solve_ecbs(c.problem(), {100 + windowed, inf}, options);
  check_windowed(c, exact, 6);
  CHECK(exact.nodes == ample.nodes);
  CHECK(exact.paths == ample.paths);  // an iteration budget: the same plan every time
  const m2m::PlanResult short_by_one =
      m2m::solve_ecbs(c.problem(), {100 + windowed - 1, inf}, options);
  CHECK_FALSE(short_by_one.success);
  CHECK(short_by_one.nodes == 100 + windowed - 1);
  // Nothing left after the full-horizon attempt: no windowed search at all.
  const m2m::PlanResult none = m2m::solve_ecbs(c.problem(), {100, inf}, options);
  CHECK_FALSE(none.success);
  CHECK(none.nodes == 100);
}
