// Priority-Based Search (mapf/pbs.hpp) and its plugin: hand-checked optimal instances, a target
// conflict, failure within budget on unsolvable instances, windowed mode, a randomized check of
// every returned plan against the independent validator and a brute-force makespan oracle, the
// plugin's parameters, and MovingAI .scen reading / mapf-visualizer writing.
#include <algorithm>
#include <catch2/catch.hpp>
#include <map>
#include <queue>
#include <sstream>

#include "grid/distance_table.hpp"
#include "grid_fixture.hpp"
#include "mapf/pbs.hpp"
#include "mapf/pbs_planner.hpp"
#include "mapf/plan_validation.hpp"
#include "mapf/scen.hpp"
#include "util/input_error.hpp"
#include "util/rng.hpp"
#include "window_validation.hpp"

namespace {

using m2m::Cell;
using m2m::Path;
using m2m::test::validate_window;

m2m::Grid make_grid(const std::vector<std::string>& rows) {
  return m2m::test::grid_from_rows(rows);
}

m2m::Budget nodes(std::int64_t n) {
  return m2m::Budget{n, std::numeric_limits<double>::infinity()};
}

// The PBS tests run with both low levels (they give the same costs; [sipp] checks it).
m2m::PbsLowLevel generate_low_level() {
  return GENERATE(m2m::PbsLowLevel::kSipp, m2m::PbsLowLevel::kAStar);
}

m2m::PlanResult solve(m2m::PbsLowLevel low, const m2m::Grid& grid, const std::vector<Cell>& starts,
                      const std::vector<Cell>& goals, const m2m::Budget& budget, int window = 0) {
  const m2m::DistanceTable dist(grid);
  return m2m::solve_pbs({&grid, &dist, starts, goals}, budget, m2m::PbsOptions{window, low});
}

// Minimum makespan by breadth-first search over joint states (tiny instances only); -1 when
// the goals cannot be reached.
int brute_force_makespan(const m2m::Grid& grid, const std::vector<Cell>& starts,
                         const std::vector<Cell>& goals) {
  std::map<std::vector<Cell>, int> seen{{starts, 0}};
  std::queue<std::vector<Cell>> queue;
  queue.push(starts);
  const std::size_t n = starts.size();
  while (!queue.empty()) {
    const std::vector<Cell> cur = queue.front();
    queue.pop();
    const int d = seen[cur];
    if (cur == goals) return d;
    // Enumerate every joint move, rejecting vertex and swap conflicts.
    std::vector<std::vector<Cell>> options(n);
    for (std::size_t i = 0; i < n; ++i) {
      std::array<Cell, 4> nb;
      const int k = grid.neighbors(cur[i], nb);
      options[i].assign(nb.begin(), nb.begin() + k);
      options[i].push_back(cur[i]);
    }
    std::vector<std::size_t> pick(n, 0);
    while (true) {
      std::vector<Cell> next(n);
      for (std::size_t i = 0; i < n; ++i) next[i] = options[i][pick[i]];
      bool ok = true;
      for (std::size_t i = 0; i < n && ok; ++i)
        for (std::size_t j = i + 1; j < n && ok; ++j)
          ok = next[i] != next[j] && !(next[i] == cur[j] && next[j] == cur[i]);
      if (ok && !seen.count(next)) {
        seen[next] = d + 1;
        queue.push(next);
      }
      std::size_t i = 0;
      while (i < n && ++pick[i] == options[i].size()) pick[i++] = 0;
      if (i == n) break;
    }
  }
  return -1;
}

}  // namespace

