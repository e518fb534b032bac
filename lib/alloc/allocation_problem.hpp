#pragma once
// What an allocator sees and returns (DESIGN.md §2, §3). The view is read-only and built by the
// simulation each allocation round; allocators never mutate the simulation.
//
// Before a round every robot's sequence is cut back to its committed task (the one it is on its
// way to serve); every other task is free. Cells reserved by committed tasks are already removed
// from the cell sets, so every cell in a set is valid and unreserved.
#include <cstdint>
#include <vector>

#include "grid/distance_table.hpp"
#include "grid/grid.hpp"
#include "warehouse/inventory.hpp"
#include "warehouse/sku_index.hpp"
#include "warehouse/task.hpp"

namespace m2m {

struct RobotView {
  Cell cell = kNoCell;           // where the robot is now
  int committed_task = kNoTask;  // its committed task, or kNoTask
  Cell sequence_end = kNoCell;   // destination of the committed task, else `cell`
  int ready_in = 0;              // estimated ticks until it reaches `sequence_end`
};

struct FreeTaskView {
  int id = kNoTask;
  TaskType type = TaskType::Outbound;
  int sku = kNoSku;
  std::int64_t release_tick = 0;
  int start_set = 0;        // index into AllocationProblem::cell_sets: S_n
  int destination_set = 0;  // index into AllocationProblem::cell_sets: D_n
};

struct AllocationProblem {
  const Grid* grid = nullptr;
  const DistanceTable* dist = nullptr;
  const Inventory* inventory = nullptr;
  const SkuIndex* skus = nullptr;  // stored items per SKU (M2M-wSKU)
  std::int64_t now = 0;
  int beta = 3;  // maximum sequence length, the committed task included
  std::vector<RobotView> robots;
  std::vector<FreeTaskView> tasks;
  // Live cell sets in increasing cell order. Tasks with equal sets share one entry (all inbound
  // tasks share D = empty storage; outbound tasks of one SKU share S).
  std::vector<std::vector<Cell>> cell_sets;
};

struct Assignment {
  int task = kNoTask;  // FreeTaskView::id
  Cell start = kNoCell;
  Cell destination = kNoCell;
  friend bool operator==(const Assignment&, const Assignment&) = default;
};

struct Allocation {
  // Per robot (same order as AllocationProblem::robots): the tasks to serve after its committed
  // one, in order. A robot without a committed task commits to the first of them.
  std::vector<std::vector<Assignment>> sequences;
  std::int64_t iterations = 0;  // improvement iterations done (LNS)
  double seconds = 0.0;
};

// Checks an allocation against its problem: known tasks, each at most once; cells from the task's
// own sets; no cell used twice; at most beta tasks per robot counting the committed one.
// Returns "" when valid, else a description of the first violation.
std::string check_allocation(const AllocationProblem& problem, const Allocation& allocation);

}  // namespace m2m
