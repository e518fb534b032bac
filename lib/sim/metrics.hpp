#pragma once
// What one run measures (DESIGN.md §4 "runs"): throughput = tasks completed / ticks * 60
// (tasks per simulated minute), a throughput series per window, and per-call timings.
#include <cstdint>
#include <vector>

namespace m2m {

// Running mean / standard deviation / maximum (Welford), for per-call timings.
class RunningStats {
 public:
  void add(double x);
  std::int64_t count() const { return n_; }
  double mean() const { return n_ ? mean_ : 0.0; }
  double std() const;  // population standard deviation
  double max() const { return n_ ? max_ : 0.0; }

 private:
  std::int64_t n_ = 0;
  double mean_ = 0.0, m2_ = 0.0, max_ = 0.0;
};

// Wall time of each phase of a tick, summed over the run (issue 12): releasing tasks, allocating,
// planning, moving (building the joint step), validating it, and serving picks and drops.
struct PhaseTimes {
  double release = 0.0, allocate = 0.0, plan = 0.0, move = 0.0, validate = 0.0, serve = 0.0;
};

struct RunMetrics {
  std::int64_t ticks = 0;
  std::int64_t tasks_released = 0;
  std::int64_t tasks_completed = 0;
  RunningStats alloc_time_s, plan_time_s, lns_iterations, service_time_ticks;
  std::int64_t planner_calls = 0;
  std::int64_t planner_failures = 0;    // planner calls that failed, retries included
  std::int64_t fallback_plans = 0;      // joint plans from mapf/prioritized_fallback.hpp
  std::int64_t deadlock_exchanges = 0;  // sim/deadlock_breaking.hpp
  std::int64_t collisions = 0;          // always 0: a collision stops the run (hard error)
  int window_ticks = 600;
  std::vector<std::int64_t> completed_per_window;
  double wall_time_s = 0.0;
  PhaseTimes phase_time_s;

  void record_completion(std::int64_t tick, std::int64_t service_ticks);
  double throughput_per_min() const;
  std::vector<double> throughput_series_per_min() const;
};

}  // namespace m2m
