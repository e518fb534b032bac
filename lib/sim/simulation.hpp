#pragma once
// The lifelong pickup-and-delivery simulation (DESIGN.md §1, §2): robots serve the task stream,
// paths come from a Planner, tasks from an Allocator, and every executed tick is validated.
//
// Each tick, in this order: release tasks; allocate if some task is unallocated (timed); plan when
// some robot's goal changed, its path is exhausted short of its goal, or a windowed plan is due
// (timed); move every robot one step; validate the tick (a violation throws SimulationError);
// then picks, drops and completions, with inventory and SKU-index updates.
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "alloc/allocator.hpp"
#include "mapf/planner.hpp"
#include "sim/metrics.hpp"
#include "sim/tick_observer.hpp"
#include "sim/warehouse.hpp"
#include "warehouse/inventory.hpp"
#include "warehouse/sku_index.hpp"
#include "warehouse/task.hpp"
#include "warehouse/task_stream.hpp"

namespace m2m {

struct SimParams {
  std::int64_t ticks = 28800;
  int agents = 40;
  double density = 0.3;  // initial storage fill rho0
  TaskStreamParams tasks;
  int pick_ticks = 0;   // ticks spent picking, on top of the arrival tick
  int place_ticks = 0;  // ticks spent placing
  int window_ticks = 600;
  std::uint64_t seed = 1;
  // After the DESIGN.md retry, exchange tasks/destinations and fall back to a prioritized plan
  // when PBS fails (sim/deadlock_breaking.hpp, mapf/prioritized_planning.hpp). false: DESIGN.md
  // §2 alone (keep the previous plan), as an ablation.
  bool deadlock_breaking = true;
  std::string allocator_name = "allocator";  // named in the error when an allocation is invalid
};

// A broken invariant of the run (invalid allocation, collision, illegal move): the run stops.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RobotState {
  Cell cell = kNoCell;
  Cell home = kNoCell;
  std::vector<int> sequence;  // task ids; the first is committed
  bool carrying = false;
  bool sent_home = false;        // idle robot sent home after a planner failure
  std::int64_t busy_until = -1;  // a pick or place in progress ends at this tick
};

struct TaskRecord {
  Task task;
  Cell start = kNoCell;  // chosen cells (reserved) while allocated
  Cell destination = kNoCell;
  int robot = -1;
  bool picked = false;
  std::int64_t picked_tick = -1;  // metrics: pickup to drop
  int last_robot = -1;            // metrics: the robot of its last allocation (reassignments)
};

class Simulation {
 public:
  Simulation(const Warehouse& warehouse, Allocator& allocator, Planner& planner,
             const SimParams& params);

  // Runs to params.ticks; `progress(tick)` is called every 100 ticks when given.
  RunMetrics run(const std::function<void(std::int64_t)>& progress = {});
  void step();

  std::int64_t tick() const { return tick_; }
  const Inventory& inventory() const { return inventory_; }
  const std::vector<RobotState>& robots() const { return robots_; }
  const std::map<int, TaskRecord>& open_tasks() const { return tasks_; }
  const RunMetrics& metrics() const { return metrics_; }
  // Called after every step (sim/tick_observer.hpp); nullptr (the default) for none. Not owned.
  void set_observer(TickObserver* observer) { observer_ = observer; }

 private:
  void release();
  void allocate();
  void plan();
  // Exchanges committed tasks and destinations between robots (sim/deadlock_breaking.hpp);
  // true when something changed.
  bool break_deadlock();
  void move();
  void serve();
  Cell task_goal(const RobotState& robot) const;
  int ready_in(const RobotState& robot) const;
  std::vector<Cell> current_goals() const;
  void pick(RobotState& robot, TaskRecord& task);
  void drop(RobotState& robot, TaskRecord& task);
  // Metrics: robot i's first task was just committed; free[j]: robot j has no committed task.
  void count_commitment(std::size_t i, const std::vector<bool>& free);

  const Warehouse& warehouse_;
  Allocator& allocator_;
  Planner& planner_;
  SimParams params_;
  Inventory inventory_;
  std::optional<SkuIndex> skus_;
  TaskStream stream_;
  OpenTasks open_;
  Rng task_rng_, alloc_rng_;
  std::vector<RobotState> robots_;
  std::map<int, TaskRecord> tasks_;  // open tasks by id (ordered: allocation sees id order)
  std::int64_t tick_ = 0;
  int beta_ = 3;

  // The joint plan being executed: paths_[i][k] is robot i's cell at tick plan_tick_ + k.
  std::vector<Path> paths_;
  std::vector<Cell> planned_goals_;
  std::int64_t plan_tick_ = 0;
  // Last tick the joint plan is guaranteed collision-free (the initial plan: everyone waits).
  std::int64_t valid_until_ = std::numeric_limits<std::int64_t>::max();

  RunMetrics metrics_;
  TickObserver* observer_ = nullptr;
};

}  // namespace m2m
