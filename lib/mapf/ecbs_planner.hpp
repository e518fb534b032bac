#pragma once
// The `ecbs` planner plugin (issue 11): solve_ecbs (mapf/ecbs.hpp) behind the Planner interface,
// with its parameters parsed from YAML and echoed into the results. Full plans (goal holding,
// valid_for unbounded), usable in `m2m plan` and in lifelong runs.
#include "mapf/ecbs.hpp"
#include "mapf/planner.hpp"
#include "util/param_reader.hpp"

namespace m2m {

struct EcbsParams {
  // Per call: 1 s of wall time, as the paper gives every method; the node cap only keeps a
  // hopeless search from filling memory before the clock ends it.
  Budget budget{1000000, 1.0};
  double w = 1.2;  // suboptimality bound in [1, 10]
  // Lifelong failure recovery (EcbsOptions): after `fallback_after` high-level nodes (0: the whole
  // budget) without a full-horizon plan, search with window `fallback_window` (0: off).
  int fallback_window = 0;
  std::int64_t fallback_after = 0;
  // Symmetry reasoning (EcbsOptions; docs/ECBS.md gives the measurements behind the defaults):
  // target reasoning solves one-shot instances plain splits do not and tightens the bound;
  // corridor reasoning changed no one-shot search measured and made lifelong plan calls slower,
  // so it is opt-in.
  bool target_reasoning = true;
  bool corridor_reasoning = false;
  // Aisle reasoning is on: it is what solves the restricted maps' one-shot instances (27x50 / 40:
  // 40 of 40 against 35 without it; 61x100 / 100: 10 against 5) and it cut failed lifelong rounds
  // (docs/ECBS.md). Rectangle reasoning changed no result measured, so it is opt-in, read and
  // echoed only when given (results files written before it existed stay resumable).
  bool aisle_reasoning = true;
  bool rectangle_reasoning = false;
  // The high-level heuristic, none | dg | wdg (EcbsOptions::heuristic; docs/ECBS.md gives the
  // measurements behind the default).
  HighLevelHeuristic heuristic = HighLevelHeuristic::kNone;
};

// Reads {budget: {iterations, time_limit_s}, w, fallback_window, fallback_after,
// target_reasoning, corridor_reasoning, aisle_reasoning, rectangle_reasoning, heuristic}.
EcbsParams read_ecbs_params(ParamReader& reader);

class EcbsPlanner : public Planner {
 public:
  explicit EcbsPlanner(EcbsParams params, nlohmann::json echo = {});
  PlanResult plan(const PlanningProblem& problem, const Budget& budget) override;
  Budget budget() const override { return params_.budget; }
  nlohmann::json params() const override { return echo_; }

 private:
  EcbsParams params_;
  nlohmann::json echo_;
};

void register_ecbs_planner(PlannerRegistry& registry);

}  // namespace m2m
