#pragma once
// The candidate bound (`candidates: k` of m2m and m2m-wsku). At warehouse scale a task's
// cell sets are large: an outbound task may start at any of the hundreds of slots holding its
// SKU, an inbound one may end at any of thousands of empty storage cells. Every one of those cells
// enters the M2M greedy (paper §IV-A) and every LNS repair re-opens them, which is most of a call's
// cost at 1,000 robots (docs/SCALE.md). The bound keeps, for each group of tasks with the same
// start and destination sets, only the cells nearest to the other end of the task:
//   S' = the g + k - 1 cells p of S with least (d(p, D), p),
//   D' = the g + k - 1 cells q of D with least (d(S', q), q),
// where g is the number of free tasks in the group and d(X, y) = min over x in X of d(x, y); so
// each task of a group keeps k choices after the others took theirs. It is an approximation of the
// paper's method (which sees every cell), off unless `candidates` is set: the approach from the
// robot is not part of the ranking.
#include "alloc/allocation_problem.hpp"

namespace m2m {

// `problem` with every task's sets bounded as above (k >= 1); robots, tasks and their order are
// unchanged, so an allocation of the result is one of `problem` (its sets are subsets).
AllocationProblem bound_candidates(const AllocationProblem& problem, int k);

}  // namespace m2m
