// Every path planner of the project, registered explicitly (DESIGN.md §3).
#include "mapf/ecbs_planner.hpp"
#include "mapf/pbs_planner.hpp"
#include "mapf/pibt_planner.hpp"
#include "mapf/planner.hpp"
#include "mapf/pp_planner.hpp"

namespace m2m {

void register_builtin_planners(PlannerRegistry& registry) {
  register_pbs_planner(registry);
  register_pp_planner(registry);
  register_ecbs_planner(registry);
  register_pibt_planner(registry);
}

}  // namespace m2m
