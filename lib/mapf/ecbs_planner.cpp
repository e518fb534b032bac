#include "mapf/ecbs_planner.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <utility>

namespace m2m {

EcbsParams read_ecbs_params(ParamReader& reader) {
  EcbsParams p;
  reader.read("budget", p.budget);
  reader.read("w", p.w, 1.0, 10.0);
  reader.read("fallback_window", p.fallback_window, 0, 1000000);
  reader.read("fallback_after", p.fallback_after, std::int64_t{0},
              std::numeric_limits<std::int64_t>::max());
  reader.read("target_reasoning", p.target_reasoning);
  reader.read("corridor_reasoning", p.corridor_reasoning);
  reader.read("aisle_reasoning", p.aisle_reasoning);
  reader.read_if_given("rectangle_reasoning", p.rectangle_reasoning);
  std::string heuristic = high_level_heuristic_name(p.heuristic);
  reader.read("heuristic", heuristic, high_level_heuristic_names());
  p.heuristic = *high_level_heuristic_from_name(heuristic);
  return p;
}

EcbsPlanner::EcbsPlanner(EcbsParams params, nlohmann::json echo)
    : params_(params), echo_(std::move(echo)) {}

PlanResult EcbsPlanner::plan(const PlanningProblem& problem, const Budget& budget) {
  EcbsOptions options;
  options.w = params_.w;
  options.fallback_window = params_.fallback_window;
  options.fallback_after = params_.fallback_after;
  options.target_reasoning = params_.target_reasoning;
  options.corridor_reasoning = params_.corridor_reasoning;
  options.aisle_reasoning = params_.aisle_reasoning;
  options.rectangle_reasoning = params_.rectangle_reasoning;
  options.heuristic = params_.heuristic;
  return solve_ecbs(problem, budget, options);
}

void register_ecbs_planner(PlannerRegistry& registry) {
  registry.add({"ecbs",
                "Enhanced CBS (Barer et al. 2014), focal search at both levels, sum of costs <= "
                "w x lower bound (w); symmetry reasoning (Li et al. AIJ 2021): target "
                "conflicts split on the finish time (target_reasoning), opposite corridor "
                "crossings on who goes first (corridor_reasoning), robots bound for one dead-end "
                "aisle on who enters last (aisle_reasoning), right-angle crossings of a "
                "rectangle on barriers (rectangle_reasoning); high-level heuristic "
                "none|dg|wdg (heuristic; Li et al. IJCAI 2019); optional lifelong fallback to a "
                "conflict window (fallback_window, fallback_after)",
                [](ParamReader& reader) -> std::unique_ptr<Planner> {
                  const EcbsParams p = read_ecbs_params(reader);
                  return std::make_unique<EcbsPlanner>(p, reader.echo());
                }});
}

}  // namespace m2m