TEST_CASE("PBS: two robots swap through a corridor with one pocket", "[pbs]") {
  const m2m::PbsLowLevel low = generate_low_level();
  // Row 0 is a 1-wide corridor (0,0)..(0,4); (1,1) is the only pocket. Robot 0: (0,0) -> (0,4),
  // robot 1: (0,4) -> (0,0), both at distance 4. Someone must step into the pocket (+2 moves).
  //  - Robot 0 ducks: it is in the pocket at t=2 at the earliest; robot 1 passes (0,1) at t=3 and
  //    reaches (0,0) at t=4 (cost 4); robot 0 re-enters (0,1) at t=4 and reaches (0,4) at t=7
  //    (cost 7): 11.
  //  - Robot 1 ducks: it reaches the pocket at t=4 at the earliest, so robot 0 enters (0,1) at
  //    t=4 at the earliest (cost >= 7) and robot 1 costs >= 6: >= 13.
  // So the optimum is 11, makespan 7. PBS finds it: the child "robot 0 first" fails (robot 1
  // cannot reach the pocket before robot 0 passes it), the other child is this plan.
  const m2m::Grid grid = make_grid({".....", "@.@@@"});
  const std::vector<Cell> starts = {grid.at(0, 0), grid.at(0, 4)};
  const std::vector<Cell> goals = {grid.at(0, 4), grid.at(0, 0)};
  const m2m::PlanResult r = solve(low, grid, starts, goals, nodes(100));
  REQUIRE(r.success);
  CHECK(m2m::validate_plan(grid, starts, goals, r.paths, 0) == "");
  CHECK(m2m::sum_of_costs(r.paths) == 11);
  CHECK(m2m::makespan(r.paths) == 7);
  CHECK(m2m::path_cost(r.paths[1]) == 4);
  CHECK(r.nodes == 2);  // the root and its one feasible child
  CHECK(brute_force_makespan(grid, starts, goals) == 7);
}

TEST_CASE("PBS: a robot backs out of a dead-end aisle and returns", "[pbs]") {
  const m2m::PbsLowLevel low = generate_low_level();
  //  @ . @ @     (0,1) is the dead end of the aisle (0,1)-(1,1)
  //  @ . @ @
  //  . . . .     corridor
  // Robot 0 rests at (1,1) (its goal is its start); robot 1 comes from (2,3) to (0,1), distance 4,
  // passing (1,1) at t=3 at the earliest. Robot 0 must leave at t=1 ((2,1) is robot 1's at t=2),
  // step aside to (2,0) at t=2, follow back to (2,1) at t=3 and re-enter (1,1) at t=4 when robot
  // 1 moves on to (0,1). Both costs are lower bounds (robot 0 cannot be home before robot 1 has
  // passed (1,1)): sum of costs 4 + 4 = 8, makespan 4.
  const m2m::Grid grid = make_grid({"@.@@", "@.@@", "...."});
  const std::vector<Cell> starts = {grid.at(1, 1), grid.at(2, 3)};
  const std::vector<Cell> goals = {grid.at(1, 1), grid.at(0, 1)};
  const m2m::PlanResult r = solve(low, grid, starts, goals, nodes(100));
  REQUIRE(r.success);
  CHECK(m2m::validate_plan(grid, starts, goals, r.paths, 0) == "");
  CHECK(m2m::sum_of_costs(r.paths) == 8);
  CHECK(m2m::makespan(r.paths) == 4);
  CHECK(r.paths[0] ==
        Path{grid.at(1, 1), grid.at(2, 1), grid.at(2, 0), grid.at(2, 1), grid.at(1, 1)});
  CHECK(brute_force_makespan(grid, starts, goals) == 4);
}

TEST_CASE("PBS: target conflict with a robot that has arrived", "[pbs]") {
  const m2m::PbsLowLevel low = generate_low_level();
  // 2 x 4 open grid. Robot 0: (0,1) -> (0,2), arrives at t=1; robot 1: (0,0) -> (0,3) straight
  // through (0,2) at t=2, where robot 0 rests: the root's first conflict is a target conflict.
  // Either robot 1 detours through row 1 (cost 5, total 1 + 5) or robot 0 dodges robot 1 and
  // finishes at t=3 (3 + 3); 5 is impossible (robot 1 straight forces robot 0 to finish after
  // t=2; robot 1 with one wait cannot pass the resting robot 0). Optimum 6.
  const m2m::Grid grid = make_grid({"....", "...."});
  const std::vector<Cell> starts = {grid.at(0, 1), grid.at(0, 0)};
  const std::vector<Cell> goals = {grid.at(0, 2), grid.at(0, 3)};
  const m2m::PlanResult r = solve(low, grid, starts, goals, nodes(100));
  REQUIRE(r.success);
  CHECK(m2m::validate_plan(grid, starts, goals, r.paths, 0) == "");
  CHECK(m2m::sum_of_costs(r.paths) == 6);
}

