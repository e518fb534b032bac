#pragma once
// The endless task stream and the initial inventory (DESIGN.md §1).
// Each tick, while fewer than `max_active` tasks are open, up to `release_per_tick` tasks are
// released. The type follows feedback control toward the initial fill: with pct0 and pct the
// initial and current storage fill in percent,
//   p_in = clip(0.5 + k * (pct0 - pct), 0.15, 0.85),  k = 1.0 if pct0 <= 50 else 0.05,
// and each new task is inbound with probability p_in. The SKU is uniform over the SKUs that can
// serve the type: any SKU for inbound (which also needs an empty, unreserved station to put the
// item on and an empty storage cell to exist), an SKU with more stored items than open outbound
// tasks for outbound. If the drawn type cannot be served the other type is tried; if neither
// can, release stops for this tick.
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

class TaskStream {
 public:
  // `initial_fill_pct` is pct0 of the feedback rule.
  TaskStream(const TaskStreamParams& params, double initial_fill_pct);

  // Releases this tick's tasks. `open_outbound` counts the open outbound tasks per SKU and
  // `open_total` all open tasks; both are updated for the tasks released. Inbound items are put
  // on their station and the station is reserved for the task.
  std::vector<Task> release(std::int64_t tick, Inventory& inventory, int& open_total,
                            std::vector<int>& open_outbound, Rng& rng);

  double inbound_probability(double fill_pct) const;
  const TaskStreamParams& params() const { return params_; }

 private:
  TaskStreamParams params_;
  double pct0_;
  int next_id_ = 0;
};

}  // namespace m2m
