// Every path planner of the project, registered explicitly (DESIGN.md §3).
#include "mapf/planner.hpp"

namespace m2m {

void register_builtin_planners(PlannerRegistry& registry) {
  (void)registry;
}

}  // namespace m2m
