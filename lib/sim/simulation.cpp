#include "sim/simulation.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>

#include "alloc/allocation_problem.hpp"
#include "mapf/prioritized_planning.hpp"
#include "sim/allocation_instance.hpp"
#include "sim/deadlock_breaking.hpp"
#include "sim/goals.hpp"
#include "sim/robot_starts.hpp"
#include "sim/tick_validation.hpp"

namespace m2m {

namespace {

// Independent random streams of one run, derived from its seed.
enum Stream : std::uint64_t {
  kInventoryStream = 0,
  kTaskStream = 1,
  kAllocStream = 2,
  kHomeStream = 3
};

Inventory initial_inventory(const Grid& grid, const SimParams& params) {
  Inventory inventory(grid, params.tasks.skus);
  Rng rng(derive_seed(params.seed, kInventoryStream));
  fill_initial_inventory(inventory, params.density, rng);
  return inventory;
}

}  // namespace

Simulation::Simulation(const Warehouse& warehouse, Allocator& allocator, Planner& planner,
                       const SimParams& params)
    : warehouse_(warehouse),
      allocator_(allocator),
      planner_(planner),
      params_(params),
      inventory_(initial_inventory(warehouse.grid, params)),
      stream_(params.tasks, inventory_.fill_pct()),
      open_(params.tasks.skus),
      task_rng_(derive_seed(params.seed, kTaskStream)),
      alloc_rng_(derive_seed(params.seed, kAllocStream)),
      beta_(allocator.beta()) {
  const Grid& grid = warehouse.grid;
  std::vector<Cell> starts;
  try {
    Rng rng(derive_seed(params.seed, kHomeStream));
    starts = draw_robot_starts(grid, params.agents, rng);
  } catch (const std::invalid_argument& e) {
    throw SimulationError(e.what());
  }
  if (allocator.needs_sku_index()) {
    skus_.emplace(grid, params.tasks.skus);
    skus_->rebuild(inventory_);
  }
  for (const Cell c : starts) {
    RobotState r;
    r.cell = r.home = c;
    robots_.push_back(r);
  }
  paths_.assign(robots_.size(), Path{});
  for (std::size_t i = 0; i < robots_.size(); ++i) paths_[i] = {robots_[i].cell};
  planned_goals_.assign(robots_.size(), kNoCell);
  metrics_.window_ticks = params.window_ticks;
}

RunMetrics Simulation::run(const std::function<void(std::int64_t)>& progress) {
  const Stopwatch clock;
  while (tick_ < params_.ticks) {
    step();
    if (progress && tick_ % 100 == 0) progress(tick_);
  }
  metrics_.ticks = tick_;
  metrics_.wall_time_s = clock.seconds();
  return metrics_;
}

void Simulation::step() {
  PhaseTimes& ph = metrics_.phase_time_s;
  Stopwatch clock;
  const auto lap = [&clock](double& total) {
    total += clock.seconds();
    clock = Stopwatch();
  };
  release();
  lap(ph.release);
  allocate();
  lap(ph.allocate);
  plan();
  lap(ph.plan);
  const double validated = ph.validate;
  move();
  lap(ph.move);
  ph.move -= ph.validate - validated;  // move() times its validation separately
  serve();
  lap(ph.serve);
  ++tick_;
  metrics_.ticks = tick_;
  if (observer_) observer_->after_tick(*this);
}

void Simulation::release() {
  for (const Task& t : stream_.release(tick_, inventory_, open_, task_rng_)) {
    tasks_.emplace(t.id, TaskRecord{t});
    ++metrics_.tasks_released;
  }
}

Cell Simulation::task_goal(const RobotState& robot) const {
  if (robot.sequence.empty()) return kNoCell;
  const TaskRecord& t = tasks_.at(robot.sequence.front());
  return t.picked ? t.destination : t.start;
}

int Simulation::ready_in(const RobotState& robot) const {
  if (robot.sequence.empty()) return 0;
  const TaskRecord& t = tasks_.at(robot.sequence.front());
  const DistanceTable& d = warehouse_.dist;
  if (t.picked) return d(robot.cell, t.destination) + params_.place_ticks;
  return d(robot.cell, t.start) + d(t.start, t.destination) + params_.pick_ticks +
         params_.place_ticks;
}

void Simulation::allocate() {
  bool any_unallocated = false;
  for (const auto& [id, t] : tasks_) any_unallocated |= t.robot < 0;
  if (!any_unallocated) return;

  // Cut every sequence back to its committed task; all other tasks are free (DESIGN.md §2).
  for (RobotState& r : robots_) {
    for (std::size_t k = 1; k < r.sequence.size(); ++k) {
      TaskRecord& t = tasks_.at(r.sequence[k]);
      if (t.task.type != TaskType::Inbound) inventory_.unreserve(t.start, t.task.id);
      inventory_.unreserve(t.destination, t.task.id);
      t.start = t.destination = kNoCell;
      t.robot = -1;
    }
    if (r.sequence.size() > 1) r.sequence.erase(r.sequence.begin() + 1, r.sequence.end());
  }
  std::vector<const Task*> free_tasks;
  for (const auto& [id, t] : tasks_)
    if (t.robot < 0) free_tasks.push_back(&t.task);
  std::vector<RobotView> views;
  for (const RobotState& r : robots_) {
    RobotView v{r.cell, kNoTask, r.cell, 0};
    if (!r.sequence.empty()) {
      v.committed_task = r.sequence.front();
      v.sequence_end = tasks_.at(v.committed_task).destination;
      v.ready_in = ready_in(r);
    }
    views.push_back(v);
  }
  const AllocationProblem problem =
      build_allocation_problem(warehouse_.grid, warehouse_.dist, inventory_,
                               skus_ ? &*skus_ : nullptr, views, free_tasks, tick_, beta_);
  const Stopwatch clock;
  const Allocation allocation = allocator_.allocate(problem, allocator_.budget(), alloc_rng_);
  metrics_.alloc_time_s.add(clock.seconds());
  metrics_.lns_iterations.add(static_cast<double>(allocation.iterations));
  const std::string error = check_allocation(problem, allocation);
  if (!error.empty())
    throw SimulationError("tick " + std::to_string(tick_) + ": allocator '" +
                          params_.allocator_name + "' returned an invalid allocation: " + error);

  std::vector<bool> free;
  for (const RobotState& r : robots_) free.push_back(r.sequence.empty());
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    for (const Assignment& a : allocation.sequences[i]) {
      TaskRecord& t = tasks_.at(a.task);
      t.start = a.start;
      t.destination = a.destination;
      t.robot = static_cast<int>(i);
      if (t.last_robot >= 0 && t.last_robot != t.robot) ++metrics_.reassignments;
      t.last_robot = t.robot;
      inventory_.reserve(a.start, a.task);
      inventory_.reserve(a.destination, a.task);
      robots_[i].sequence.push_back(a.task);
      robots_[i].sent_home = false;
    }
    if (free[i] && !robots_[i].sequence.empty()) count_commitment(i, free);
  }
}

