#pragma once
// The many-to-one -> one-to-one conversion that the LNS-PBS baseline and CENTRAL need (DESIGN.md
// §2; paper §V, "Experimental Conditions"): those methods were built for tasks with one pickup
// and one delivery cell, so each free task is first fixed to a single (s, d) pair.
//
// Each free task in increasing id order takes the pair of currently valid cells with the
// smallest d(s, d) (ties: lowest s, then lowest d), ignoring where the robots are; its two cells
// are then unavailable to the tasks that follow. A task with no valid pair left is dropped for
// this round (it waits for the next tick).
#include <cstdint>
#include <vector>

#include "alloc/allocation_problem.hpp"

namespace m2m {

struct OneToOneTask {
  int id = kNoTask;  // FreeTaskView::id
  Cell start = kNoCell;
  Cell destination = kNoCell;
  std::int64_t release_tick = 0;
};

struct OneToOneRobot {
  Cell cell = kNoCell;          // where its free sequence begins: RobotView::sequence_end
  std::int64_t ready_tick = 0;  // when it gets there: now + RobotView::ready_in
  int capacity = 0;             // free tasks it may take: beta minus its committed task
};

// One-to-one tasks and the robots' states; sequences index into `tasks`.
struct OneToOneProblem {
  const DistanceTable* dist = nullptr;
  std::vector<OneToOneRobot> robots;
  std::vector<OneToOneTask> tasks;
};

using Sequences = std::vector<std::vector<int>>;  // per robot, indices into OneToOneProblem::tasks

// Fixes every free task of `problem` to one (s, d) pair, as above.
OneToOneProblem convert_one_to_one(const AllocationProblem& problem);

// The Allocation that serves `sequences` (per robot, in order).
Allocation to_allocation(const OneToOneProblem& problem, const Sequences& sequences);

}  // namespace m2m
