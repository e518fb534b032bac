// Property tests over long randomized runs (issue #7, "Invariants over long runs"): every
// allocator of the builtin registry (iterated by name, so a new one is covered without a change
// here) with the pbs planner, on the three 27x50 layouts at the paper's densities 30/60/90%
// (Table III), checked after every tick by test::SimObserver (tests/sim_observer.hpp); and every
// allocator with each other registered planner, in shorter runs. Allocators
// run on iteration budgets only and pbs keeps its defaults (its 1 s clock is far above these runs'
// solves, except with 100 robots, see below), so a run is reproducible from its allocator, map,
// density, robots and seed, and a failure names the tick.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "builtin_registries.hpp"
#include "grid/layouts.hpp"
#include "sim/simulation.hpp"
#include "sim_observer.hpp"

using namespace m2m;

namespace {

struct Case {
  std::string map;
  double density;
  int agents;
  std::uint64_t seed;
  std::int64_t ticks;
};

const BuiltinRegistries& registries() {
  static const BuiltinRegistries reg;
  return reg;
}

// One Warehouse (grid + distance table) per map, shared by every run like a sweep does.
const Warehouse& warehouse(const std::string& map) {
  static std::map<std::string, std::unique_ptr<Warehouse>> cache;
  auto& w = cache[map];
  if (!w) w = std::make_unique<Warehouse>(load_map_spec(map).grid);
  return *w;
}

// Defaults, except an iteration budget (and no clock) for anytime allocators, so that a run
// does not depend on the machine's load (DESIGN.md §2 "Budgets"). Whether an allocator has a
// budget is read from its echoed defaults, so a new allocator needs no change here.
std::unique_ptr<Allocator> make_allocator(const std::string& name) {
  const auto& reg = registries().allocators;
  auto allocator = reg.make(name, YAML::Node(), "test", "methods." + name);
  if (!allocator->params().contains("budget")) return allocator;
  return reg.make(name, YAML::Load("{budget: {iterations: 20, time_limit_s: .inf}}"), "test",
                  "methods." + name);
}

struct Outcome {
  RunMetrics metrics;
  std::vector<double> fill;  // storage fill in percent after every tick
};

// The simulation parameters of a case: the paper's defaults but for the case's own.
SimParams sim_params(const Case& c, const std::string& allocator_name) {
  SimParams p;
  p.ticks = c.ticks;
  p.agents = c.agents;
  p.density = c.density;
  p.seed = c.seed;
  p.allocator_name = allocator_name;
  return p;
}

// Runs `c` with `allocator_name`, checking the invariants after every tick; the first violation
// fails the test with its tick. `planner_params` null: the planner's defaults.
Outcome run_observed(const std::string& allocator_name, const Case& c,
                     const YAML::Node& planner_params = YAML::Node(),
                     const std::string& planner_name = "pbs") {
  auto allocator = make_allocator(allocator_name);
  auto planner = registries().planners.make(planner_name, planner_params, "test", "planner");
  const SimParams p = sim_params(c, allocator_name);
  Simulation sim(warehouse(c.map), *allocator, *planner, p);
  test::SimObserver observer(sim, allocator->beta(), p.tasks.max_active);
  while (sim.tick() < c.ticks) {
    // The simulation validates every allocation and every executed joint move itself and throws
    // on a violation (DESIGN.md §2): a collision or an illegal move fails the test here.
    try {
      sim.step();
    } catch (const SimulationError& e) {
      FAIL("SimulationError: " << e.what());
    }
    const std::string violation = observer.check();
    if (!violation.empty()) FAIL(violation);
  }
  return {sim.metrics(), observer.fill_history()};
}

// Mean of |fill - density| over the second half of the run (the first half is the warm-up).
double mean_fill_deviation(const std::vector<double>& fill_pct, double density) {
  const std::size_t half = fill_pct.size() / 2;
  double sum = 0.0;
  for (std::size_t t = half; t < fill_pct.size(); ++t)
    sum += std::abs(fill_pct[t] / 100.0 - density);
  return sum / static_cast<double>(fill_pct.size() - half);
}

// The storage fill follows the initial density by the feedback rule of DESIGN.md §1 (the paper:
// the density "is maintained throughout the simulation"), but not exactly: the rule sees only the
// storage fill, while the items of open tasks are outside storage (an outbound item leaves when
// picked, an inbound item waits on its station until dropped), and up to max_active = 120 tasks
// are open. At 30% (gain 1 per percent) p_in saturates 0.35 points off target, so the fill
// swings around it with the lag of the task pool. Measured mean |fill - density| over the second
// half: at most 0.016 in the 8-40-robot runs below, 0.035 with 100 robots; hence 0.05.
constexpr double kFillBand = 0.05;

// Five cases per allocator: the maps cycle, the densities follow a Latin-square rotation by the
// allocator's index (each map and each density at least once per allocator, all 9 map x density
// pairs across allocators), robot counts cycle 8/20/40 (also rotated), seeds 1..5.
std::vector<Case> cases_for(std::size_t allocator_index) {
  static const std::vector<std::string> maps{"restricted", "open_top", "open"};
  static const std::vector<double> densities{0.3, 0.6, 0.9};
  static const std::vector<int> agents{8, 20, 40};
  std::vector<Case> out;
  for (std::size_t j = 0; j < 5; ++j)
    out.push_back({maps[j % 3], densities[(j + j / 3 + allocator_index) % 3],
                   agents[(j + 2 * allocator_index) % 3], j + 1, 1000});
  return out;
}

}  // namespace