void Simulation::count_commitment(std::size_t i, const std::vector<bool>& free) {
  const Cell start = tasks_.at(robots_[i].sequence.front()).start;
  const int own = warehouse_.dist(robots_[i].cell, start);
  bool nearest = true;
  for (std::size_t j = 0; j < robots_.size() && nearest; ++j)
    nearest = j == i || !free[j] || warehouse_.dist(robots_[j].cell, start) >= own;
  ++metrics_.tasks_committed;
  if (!nearest) ++metrics_.committed_not_nearest;
}

std::vector<Cell> Simulation::current_goals() const {
  std::vector<GoalRequest> requests;
  for (const RobotState& r : robots_)
    requests.push_back({r.cell, r.home, task_goal(r), r.sent_home});
  return assign_goals(warehouse_.grid, requests);
}

void Simulation::plan() {
  std::vector<Cell> goals = current_goals();
  bool due = goals != planned_goals_;
  for (std::size_t i = 0; i < robots_.size() && !due; ++i) {
    const std::int64_t k = tick_ - plan_tick_;
    due = k >= static_cast<std::int64_t>(paths_[i].size()) - 1 && robots_[i].cell != goals[i];
  }
  const int period = planner_.replan_period();
  if (period > 0 && tick_ - plan_tick_ >= period) due = true;
  if (tick_ >= valid_until_) due = true;
  if (!due) return;

  PlanningProblem problem;
  problem.grid = &warehouse_.grid;
  problem.dist = &warehouse_.dist;
  for (const RobotState& r : robots_) problem.starts.push_back(r.cell);
  problem.goals = goals;
  const Stopwatch clock;
  PlanResult result = planner_.plan(problem, planner_.budget());
  ++metrics_.planner_calls;
  if (!result.success) {
    // Retry once with idle robots sent home (DESIGN.md §2).
    bool any_idle = false;
    for (RobotState& r : robots_)
      if (r.sequence.empty() && r.cell != r.home && !r.sent_home) r.sent_home = any_idle = true;
    if (any_idle) {
      problem.goals = goals = current_goals();
      result = planner_.plan(problem, planner_.budget());
    }
  }
  if (!result.success && params_.deadlock_breaking && break_deadlock()) {
    problem.goals = goals = current_goals();
    result = planner_.plan(problem, planner_.budget());
  }
  if (!result.success) result = planner_.recover(problem, planner_.budget());
  if (!result.success) ++metrics_.planner_failures;
  if (result.success && result.valid_for < std::numeric_limits<int>::max())
    ++metrics_.windowed_plans;
  if (!result.success && params_.deadlock_breaking) {
    // Robots nearest their goals first: they are the likeliest to get them.
    std::vector<int> order(robots_.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
      return warehouse_.dist(problem.starts[ua], goals[ua]) <
             warehouse_.dist(problem.starts[ub], goals[ub]);
    });
    PrioritizedPlan fallback = plan_prioritized_fallback(problem, order, planner_.budget());
    if (fallback.result.success) {
      ++metrics_.fallback_plans;
      result = std::move(fallback.result);
    }
  }
  metrics_.plan_time_s.add(clock.seconds());
  if (!result.success) return;  // keep the previous joint plan; robots at its end wait
  paths_ = std::move(result.paths);
  planned_goals_ = goals;
  plan_tick_ = tick_;
  valid_until_ = result.valid_for >= std::numeric_limits<int>::max() / 2
                     ? std::numeric_limits<std::int64_t>::max()
                     : tick_ + result.valid_for;
}

