#include "mapf/pbs_planner.hpp"

#include <limits>
#include <string>

namespace m2m {

PbsParams read_pbs_params(ParamReader& reader) {
  PbsParams p;
  reader.read("budget", p.budget);
  reader.read("window", p.window, 0, 1000000);
  reader.read("replan_every", p.replan_every, 1, 1000000);
  p.low_level = read_low_level(reader);
  reader.read("restarts", p.restarts, 0, 1000000);
  reader.read("restart_backtracks", p.restart_backtracks, 0, 1000000000);
  reader.read("fallback_window", p.fallback_window, 0, 1000000);
  if (p.window > 0 && p.replan_every > p.window)
    reader.fail("replan_every", std::string("expected at most window (") +
                                    std::to_string(p.window) +
                                    ") so that every executed tick is collision-free, got " +
                                    std::to_string(p.replan_every));
  return p;
}

namespace {

nlohmann::json default_echo(const PbsParams& p) {
  nlohmann::json j;
  j["budget"] = {{"iterations", p.budget.iterations},
                 {"time_limit_s", p.budget.time_limit_s == std::numeric_limits<double>::infinity()
                                      ? nlohmann::json(nullptr)
                                      : nlohmann::json(p.budget.time_limit_s)}};
  j["window"] = p.window;
  j["replan_every"] = p.replan_every;
  j["low_level"] = p.low_level == PbsLowLevel::kAStar ? "astar" : "sipp";
  j["restarts"] = p.restarts;
  j["restart_backtracks"] = p.restart_backtracks;
  j["fallback_window"] = p.fallback_window;
  return j;
}

}  // namespace

PbsPlanner::PbsPlanner(PbsParams params, nlohmann::json echo)
    : params_(params), echo_(echo.is_null() ? default_echo(params_) : std::move(echo)) {}

PlanResult PbsPlanner::plan(const PlanningProblem& problem, const Budget& budget) {
  return solve_pbs(problem, budget, options(params_.window));
}

PlanResult PbsPlanner::recover(const PlanningProblem& problem, const Budget& budget) {
  if (params_.fallback_window == 0 || params_.window > 0) return {};
  return solve_pbs(problem, budget, options(params_.fallback_window));
}

PbsOptions PbsPlanner::options(int window) const {
  PbsOptions options;
  options.window = window;
  options.low_level = params_.low_level;
  options.restarts = params_.restarts;
  options.restart_backtracks = params_.restart_backtracks;
  return options;
}

void register_pbs_planner(PlannerRegistry& registry) {
  registry.add({"pbs",
                "Priority-Based Search (Ma et al. 2019), SIPP or space-time A* low level "
                "(low_level); optional RHCR window (window, replan_every); failed lifelong rounds "
                "recovered with a window (fallback_window, default 10)",
                [](ParamReader& reader) -> std::unique_ptr<Planner> {
                  const PbsParams p = read_pbs_params(reader);
                  return std::make_unique<PbsPlanner>(p, reader.echo());
                }});
}

}  // namespace m2m