TEST_CASE("PBS fails within its budget on unsolvable instances", "[pbs]") {
  const m2m::PbsLowLevel low = generate_low_level();
  // Two robots swapping ends of a 1-wide corridor: both children of the root fail at once.
  const m2m::Grid corridor = make_grid({"......"});
  const std::vector<Cell> starts = {corridor.at(0, 0), corridor.at(0, 5)};
  const std::vector<Cell> goals = {corridor.at(0, 5), corridor.at(0, 0)};
  const m2m::PlanResult r = solve(low, corridor, starts, goals, nodes(1000));
  CHECK_FALSE(r.success);
  CHECK(r.nodes == 1);
  CHECK(r.paths.empty());
  CHECK(brute_force_makespan(corridor, starts, goals) == -1);

  // A goal walled off: the root fails, no node is expanded.
  const m2m::Grid walled = make_grid({"..@.."});
  const m2m::PlanResult w = solve(low, walled, {walled.at(0, 0)}, {walled.at(0, 4)}, nodes(1000));
  CHECK_FALSE(w.success);
  CHECK(w.nodes == 0);

  // A zero budget expands nothing.
  const m2m::Grid open = make_grid({"...", "..."});
  const m2m::PlanResult z = solve(low, open, {open.at(0, 0)}, {open.at(1, 2)}, nodes(0));
  CHECK_FALSE(z.success);
  CHECK(z.nodes == 0);

  // Three robots in a corridor with one pocket cycle through priorities: the node budget ends it.
  const m2m::Grid pocket = make_grid({".......", "@@@.@@@"});
  const std::vector<Cell> s3 = {pocket.at(0, 0), pocket.at(0, 1), pocket.at(0, 6)};
  const std::vector<Cell> g3 = {pocket.at(0, 6), pocket.at(0, 5), pocket.at(0, 0)};
  const m2m::PlanResult p = solve(low, pocket, s3, g3, nodes(5));
  CHECK(p.nodes <= 5);
  if (p.success) CHECK(m2m::validate_plan(pocket, s3, g3, p.paths, 0) == "");
}

namespace {

// A random open grid (20% obstacles) and n robots with distinct starts and goals inside the
// largest connected region.
struct RandomInstance {
  m2m::Grid grid;
  std::vector<Cell> starts, goals;
};

RandomInstance random_instance(m2m::Rng& rng) {
  RandomInstance ins;
  const int h = static_cast<int>(m2m::uniform_int(rng, 3, 7));
  const int w = static_cast<int>(m2m::uniform_int(rng, 3, 7));
  std::vector<std::string> rows(static_cast<std::size_t>(h),
                                std::string(static_cast<std::size_t>(w), '.'));
  for (auto& r : rows)
    for (char& ch : r)
      if (m2m::uniform_real(rng) < 0.2) ch = '@';
  ins.grid = make_grid(rows);
  // Largest component by flood fill.
  std::vector<int> comp(static_cast<std::size_t>(ins.grid.size()), -1);
  std::vector<std::vector<Cell>> comps;
  for (Cell c = 0; c < ins.grid.size(); ++c) {
    if (!ins.grid.passable(c) || comp[static_cast<std::size_t>(c)] >= 0) continue;
    comps.emplace_back();
    std::vector<Cell> stack = {c};
    comp[static_cast<std::size_t>(c)] = static_cast<int>(comps.size()) - 1;
    while (!stack.empty()) {
      const Cell x = stack.back();
      stack.pop_back();
      comps.back().push_back(x);
      std::array<Cell, 4> nb;
      const int k = ins.grid.neighbors(x, nb);
      for (int i = 0; i < k; ++i)
        if (comp[static_cast<std::size_t>(nb[static_cast<std::size_t>(i)])] < 0) {
          comp[static_cast<std::size_t>(nb[static_cast<std::size_t>(i)])] =
              comp[static_cast<std::size_t>(x)];
          stack.push_back(nb[static_cast<std::size_t>(i)]);
        }
    }
  }
  std::vector<Cell> region;
  for (const auto& cc : comps)
    if (cc.size() > region.size()) region = cc;
  std::sort(region.begin(), region.end());
  const int n = static_cast<int>(std::min<std::int64_t>(m2m::uniform_int(rng, 2, 8),
                                                        static_cast<std::int64_t>(region.size())));
  auto draw = [&](std::vector<Cell> pool) {
    std::vector<Cell> out;
    for (int i = 0; i < n; ++i) {
      const auto j = static_cast<std::size_t>(
          m2m::uniform_int(rng, 0, static_cast<std::int64_t>(pool.size()) - 1));
      out.push_back(pool[j]);
      pool.erase(pool.begin() + static_cast<std::ptrdiff_t>(j));
    }
    return out;
  };
  ins.starts = draw(region);
  ins.goals = draw(region);
  return ins;
}

}  // namespace