bool Simulation::break_deadlock() {
  bool changed = false;
  // Unpicked committed tasks change hands between the robots holding them.
  std::vector<std::size_t> holders;
  std::vector<Cell> cells, starts;
  std::vector<int> held;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    const RobotState& r = robots_[i];
    if (r.sequence.empty() || r.busy_until >= 0 || tasks_.at(r.sequence.front()).picked) continue;
    holders.push_back(i);
    cells.push_back(r.cell);
    held.push_back(r.sequence.front());
    starts.push_back(tasks_.at(r.sequence.front()).start);
  }
  const std::vector<int> take = exchange_committed_tasks(warehouse_.dist, cells, starts);
  for (std::size_t k = 0; k < holders.size(); ++k) {
    const int task = held[static_cast<std::size_t>(take[k])];
    RobotState& r = robots_[holders[k]];
    changed |= r.sequence.front() != task;
    r.sequence.front() = task;
    tasks_.at(task).robot = static_cast<int>(holders[k]);
    if (tasks_.at(task).last_robot != tasks_.at(task).robot) ++metrics_.reassignments;
    tasks_.at(task).last_robot = tasks_.at(task).robot;
  }
  // Carrying robots of one task type exchange destinations or take empty cells.
  std::vector<CarryingRobot> carrying;
  std::vector<TaskRecord*> records;
  for (const RobotState& r : robots_) {
    if (r.sequence.empty() || r.busy_until >= 0) continue;
    TaskRecord& t = tasks_.at(r.sequence.front());
    if (!t.picked) continue;
    carrying.push_back({r.cell, t.task.type, t.destination});
    records.push_back(&t);
  }
  const std::vector<Cell> chosen = exchange_destinations(warehouse_.dist, inventory_, carrying);
  for (TaskRecord* t : records) inventory_.unreserve(t->destination, t->task.id);
  for (std::size_t i = 0; i < records.size(); ++i) {
    changed |= chosen[i] != records[i]->destination;
    records[i]->destination = chosen[i];
    inventory_.reserve(chosen[i], records[i]->task.id);
  }
  if (changed) ++metrics_.deadlock_exchanges;
  return changed;
}

