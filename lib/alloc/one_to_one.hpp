#pragma once
// The many-to-one -> one-to-one conversion that the LNS-PBS baseline and CENTRAL need (DESIGN.md
// §2; paper §V, "Experimental Conditions"): those methods were built for tasks with one pickup
// and one delivery cell, so each free task is first fixed to a single (s, d) pair.
//
// Each free task in increasing id order takes the pair of currently valid cells with the
// smallest d(s, d) (ties: lowest s, then lowest d), ignoring where the robots are; its two cells
// are then unavailable to the tasks that follow. A task with no valid pair left is dropped for
// this round (it waits for the next tick).
//
// Two other rules exist only as ablations for the gap to the paper's LNS-PBS numbers (issue #5;
// the paper, §V, says only that each task is converted to its min-distance pair):
//  - Shared: each task takes its min-distance pair among the valid cells without regard to the
//    other tasks; where an earlier task (id order) already holds one of its cells, it waits.
//  - Once: a task keeps the pair of its first conversion for as long as it is free (a stateful
//    rule, so `kept` carries the pairs between calls); tasks without a kept pair convert as
//    Exclusive, around the kept cells.
#include <cstdint>
#include <map>
#include <utility>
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

enum class ConversionRule { Exclusive, Shared, Once };

// Task id -> its kept (s, d), for ConversionRule::Once.
using KeptPairs = std::map<int, std::pair<Cell, Cell>>;

// Fixes every free task of `problem` to one (s, d) pair, as above. `kept` is read and updated
// by ConversionRule::Once only (pairs of tasks no longer free are dropped).
OneToOneProblem convert_one_to_one(const AllocationProblem& problem,
                                   ConversionRule rule = ConversionRule::Exclusive,
                                   KeptPairs* kept = nullptr);

// The Allocation that serves `sequences` (per robot, in order).
Allocation to_allocation(const OneToOneProblem& problem, const Sequences& sequences);

}  // namespace m2m
