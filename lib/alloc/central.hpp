#pragma once
// CENTRAL's task assignment (Ma, Li, Kumar, Koenig, "Lifelong Multi-Agent Path Finding for Online
// Pickup and Delivery Tasks", AAMAS 2017): the classic reference row of the result tables
// (DESIGN.md §2). Every call, the free tasks are fixed to one (s, d) pair each (one_to_one.hpp)
// and the idle robots (no committed task) are matched to them by one Hungarian assignment on
// d(robot, s) + d(s, d): one task per robot, no sequences, no search. (CENTRAL's parking of idle
// robots at endpoints belongs to path finding and is not modelled here.)
#include "alloc/allocation_problem.hpp"

namespace m2m {

Allocation allocate_central(const AllocationProblem& problem);

}  // namespace m2m