void Simulation::move() {
  std::vector<Cell> before, after;
  const bool safe = tick_ + 1 <= valid_until_;
  for (std::size_t i = 0; i < robots_.size(); ++i) {
    before.push_back(robots_[i].cell);
    const Path& p = paths_[i];
    const auto k = static_cast<std::size_t>(
        std::min<std::int64_t>(tick_ + 1 - plan_tick_, static_cast<std::int64_t>(p.size()) - 1));
    // Past a windowed plan's guarantee every robot waits, which is always collision-free.
    after.push_back(safe && !p.empty() ? p[k] : robots_[i].cell);
  }
  const Stopwatch validation;
  const std::string error = validate_tick(warehouse_.grid, before, after);
  metrics_.phase_time_s.validate += validation.seconds();
  if (!error.empty())
    throw SimulationError("tick " + std::to_string(tick_) + ": illegal joint move: " + error);
  for (std::size_t i = 0; i < robots_.size(); ++i)
    metrics_.record_robot_tick(!robots_[i].sequence.empty(), robots_[i].carrying,
                               before[i] != after[i]);
  for (std::size_t i = 0; i < robots_.size(); ++i) robots_[i].cell = after[i];
}

void Simulation::pick(RobotState& robot, TaskRecord& t) {
  const int sku = inventory_.take(t.start);
  if (sku != t.task.sku)
    throw SimulationError("task " + std::to_string(t.task.id) + " picked SKU " +
                          std::to_string(sku) + ", expected " + std::to_string(t.task.sku));
  inventory_.unreserve(t.start, t.task.id);
  if (t.task.type == TaskType::Outbound) {
    if (skus_) skus_->remove(t.start, sku);
    --open_.outbound_waiting[static_cast<std::size_t>(sku)];
  }
  t.picked = true;
  t.picked_tick = tick_ + 1;  // the tick at which the robot stands on the start, as in drop()
  metrics_.release_to_pickup_ticks.add(static_cast<double>(t.picked_tick - t.task.release_tick));
  robot.carrying = true;
}

void Simulation::drop(RobotState& robot, TaskRecord& t) {
  const std::int64_t now = tick_ + 1;  // the tick at which the robot stands on the destination
  if (t.task.type == TaskType::Inbound) {
    inventory_.place(t.destination, t.task.sku);
    if (skus_) skus_->add(t.destination, t.task.sku);
    --open_.inbound_waiting;
  }
  // An outbound item leaves the warehouse at the station; the station stays empty.
  inventory_.unreserve(t.destination, t.task.id);
  --open_.total;
  metrics_.record_completion(now, now - t.task.release_tick);
  metrics_.pickup_to_drop_ticks.add(static_cast<double>(now - t.picked_tick));
  robot.carrying = false;
  robot.sequence.erase(robot.sequence.begin());
  tasks_.erase(t.task.id);
  if (!robot.sequence.empty()) {
    std::vector<bool> free;
    for (const RobotState& r : robots_) free.push_back(r.sequence.empty());
    count_commitment(static_cast<std::size_t>(&robot - robots_.data()), free);
  }
}

void Simulation::serve() {
  const std::int64_t now = tick_ + 1;
  for (RobotState& r : robots_) {
    if (r.sequence.empty()) continue;
    TaskRecord& t = tasks_.at(r.sequence.front());
    const Cell target = t.picked ? t.destination : t.start;
    if (r.cell != target) continue;
    // Arrival starts the pick or place; it completes after its duration (0: in the same tick).
    if (r.busy_until < 0)
      r.busy_until = now + (t.picked ? params_.place_ticks : params_.pick_ticks);
    if (now < r.busy_until) continue;
    r.busy_until = -1;
    if (!t.picked) {
      pick(r, t);
    } else {
      drop(r, t);
    }
  }
}

}  // namespace m2m
