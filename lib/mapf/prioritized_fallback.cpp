#include "mapf/prioritized_fallback.hpp"

#include <algorithm>
#include <unordered_set>

#include "mapf/reservation_table.hpp"
#include "mapf/space_time_astar.hpp"

namespace m2m {

FallbackPlan plan_prioritized_fallback(const PlanningProblem& problem, std::vector<int> order,
                                       const Budget& budget, int max_candidates, int max_restarts) {
  const Stopwatch clock;
  const Grid& grid = *problem.grid;
  const std::size_t n = problem.starts.size();
  FallbackPlan out;
  SpaceTimeAStar astar(grid, *problem.dist);
  ReservationTable hard(grid.size()), none(grid.size());
  const std::unordered_set<Cell> goal_cells(problem.goals.begin(), problem.goals.end());
  std::vector<char> planned_cell(static_cast<std::size_t>(grid.size()));  // on an earlier path
  for (int attempt = 0; attempt <= max_restarts; ++attempt) {
    out.goals = problem.goals;
    out.substituted = 0;
    out.result.paths.assign(n, Path{});
    hard.clear();
    std::fill(planned_cell.begin(), planned_cell.end(), 0);
    int stuck = -1;
    for (const int i : order) {
      const auto u = static_cast<std::size_t>(i);
      ++out.result.low_level_calls;
      Path path = astar.find_path(problem.starts[u], problem.goals[u], hard, none,
                                  SpaceTimeAStar::kNoWindow, &clock, budget.time_limit_s);
      if (path.empty()) {
        for (const Cell c : cells_nearest_first(grid, problem.starts[u],
                                                static_cast<std::size_t>(max_candidates))) {
          if (c != problem.starts[u] &&
              (goal_cells.count(c) || planned_cell[static_cast<std::size_t>(c)]))
            continue;
          ++out.result.low_level_calls;
          path = astar.find_path(problem.starts[u], c, hard, none, SpaceTimeAStar::kNoWindow,
                                 &clock, budget.time_limit_s);
          if (!path.empty()) break;
        }
        if (path.empty()) {
          stuck = i;
          break;
        }
        out.goals[u] = path.back();
        ++out.substituted;
      }
      out.result.paths[u] = std::move(path);
      for (const Cell c : out.result.paths[u]) planned_cell[static_cast<std::size_t>(c)] = 1;
      hard.add(i, &out.result.paths[u]);
    }
    if (stuck < 0) {
      out.result.success = true;
      break;
    }
    if (clock.seconds() >= budget.time_limit_s) break;
    // The hemmed-in robot goes first next time.
    order.erase(std::find(order.begin(), order.end(), stuck));
    order.insert(order.begin(), stuck);
    ++out.result.nodes;
  }
  out.result.seconds = clock.seconds();
  return out;
}

}  // namespace m2m