TEST_CASE("Lifelong invariants hold after every tick for every registered allocator",
          "[sim][properties]") {
  const std::vector<std::string> names = registries().allocators.names();
  REQUIRE(names.size() >= 5);
  for (std::size_t a = 0; a < names.size(); ++a) {
    for (const Case& c : cases_for(a)) {
      DYNAMIC_SECTION(names[a] << " on " << c.map << ", density " << c.density << ", " << c.agents
                               << " robots, seed " << c.seed) {
        const Outcome o = run_observed(names[a], c);
        CHECK(o.metrics.collisions == 0);
        CHECK(o.metrics.tasks_completed > 0);
        CHECK(mean_fill_deviation(o.fill, c.density) <= kFillBand);
      }
    }
  }
}

// A planner's defaults, except an iteration budget without a clock when it has a budget (as for
// the allocators above), so that a run does not depend on the machine's load.
YAML::Node clockless_planner_params(const std::string& name) {
  const auto planner = registries().planners.make(name, YAML::Node(), "test", "planner");
  if (!planner->params().contains("budget")) return YAML::Node();
  return YAML::Load("{budget: {iterations: 200, time_limit_s: .inf}}");
}

TEST_CASE("Lifelong invariants hold for every allocator with every other planner",
          "[sim][properties]") {
  // pbs is covered by the cases above; every other registered planner (iterated by name, so a
  // new one is covered without a change here) runs every allocator once, on the three 27x50
  // layouts in turn, with shorter runs and 20 robots to keep the suite fast under ASan.
  static const std::vector<std::string> maps{"restricted", "open_top", "open"};
  const std::vector<std::string> allocators = registries().allocators.names();
  for (const std::string& planner : registries().planners.names()) {
    if (planner == "pbs") continue;
    const YAML::Node params = clockless_planner_params(planner);
    for (std::size_t a = 0; a < allocators.size(); ++a) {
      const Case c{maps[a % 3], a % 2 ? 0.6 : 0.3, 20, a + 1, 300};
      DYNAMIC_SECTION(planner << " with " << allocators[a] << " on " << c.map << ", density "
                              << c.density) {
        const Outcome o = run_observed(allocators[a], c, params, planner);
        CHECK(o.metrics.collisions == 0);
        CHECK(o.metrics.tasks_completed > 0);
      }
    }
  }
}

TEST_CASE("Lifelong invariants hold with more robots than home cells", "[sim][properties]") {
  // restricted-27x50 has 93 home cells: 100 robots park 7 on free travel cells
  // (sim/robot_starts.hpp). With 100 robots a failing PBS call runs to its 1 s clock (measured
  // 0.4-0.6 s each, 100-250 failures per 600 ticks), which would make the run slow and dependent
  // on the machine's load; a node budget alone keeps it deterministic (README: a 40-robot solve
  // on these maps needs tens to hundreds of nodes), and deadlock breaking handles the failures.
  const YAML::Node pbs = YAML::Load("{budget: {iterations: 500, time_limit_s: .inf}}");
  const std::vector<std::string> names = registries().allocators.names();
  for (std::size_t a = 0; a < names.size(); ++a) {
    const Case c{"restricted", a % 2 ? 0.6 : 0.3, 100, 6, 300};
    DYNAMIC_SECTION(names[a] << ", density " << c.density) {
      REQUIRE(c.agents > static_cast<int>(warehouse(c.map).grid.homes.size()));
      const Outcome o = run_observed(names[a], c, pbs);
      CHECK(o.metrics.collisions == 0);
      CHECK(o.metrics.tasks_completed > 0);
      CHECK(mean_fill_deviation(o.fill, c.density) <= kFillBand);
    }
  }
}