TEST_CASE("PBS windowed: conflicts after the window are left alone", "[pbs]") {
  const m2m::PbsLowLevel low = generate_low_level();
  // The 1-wide corridor swap is unsolvable, but the robots meet only at t=3: with w = 2 the
  // root's shortest paths are a valid windowed plan.
  const m2m::Grid grid = make_grid({"......."});
  const std::vector<Cell> starts = {grid.at(0, 0), grid.at(0, 6)};
  const std::vector<Cell> goals = {grid.at(0, 6), grid.at(0, 0)};
  const m2m::PlanResult r = solve(low, grid, starts, goals, nodes(100), 2);
  REQUIRE(r.success);
  CHECK(r.valid_for == 2);
  CHECK(r.nodes == 1);
  CHECK(r.paths[0].back() == goals[0]);
  CHECK(r.paths[1].back() == goals[1]);
  // With w = 3 the meeting is inside the window: one robot waits a tick, and the plan is
  // collision-free for 3 ticks (they pass through each other later, which a replan after h <= w
  // ticks must sort out).
  const m2m::PlanResult r3 = solve(low, grid, starts, goals, nodes(100), 3);
  REQUIRE(r3.success);
  CHECK(r3.nodes == 2);
  CHECK(validate_window(grid, starts, r3.paths, 3) == "");
  CHECK(m2m::sum_of_costs(r3.paths) == 6 + 7);
  // Full mode reports an unbounded validity.
  const m2m::PlanResult full = solve(low, grid, {grid.at(0, 0)}, {grid.at(0, 3)}, nodes(10));
  CHECK(full.valid_for == std::numeric_limits<int>::max());
}

TEST_CASE("PBS randomized: every returned plan is valid and no better than the oracle", "[pbs]") {
  const m2m::PbsLowLevel low = generate_low_level();
  int solved = 0, oracle_checked = 0, windowed_solved = 0;
  const int runs = 300;
  for (int seed = 1; seed <= runs; ++seed) {
    m2m::Rng rng(static_cast<std::uint64_t>(seed));
    const RandomInstance ins = random_instance(rng);
    const m2m::PlanResult r = solve(low, ins.grid, ins.starts, ins.goals, nodes(2000));
    CHECK(r.nodes <= 2000);
    if (r.success) {
      ++solved;
      INFO("seed " << seed);
      CHECK(m2m::validate_plan(ins.grid, ins.starts, ins.goals, r.paths, 0) == "");
      const m2m::DistanceTable dist(ins.grid);
      for (std::size_t i = 0; i < ins.starts.size(); ++i)
        CHECK(m2m::path_cost(r.paths[i]) >= dist(ins.starts[i], ins.goals[i]));
    }
    // Brute force on the instances small enough for it: PBS never beats the optimal makespan,
    // and never claims success where there is no solution.
    if (ins.starts.size() <= 3) {
      ++oracle_checked;
      const int best = brute_force_makespan(ins.grid, ins.starts, ins.goals);
      INFO("seed " << seed << " oracle makespan " << best);
      if (best < 0) CHECK_FALSE(r.success);
      if (r.success) CHECK(m2m::makespan(r.paths) >= best);
    }
    const m2m::PlanResult wr = solve(low, ins.grid, ins.starts, ins.goals, nodes(2000), 3);
    if (wr.success) {
      ++windowed_solved;
      INFO("seed " << seed << " windowed");
      CHECK(wr.valid_for == 3);
      CHECK(validate_window(ins.grid, ins.starts, wr.paths, 3) == "");
      for (std::size_t i = 0; i < ins.starts.size(); ++i) CHECK(wr.paths[i].back() == ins.goals[i]);
    }
  }
  // Same seeds, iteration budget only: these counts are reproducible.
  INFO("solved " << solved << ", windowed " << windowed_solved << " of " << runs);
  CHECK(solved >= runs * 8 / 10);
  CHECK(windowed_solved >= solved);
  CHECK(oracle_checked >= 30);
}

