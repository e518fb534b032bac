// The metrics that explain a throughput (issue 14), on tiny hand-made runs whose every tick can be
// written down, and their bookkeeping on real runs.
#include <catch2/catch.hpp>

#include "alloc/allocator.hpp"
#include "builtin_registries.hpp"
#include "grid/layouts.hpp"
#include "grid_fixture.hpp"
#include "sim/simulation.hpp"

using namespace m2m;

namespace {

// Gives the first free task to the free robot FARTHEST from its first start cell (cells: the
// first of each set), so that the commitment is not to the nearest free robot.
class FarthestAllocator : public Allocator {
 public:
  Allocation allocate(const AllocationProblem& problem, const Budget&, Rng&) override {
    Allocation a;
    a.sequences.resize(problem.robots.size());
    if (problem.tasks.empty()) return a;
    const FreeTaskView& t = problem.tasks.front();
    const Cell s = problem.cell_sets[static_cast<std::size_t>(t.start_set)].front();
    const Cell d = problem.cell_sets[static_cast<std::size_t>(t.destination_set)].front();
    int best = -1;
    for (std::size_t i = 0; i < problem.robots.size(); ++i) {
      if (problem.robots[i].committed_task != kNoTask) continue;
      if (best < 0 || (*problem.dist)(problem.robots[i].cell, s) >
                          (*problem.dist)(problem.robots[static_cast<std::size_t>(best)].cell, s))
        best = static_cast<int>(i);
    }
    if (best >= 0) a.sequences[static_cast<std::size_t>(best)].push_back({t.id, s, d});
    return a;
  }
  nlohmann::json params() const override { return {}; }
};

RunMetrics run_tiny(const std::vector<std::string>& rows, Allocator& allocator, int agents,
                    std::int64_t ticks) {
  static const BuiltinRegistries reg;
  const Warehouse w(test::grid_from_rows(rows));
  auto planner = reg.planners.make("pbs", YAML::Node(), "test", "planner");
  SimParams p;
  p.ticks = ticks;
  p.agents = agents;
  p.density = 1.0;      // the one storage cell holds an item: the first task is outbound
  p.tasks = {1, 1, 1};  // one task at a time, one SKU
  Simulation sim(w, allocator, *planner, p);
  return sim.run();
}

}  // namespace

TEST_CASE("One robot in a corridor: every robot-tick and every delay by hand", "[metrics]") {
  // s . . r e: station 0, home 3, storage 4. The tasks alternate: outbound 4 -> 0 (released at
  // tick 0, 5, ...), inbound 0 -> 4 (tick 5 ...). Tick 0: the robot steps 3 -> 4 empty and picks
  // (release to pickup 1); ticks 1-4 carry it to 0 (pickup to drop 4), dropped at 5. Tick 5: the
  // inbound item appears on the station under the robot, which waits one tick and picks at 6;
  // ticks 6-9 carry it to 4. Tick 10: outbound again, the robot is on the item: wait, pick at 11,
  // ticks 11-14 carry it; the third drop is at 15.
  static const BuiltinRegistries reg;
  auto nearest = reg.allocators.make("nearest", YAML::Node(), "test", "methods.nearest");
  const RunMetrics m = run_tiny({"s..re"}, *nearest, 1, 15);
  CHECK(m.tasks_completed == 3);
  CHECK(m.robot_ticks_moving_empty == 1);
  CHECK(m.robot_ticks_moving_loaded == 12);
  CHECK(m.robot_ticks_waiting_busy == 2);
  CHECK(m.robot_ticks_idle == 0);
  CHECK(m.robot_ticks() == 15);
  CHECK(m.share(m.robot_ticks_moving_loaded) == Approx(0.8));
  CHECK(m.release_to_pickup_ticks.count() == 3);
  CHECK(m.release_to_pickup_ticks.mean() == Approx(1.0));
  CHECK(m.pickup_to_drop_ticks.mean() == Approx(4.0));
  CHECK(m.service_time_ticks.mean() == Approx(5.0));  // the two add up for completed tasks
  CHECK(m.tasks_committed == 3);
  CHECK(m.committed_not_nearest == 0);
  CHECK(m.reassignments == 0);
}

TEST_CASE("A task committed to the farther of two free robots is counted", "[metrics]") {
  // . . . e     storage 3; homes 4 and 7, station 5.
  // r s . r     The outbound task (3 -> 5) goes to the robot at 4 (4 steps away) although the
  //             robot at 7 is 1 step away: not nearest. It walks 4 ticks empty, picks at 4,
  //             carries 3 ticks to the station, drops at 7; the other robot is idle throughout.
  FarthestAllocator farthest;
  const RunMetrics m = run_tiny({"...e", "rs.r"}, farthest, 2, 7);
  CHECK(m.tasks_completed == 1);
  CHECK(m.tasks_committed == 1);
  CHECK(m.committed_not_nearest == 1);
  CHECK(m.robot_ticks_moving_empty == 4);
  CHECK(m.robot_ticks_moving_loaded == 3);
  CHECK(m.robot_ticks_waiting_busy == 0);
  CHECK(m.robot_ticks_idle == 7);
  CHECK(m.release_to_pickup_ticks.mean() == Approx(4.0));
  CHECK(m.pickup_to_drop_ticks.mean() == Approx(3.0));
}

TEST_CASE("Utilization covers every robot-tick; only sequences reassign", "[metrics]") {
  static const BuiltinRegistries reg;
  const Warehouse w(load_map_spec("restricted").grid);
  auto planner = reg.planners.make("pbs", YAML::Node(), "test", "planner");
  for (const std::string method : {"nearest", "m2m"}) {
    INFO(method);
    auto allocator = reg.allocators.make(
        method, method == "m2m" ? YAML::Load("{budget: {iterations: 20}}") : YAML::Node(), "test",
        "methods." + method);
    SimParams p;
    p.ticks = 300;
    p.agents = 20;
    Simulation sim(w, *allocator, *planner, p);
    const RunMetrics m = sim.run();
    CHECK(m.robot_ticks() == 300 * 20);
    CHECK(m.tasks_committed >= m.tasks_completed);
    CHECK(m.committed_not_nearest <= m.tasks_committed);
    CHECK(m.release_to_pickup_ticks.count() >= m.tasks_completed);
    CHECK(m.pickup_to_drop_ticks.count() == m.tasks_completed);
    // nearest gives one task per robot and never queues one: only a deadlock exchange could
    // move a task; m2m re-plans its queued tasks every round, and some change robot.
    if (method == "nearest") CHECK((m.reassignments == 0 || m.deadlock_exchanges > 0));
    if (method == "m2m") CHECK(m.reassignments > 0);
  }
}
