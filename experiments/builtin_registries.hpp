#pragma once
// The registries of every built-in allocator and planner, filled once (explicit registration,
// DESIGN.md §3). The command and the tests share it.
#include "alloc/allocator.hpp"
#include "mapf/planner.hpp"

namespace m2m {

struct BuiltinRegistries {
  AllocatorRegistry allocators{"method"};
  PlannerRegistry planners{"planner"};
  BuiltinRegistries() {
    register_builtin_allocators(allocators);
    register_builtin_planners(planners);
  }
};

}  // namespace m2m