TEST_CASE("pbs plugin: parameters, defaults and registration", "[pbs]") {
  m2m::PlannerRegistry registry("planner");
  m2m::register_builtin_planners(registry);
  REQUIRE(registry.find("pbs") != nullptr);

  const auto def = registry.make("pbs", YAML::Node(), "cfg.yaml", "planner");
  CHECK(def->budget().iterations == 100000);
  CHECK(def->budget().time_limit_s == 1.0);
  CHECK(def->replan_period() == 0);
  CHECK(def->params()["window"] == 0);
  CHECK(def->params()["replan_every"] == 5);
  CHECK(def->params()["budget"]["time_limit_s"] == 1.0);
  CHECK(def->params()["low_level"] == "sipp");
  CHECK(def->params()["restarts"] == 0);
  CHECK(def->params()["restart_backtracks"] == 8);
  CHECK(registry.make("pbs", YAML::Load("{restart_backtracks: 0}"), "cfg.yaml", "planner")
            ->params()["restart_backtracks"] == 0);
  CHECK_THROWS_WITH(
      registry.make("pbs", YAML::Load("{restart_backtracks: -1}"), "cfg.yaml", "planner"),
      Catch::Contains("cfg.yaml:1") && Catch::Contains("planner.restart_backtracks") &&
          Catch::Contains("[0, 1000000000]"));
  CHECK(registry.make("pbs", YAML::Load("{low_level: astar}"), "cfg.yaml", "planner")
            ->params()["low_level"] == "astar");
  CHECK_THROWS_WITH(
      registry.make("pbs", YAML::Load("{low_level: dijkstra}"), "cfg.yaml", "planner"),
      Catch::Contains("cfg.yaml:1") && Catch::Contains("planner.low_level") &&
          Catch::Contains("unknown value 'dijkstra'") &&
          Catch::Contains("expected one of: sipp, astar"));

  const auto win =
      registry.make("pbs", YAML::Load("{window: 5, replan_every: 5, budget: {iterations: 50}}"),
                    "cfg.yaml", "planner");
  CHECK(win->replan_period() == 5);
  CHECK(win->budget().iterations == 50);
  CHECK(win->params()["window"] == 5);

  CHECK_THROWS_WITH(registry.make("pbs", YAML::Load("{windw: 5}"), "cfg.yaml", "planner"),
                    Catch::Contains("cfg.yaml:1") && Catch::Contains("planner.windw") &&
                        Catch::Contains("did you mean 'window'"));
  CHECK_THROWS_WITH(
      registry.make("pbs", YAML::Load("{window: 3, replan_every: 5}"), "cfg.yaml", "planner"),
      Catch::Contains("planner.replan_every") && Catch::Contains("at most window (3)"));
  CHECK_THROWS_AS(registry.make("pbs", YAML::Load("{window: -1}"), "cfg.yaml", "planner"),
                  m2m::InputError);

  // The plugin plans like solve_pbs.
  const m2m::Grid grid = make_grid({".....", "@.@@@"});
  const m2m::DistanceTable dist(grid);
  const m2m::PlanResult r =
      def->plan({&grid, &dist, {grid.at(0, 0), grid.at(0, 4)}, {grid.at(0, 4), grid.at(0, 0)}},
                def->budget());
  REQUIRE(r.success);
  CHECK(m2m::sum_of_costs(r.paths) == 11);
}

