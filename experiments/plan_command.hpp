#pragma once
// `m2m plan MAP SCEN [-k N] [--planner pbs] [-p PARAMS] [-t SECONDS] [-o PATHS] [--replay FILE]`
// (issue 3): solves a one-shot MAPF instance from a MovingAI .scen file with a registered planner,
// robots resting at their goals, validates the plan independently (mapf/plan_validation.hpp),
// prints success, runtime, sum of costs and makespan, and writes the paths for
// Kei18/mapf-visualizer where asked, and as a replay (`--replay FILE`, replay/plan_replay.hpp)
// for `m2m replay`'s page.
#include <string>

namespace m2m {

// `map` is a map spec (grid/layouts.hpp load_map_spec); k <= 0 takes every row of the scenario;
// seconds <= 0 keeps the planner's own time limit; an empty `out_path` (`replay_path`) writes
// nothing; `planner_params` is a YAML mapping of the planner's parameters ("" for its defaults).
// Returns 0 when solved with a valid plan, 1 otherwise. Bad input throws InputError.
int run_plan_command(const std::string& map, const std::string& scen, int k,
                     const std::string& planner, double seconds, const std::string& out_path,
                     const std::string& planner_params = "", const std::string& replay_path = "");

}  // namespace m2m
