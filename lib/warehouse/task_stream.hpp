#pragma once
// The endless task stream and the initial inventory (DESIGN.md §1).
// Each tick, while fewer than `max_active` tasks are open, up to `release_per_tick` tasks are
// released. The type follows feedback control toward the initial fill: with pct0 and pct the
// initial and current storage fill in percent,
//   p_in = clip(0.5 + k * (pct0 - pct), 0.15, 0.85),  k = 1.0 if pct0 <= 50 else 0.05,
// and each new task is inbound with probability p_in. The SKU is uniform over the SKUs that can
// serve the type: any SKU for inbound (which also needs an empty, unreserved station to put the
// item on), an SKU with more stored items than outbound tasks waiting for one for outbound. If the
// drawn type cannot be served the other type is tried; if neither can, release stops for this tick.
//
// An inbound task may be released while every empty storage cell is already spoken for: it waits
// until an outbound pick frees one. Only one guard is added, against a wedge that DESIGN.md's rule
// allows in principle: the inbound tasks beyond the empty storage cells never fill the whole task
// pool, so at least one open task can always be served. (An earlier version released an inbound
// task only while empty cells outnumbered the inbound tasks waiting; at 90% density that cap made
// the pool fill with inbound tasks and held the storage fill near 72-81% instead of 90%: found by
// tests/test_properties.cpp, issue #7.)
#include <cstdint>
#include <vector>

#include "util/rng.hpp"
#include "warehouse/inventory.hpp"
#include "warehouse/task.hpp"

namespace m2m {

struct TaskStreamParams {
  int release_per_tick = 4;
  int max_active = 120;
  int skus = 30;
};

// Fills ceil(density * #storage) storage cells chosen uniformly with uniform SKUs.
void fill_initial_inventory(Inventory& inventory, double density, Rng& rng);

// Open tasks as the release rule needs them. `outbound_waiting[k]` counts outbound tasks of SKU k
// whose item is still in storage (not yet picked); `inbound_waiting` counts inbound tasks not yet
// stored; `total` every task released and not completed.
struct OpenTasks {
  int total = 0;
  int inbound_waiting = 0;
  std::vector<int> outbound_waiting;  // per SKU
  explicit OpenTasks(int skus = 0) : outbound_waiting(static_cast<std::size_t>(skus), 0) {}
};

class TaskStream {
 public:
  // `initial_fill_pct` is pct0 of the feedback rule.
  TaskStream(const TaskStreamParams& params, double initial_fill_pct);

  // Releases this tick's tasks and counts them into `open`. Inbound items are put on their
  // station and the station is reserved for the task.
  std::vector<Task> release(std::int64_t tick, Inventory& inventory, OpenTasks& open, Rng& rng);

  double inbound_probability(double fill_pct) const;
  const TaskStreamParams& params() const { return params_; }

 private:
  TaskStreamParams params_;
  double pct0_;
  int next_id_ = 0;
};

}  // namespace m2m
