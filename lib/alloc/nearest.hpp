#pragma once
// `nearest`: a simple allocator to test the simulation with. Each idle robot (no committed task),
// in robot order, takes the free task whose cheapest valid start/destination pair is closest to
// it, cost d(robot, s) + d(s, d); one task per robot, cells used once. No sequences, no search.
#include "alloc/allocator.hpp"

namespace m2m {

Allocation allocate_nearest(const AllocationProblem& problem);

void register_nearest_allocator(AllocatorRegistry& registry);

}  // namespace m2m
