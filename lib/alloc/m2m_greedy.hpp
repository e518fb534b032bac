#pragma once
// A_initial and the M2M repair operator (paper §IV-A, §IV-B "M2M Repair"; DESIGN.md §2): starting
// from a partial plan, repeatedly commit the globally cheapest valid (robot m, task n, start p,
// destination q) with cost C_AS[m, p] + C_SD[p, q] (m2m_cost.hpp), mask n, p and q, move m's
// sequence end to q, and stop when no valid quadruple is left. A robot is full at beta tasks,
// its committed task included. p and q must be distinct and unused by the plan.
//
// Tie-breaking (deterministic, shared with the literal reference in tests/m2m_reference.hpp):
// lowest cost, then lowest robot index, then lowest task index (position in problem.tasks),
// then lowest start cell, then lowest destination cell.
//
// The 4-D tensor is never built. What is kept (and only what a commit changes is updated):
//  - per slot (destination class, start p) its destinations by (service cost, q), computed once
//    per allocation call: for plain M2M with w_b > 0 by a counting sort on the distance d(p, q)
//    (cost = w_b * d, strictly increasing in d), otherwise sorted lazily as far as read. A greedy
//    run keeps a head per slot at the cheapest unused one. The service cost C_SD[p, q] + terms
//    does not depend on the robot, so a slot is shared by all robots and all tasks of the class
//    (class = destination set, plus type and SKU for wSKU), and by every repair of the LNS;
//  - per start cell p its best (service cost, task) over the open tasks that may start there
//    (+inf once p is used): the robot-independent half of every quadruple through p;
//  - start cells without any (task, destination) leave a run's scans: they never get one back.
// The robot half, two ways:
//  - exact mode (plain M2M, w_b a binary fraction of <= 36 bits, e.g. the paper's 1.0: every cost
//    is w_b times an integer distance sum, exact in double, compared as integers): per start p
//    its owner, the robot not yet full with the least (d(end, p), m), from a per-start list of
//    the 16 robots nearest from their sequence ends (built per start on first use) or a moved
//    robot's row of distances. The greedy's choice is the least (d_owner + service distance,
//    owner, task, p) over the start cells, one pass; a commit changes one robot only, so the
//    starts it owned look for a new owner and the others compare it once;
//  - otherwise: C_AS per robot (16-bit distances from the sequence ends, computed once per
//    allocation call, or a column of its own after it moved), a robot's best is one pass over
//    the start cells, min over p of C_AS[p, m] + best[p] (lexicographic on (cost, task, p)), and
//    a global heap of robots keyed by their best; a key whose task, p or q got used is a lower
//    bound (values only grow as cells are masked), so it is recomputed when it reaches the top
//    (lazy invalidation) and the first valid top is the exact global minimum.
// Both give the literal greedy's commits in its order (tests/m2m_reference.hpp is the oracle).
#include <memory>
#include <vector>

#include "alloc/allocation_problem.hpp"
#include "alloc/m2m_cost.hpp"

namespace m2m {

// The robot-independent part of the greedy, built once per allocation call and reused by every
// repair of the LNS: destination classes, their SKU terms, and the start slots of every task.
// One thread at a time: its caches (orders, distances) fill in as runs read them.
class GreedyContext {
 public:
  explicit GreedyContext(const CostModel& model);
  ~GreedyContext();
  GreedyContext(const GreedyContext&) = delete;
  GreedyContext& operator=(const GreedyContext&) = delete;

  const CostModel& model() const { return *model_; }

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  const CostModel* model_;
  std::unique_ptr<Impl> impl_;
};

// Extends `plan` greedily until no valid quadruple is left (A_initial from an empty plan).
void greedy_fill(const GreedyContext& context, Plan& plan);

// A_initial: the greedy from empty sequences.
Plan initial_plan(const GreedyContext& context);

// Convenience: A_initial of a problem as an Allocation.
Allocation initial_allocation(const AllocationProblem& problem, const CostWeights& weights);

}  // namespace m2m
