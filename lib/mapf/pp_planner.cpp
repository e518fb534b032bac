#include "mapf/pp_planner.hpp"

#include <algorithm>
#include <numeric>
#include <string>

#include "mapf/prioritized_planning.hpp"

namespace m2m {

PpParams read_pp_params(ParamReader& reader) {
  PpParams p;
  reader.read("budget", p.budget);
  reader.read("seed", p.seed, 0, std::numeric_limits<std::int64_t>::max());
  reader.read("fallback_window", p.fallback_window, 0, 1000000);
  p.low_level = read_low_level(reader);
  return p;
}

PpPlanner::PpPlanner(PpParams params, nlohmann::json echo)
    : params_(params), echo_(std::move(echo)), rng_(static_cast<std::uint64_t>(params.seed)) {}

PlanResult PpPlanner::plan(const PlanningProblem& problem, const Budget& budget) {
  return solve(problem, budget, 0);
}

PlanResult PpPlanner::recover(const PlanningProblem& problem, const Budget& budget) {
  if (params_.fallback_window == 0) return {};
  return solve(problem, budget, params_.fallback_window);
}

PlanResult PpPlanner::solve(const PlanningProblem& problem, const Budget& budget, int window) {
  std::vector<int> order(problem.starts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    return (*problem.dist)(problem.starts[ua], problem.goals[ua]) <
           (*problem.dist)(problem.starts[ub], problem.goals[ub]);
  });
  PrioritizedOptions options;
  options.restart = RestartRule::kShuffle;
  options.rng = &rng_;
  options.window = window;
  options.low_level = params_.low_level;
  return plan_prioritized(problem, std::move(order), budget, options).result;
}

void register_pp_planner(PlannerRegistry& registry) {
  registry.add({"pp",
                "prioritized planning (SIPP or space-time A*: low_level), nearest-first order, "
                "then random restarts (budget.iterations orders, seed); failed lifelong rounds "
                "recovered with a window (fallback_window, default 10)",
                [](ParamReader& reader) -> std::unique_ptr<Planner> {
                  const PpParams p = read_pp_params(reader);
                  return std::make_unique<PpPlanner>(p, reader.echo());
                }});
}

}  // namespace m2m