TEST_CASE("scen: MovingAI rows, the first k, coordinates x = column", "[pbs]") {
  const m2m::Grid grid = make_grid({"....", "..@.", "...."});  // width 4, height 3
  const std::string text =
      "version 1\n"
      "0\tm.map\t4\t3\t0\t0\t3\t2\t5.0\n"
      "0\tm.map\t4\t3\t3\t0\t1\t2\t4\n"
      "1\tm.map\t4\t3\t1\t1\t0\t2\t2\n";
  const m2m::Scenario two = m2m::parse_scen_text(text, "t.scen", grid, 2);
  REQUIRE(two.starts.size() == 2);
  CHECK(two.starts[0] == grid.at(0, 0));
  CHECK(two.goals[0] == grid.at(2, 3));
  CHECK(two.starts[1] == grid.at(0, 3));
  CHECK(two.goals[1] == grid.at(2, 1));
  CHECK(two.optimal_lengths == std::vector<double>{5.0, 4.0});
  CHECK(two.map_name == "m.map");
  CHECK(m2m::parse_scen_text(text, "t.scen", grid, 0).starts.size() == 3);

  CHECK_THROWS_WITH(m2m::parse_scen_text(text, "t.scen", grid, 4),
                    Catch::Contains("asked for 4 agents but the scenario has only 3"));
  CHECK_THROWS_WITH(m2m::parse_scen_text("version 1\n0\tm.map\t4\t3\t0\t0\t3\n", "t.scen", grid, 1),
                    Catch::Contains("t.scen:2") && Catch::Contains("expected 9 tab-separated"));
  CHECK_THROWS_WITH(
      m2m::parse_scen_text("version 1\n0\tm.map\t4\t3\t0\tx\t3\t2\t5\n", "t.scen", grid, 1),
      Catch::Contains("t.scen:2") && Catch::Contains("'sy': expected an integer, got 'x'"));
  CHECK_THROWS_WITH(
      m2m::parse_scen_text("version 1\n0\tm.map\t5\t3\t0\t0\t3\t2\t5\n", "t.scen", grid, 1),
      Catch::Contains("t.scen:2") && Catch::Contains("5x3"));
  CHECK_THROWS_WITH(
      m2m::parse_scen_text("version 1\n0\tm.map\t4\t3\t2\t1\t3\t2\t5\n", "t.scen", grid, 1),
      Catch::Contains("t.scen:2") && Catch::Contains("start (2,1) is an obstacle"));
  CHECK_THROWS_WITH(m2m::parse_scen_text("version 1\n0\tm.map\t4\t3\t0\t0\t3\t2\t5\n"
                                         "0\tm.map\t4\t3\t0\t1\t3\t2\t5\n",
                                         "t.scen", grid, 2),
                    Catch::Contains("t.scen:3") && Catch::Contains("repeats the goal of line 2"));
  CHECK_THROWS_WITH(m2m::parse_scen_text("type octile\n", "t.scen", grid, 1),
                    Catch::Contains("t.scen:1") && Catch::Contains("expected 'version 1'"));
  CHECK_THROWS_AS(m2m::load_scen_file("/nonexistent/x.scen", grid, 1), m2m::InputError);
}

TEST_CASE("scen: the mapf-visualizer log", "[pbs]") {
  const m2m::Grid grid = make_grid({"...", "..."});
  // Robot 0 (0,0) -> (0,2) in two moves; robot 1 rests at (1,2).
  const std::vector<Path> paths = {{grid.at(0, 0), grid.at(0, 1), grid.at(0, 2)}, {grid.at(1, 2)}};
  std::ostringstream out;
  m2m::VisualizerLog info;
  info.map_file = "tiny.map";
  info.solved = true;
  info.comp_time_ms = 12;
  m2m::write_visualizer_log(out, grid, {grid.at(0, 0), grid.at(1, 2)},
                            {grid.at(0, 2), grid.at(1, 2)}, paths, info);
  CHECK(out.str() ==
        "agents=2\nmap_file=tiny.map\nsolver=pbs\nsolved=1\nsoc=2\nmakespan=2\ncomp_time=12\n"
        "starts=(0,0),(2,1),\ngoals=(2,0),(2,1),\nsolution=\n"
        "0:(0,0),(2,1),\n1:(1,0),(2,1),\n2:(2,0),(2,1),\n");
}