TEST_CASE("At 90% density the storage fill holds its target", "[sim][properties]") {
  // A regression test for the release rule (warehouse/task_stream.hpp): an earlier rule admitted
  // an inbound task only while empty storage cells outnumbered the inbound tasks waiting; below
  // 83% fill the feedback toward 90% saturates (p_in = 0.85), so inbound tasks took most of the
  // pool of 120 and the fill settled at 1 - (inbound waiting) / #storage: 71.7% at tick 2000 here,
  // about 75% (nearest) and 81% (m2m) on restricted. Only the fill is checked here; the
  // invariants of 90% runs are checked above.
  const Case c{"open_top", 0.9, 8, 1, 2000};
  auto allocator = make_allocator("nearest");
  auto planner = registries().planners.make("pbs", YAML::Node(), "test", "planner");
  Simulation sim(warehouse(c.map), *allocator, *planner, sim_params(c, "nearest"));
  std::vector<double> fill;
  while (sim.tick() < c.ticks) {
    sim.step();
    fill.push_back(sim.inventory().fill_pct());
  }
  CHECK(mean_fill_deviation(fill, c.density) <= kFillBand);
}

TEST_CASE("Lifelong invariants hold with ecbs's aisle and rectangle reasoning for every "
          "registered allocator",
          "[sim][properties][ecbs]") {
  // The full-horizon splits of aisle and rectangle reasoning (mapf/dead_end_aisles.hpp,
  // mapf/rectangle_reasoning.hpp) under every allocator's goals, with the lifelong fallback and a
  // node budget; restricted-27x50, whose dead-end aisles are the aisle split's case.
  const YAML::Node params = YAML::Load(
      "{budget: {iterations: 300, time_limit_s: .inf}, fallback_window: 10, fallback_after: 10, "
      "aisle_reasoning: true, rectangle_reasoning: true}");
  const std::vector<std::string> names = registries().allocators.names();
  for (std::size_t a = 0; a < names.size(); ++a) {
    DYNAMIC_SECTION(names[a] << " + ecbs on restricted") {
      const Outcome o =
          run_observed(names[a], Case{"restricted", 0.3, 40, a + 1, 200}, params, "ecbs");
      CHECK(o.metrics.collisions == 0);
      CHECK(o.metrics.planner_calls > 0);
      CHECK(o.metrics.tasks_completed > 0);
    }
  }
}

TEST_CASE("Lifelong invariants hold with the pibt planner for every registered allocator",
          "[sim][properties][pibt]") {
  // PIBT plans one tick per call (mapf/pibt_planner.hpp), so these runs also check that the
  // simulation replans every tick; 100 robots on restricted-27x50 crowd its dead-end aisles.
  static const std::vector<std::string> maps{"restricted", "open_top", "open"};
  const std::vector<std::string> names = registries().allocators.names();
  for (std::size_t a = 0; a < names.size(); ++a) {
    const Case c{maps[a % 3], a % 2 ? 0.6 : 0.3, a % 2 ? 40 : 100, a + 1, 600};
    DYNAMIC_SECTION(names[a] << " on " << c.map << ", " << c.agents << " robots") {
      const Outcome o = run_observed(names[a], c, YAML::Node(), "pibt");
      CHECK(o.metrics.collisions == 0);
      CHECK(o.metrics.planner_calls == c.ticks);
      CHECK(o.metrics.tasks_completed > 0);
    }
  }
}

TEST_CASE("Lifelong invariants hold with ecbs and its windowed fallback",
          "[sim][properties][ecbs]") {
  // ecbs with its lifelong fallback (as configs/planner_comparison_ecbs.yaml sets it) and a node
  // budget instead of the clock: the full-horizon search gives up after 10 nodes in many rounds,
  // so the windowed fallback (flex distribution, conflicts up to the window, the reused root)
  // plans them; 40 robots on the three 27x50 layouts at 30%.
  const YAML::Node params = YAML::Load(
      "{budget: {iterations: 300, time_limit_s: .inf}, fallback_window: 10, fallback_after: 10}");
  for (const std::string map : {"restricted", "open_top", "open"}) {
    DYNAMIC_SECTION("m2m + ecbs on " << map) {
      const Outcome o = run_observed("m2m", Case{map, 0.3, 40, 1, 300}, params, "ecbs");
      CHECK(o.metrics.collisions == 0);
      CHECK(o.metrics.tasks_completed > 0);
      CHECK(o.metrics.windowed_plans > 0);
    }
  }
}
