#include "plan_command.hpp"

#include <yaml-cpp/yaml.h>

#include <ctime>
#include <iostream>
#include <limits>

#include "grid/distance_table.hpp"
#include "grid/layouts.hpp"
#include "mapf/plan_validation.hpp"
#include "mapf/planner.hpp"
#include "mapf/scen.hpp"
#include "replay/plan_replay.hpp"
#include "replay/replay_format.hpp"
#include "util/input_error.hpp"

namespace m2m {

int run_plan_command(const std::string& map, const std::string& scen, int k,
                     const std::string& planner, double seconds, const std::string& out_path,
                     const std::string& planner_params, const std::string& replay_path) {
  const LoadedMap loaded = load_map_spec(map);
  const Grid& grid = loaded.grid;
  for (const auto& w : loaded.warnings) std::cerr << "warning: " << w << '\n';
  const Scenario scenario = load_scen_file(scen, grid, k);

  PlannerRegistry registry("planner");
  register_builtin_planners(registry);
  YAML::Node params;
  if (!planner_params.empty()) {
    try {
      params = YAML::Load(planner_params);
    } catch (const YAML::Exception& e) {
      throw InputError("--planner-params: expected a YAML mapping, got '" + planner_params + "' (" +
                       e.msg + ")");
    }
  }
  const auto solver = registry.make(planner, params, "command line", "--planner-params");
  Budget budget = solver->budget();
  if (seconds > 0) budget.time_limit_s = seconds;

  const DistanceTable dist(grid);
  PlanningProblem problem{&grid, &dist, scenario.starts, scenario.goals};
  const Stopwatch clock;
  const std::clock_t cpu0 = std::clock();
  const PlanResult result = solver->plan(problem, budget);
  const double ms = clock.seconds() * 1000.0;
  // CPU time too: on a shared machine wall time includes waiting for a core.
  const double cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;

  std::string invalid;
  if (result.success) {
    if (result.valid_for != std::numeric_limits<int>::max())
      invalid = std::string("the planner returned a windowed plan (valid for ")
                    .append(std::to_string(result.valid_for))
                    .append(" ticks), not a full solution");
    else
      invalid = validate_plan(grid, problem.starts, problem.goals, result.paths, 0);
  }
  const bool solved = result.success && invalid.empty();
  std::cout << "agents=" << problem.starts.size() << " planner=" << planner
            << " success=" << (solved ? 1 : 0) << " runtime_ms=" << ms << " cpu_ms=" << cpu_ms;
  if (solved)
    std::cout << " soc=" << sum_of_costs(result.paths) << " makespan=" << makespan(result.paths);
  if (solved && result.lower_bound >= 0) std::cout << " lower_bound=" << result.lower_bound;
  std::cout << " nodes=" << result.nodes << " low_level_calls=" << result.low_level_calls << '\n';
  if (!invalid.empty())
    std::cerr << "error: invalid plan from '" << planner << "': " << invalid << '\n';

  if (!out_path.empty()) {
    VisualizerLog info;
    info.map_file = scenario.map_name.empty() ? map : scenario.map_name;
    info.solver = planner;
    info.solved = solved;
    info.comp_time_ms = ms;
    save_visualizer_log(out_path, grid, problem.starts, problem.goals, result.paths, info);
  }
  if (!replay_path.empty()) {
    const std::vector<Path> none;
    const nlohmann::json meta = {
        {"map", map}, {"scen", scen}, {"planner", planner}, {"solved", solved}, {"runtime_ms", ms}};
    write_replay_file(replay_path, one_shot_replay(grid, problem.starts, problem.goals,
                                                   solved ? result.paths : none, meta));
  }
  return solved ? 0 : 1;
}

}  // namespace m2m