TEST_CASE("PBS restarts from a shuffled root within the budget, reproducibly", "[pbs]") {
  // The three robots of a corridor with one pocket: whatever the search does, the same seed and
  // node budget give the same result, a restart never exceeds the node budget, and a plan found
  // after restarts is valid.
  const m2m::Grid pocket = make_grid({".......", "@@@.@@@"});
  const m2m::DistanceTable dist(pocket);
  const std::vector<Cell> s3 = {pocket.at(0, 0), pocket.at(0, 1), pocket.at(0, 6)};
  const std::vector<Cell> g3 = {pocket.at(0, 6), pocket.at(0, 5), pocket.at(0, 0)};
  m2m::PbsOptions options;
  options.seed = 5;
  options.restarts = 100;
  const m2m::PlanResult a = m2m::solve_pbs({&pocket, &dist, s3, g3}, nodes(300), options);
  const m2m::PlanResult b = m2m::solve_pbs({&pocket, &dist, s3, g3}, nodes(300), options);
  CHECK(a.nodes <= 300);
  CHECK(a.success == b.success);
  CHECK(a.nodes == b.nodes);
  CHECK(a.paths == b.paths);
  if (a.success) CHECK(m2m::validate_plan(pocket, s3, g3, a.paths, 0) == "");
  // Without restarts the search stops when its one tree is exhausted.
  options.restarts = 0;
  const m2m::PlanResult once = m2m::solve_pbs({&pocket, &dist, s3, g3}, nodes(300), options);
  CHECK(once.nodes <= a.nodes);
  // Two robots that cannot swap in a corridor: the root and each restart's root, one node each.
  const m2m::Grid corridor = make_grid({"......"});
  const m2m::DistanceTable cd(corridor);
  options.restarts = 100;
  const m2m::PlanResult r = m2m::solve_pbs({&corridor,
                                            &cd,
                                            {corridor.at(0, 0), corridor.at(0, 5)},
                                            {corridor.at(0, 5), corridor.at(0, 0)}},
                                           nodes(1000), options);
  CHECK_FALSE(r.success);
  CHECK(r.nodes == 101);
}

TEST_CASE("PBS restarts a stalled tree from a shuffled root, reproducibly", "[pbs]") {
  // The random tiny instances of the randomized test, searched with one tree
  // (restart_backtracks 0) and with a restart after every backtrack, the cap doubling (1). Where
  // the two differ the mechanism fired; its plans must be valid, its runs reproducible, and it
  // must stay within the node budget.
  const m2m::PbsLowLevel low = generate_low_level();
  int fired = 0, solved_one_tree = 0, solved_restarts = 0;
  for (int seed = 1; seed <= 300; ++seed) {
    m2m::Rng rng(static_cast<std::uint64_t>(seed));
    const RandomInstance ins = random_instance(rng);
    const m2m::DistanceTable dist(ins.grid);
    const m2m::PlanningProblem problem{&ins.grid, &dist, ins.starts, ins.goals};
    m2m::PbsOptions options{0, low};
    options.restart_backtracks = 0;
    const m2m::PlanResult one_tree = m2m::solve_pbs(problem, nodes(2000), options);
    options.restart_backtracks = 1;
    const m2m::PlanResult a = m2m::solve_pbs(problem, nodes(2000), options);
    const m2m::PlanResult b = m2m::solve_pbs(problem, nodes(2000), options);
    INFO("seed " << seed);
    CHECK(a.nodes <= 2000);
    CHECK(a.success == b.success);
    CHECK(a.nodes == b.nodes);
    CHECK(a.paths == b.paths);
    if (a.success) CHECK(m2m::validate_plan(ins.grid, ins.starts, ins.goals, a.paths, 0) == "");
    solved_one_tree += one_tree.success;
    solved_restarts += a.success;
    // Without a backtrack both runs search the same one tree.
    if (a.nodes != one_tree.nodes || a.paths != one_tree.paths) ++fired;
  }
  INFO("fired " << fired << ", solved " << solved_one_tree << " -> " << solved_restarts);
  CHECK(fired >= 10);
  CHECK(solved_restarts > solved_one_tree);
}
