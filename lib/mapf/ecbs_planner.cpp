#include "mapf/ecbs_planner.hpp"

#include <utility>

namespace m2m {

EcbsParams read_ecbs_params(ParamReader& reader) {
  EcbsParams p;
  reader.read("budget", p.budget);
  reader.read("w", p.w, 1.0, 10.0);
  return p;
}

EcbsPlanner::EcbsPlanner(EcbsParams params, nlohmann::json echo)
    : params_(params), echo_(std::move(echo)) {}

PlanResult EcbsPlanner::plan(const PlanningProblem& problem, const Budget& budget) {
  return solve_ecbs(problem, budget, EcbsOptions{params_.w});
}

void register_ecbs_planner(PlannerRegistry& registry) {
  registry.add({"ecbs",
                "Enhanced CBS (Barer et al. 2014), focal search at both levels, sum of costs <= "
                "w x lower bound (w)",
                [](ParamReader& reader) -> std::unique_ptr<Planner> {
                  const EcbsParams p = read_ecbs_params(reader);
                  return std::make_unique<EcbsPlanner>(p, reader.echo());
                }});
}

}  // namespace m2m
