#pragma once
// The `pp` planner plugin (issue 11): prioritized planning with random restarts
// (mapf/prioritized_planning.hpp) behind the Planner interface. The first pass plans the robots in
// a fixed order, the nearest to its goal first (by the exact distance; ties by robot index), the
// order the deadlock fallback uses; every restart shuffles the order with the planner's own Rng,
// seeded from `seed` once at construction, so a run's sequence of calls is reproducible. Plans
// are full (goal holding, valid_for unbounded); a call fails when no order of its budget works.
// A lifelong round that fails is recovered as PBS's are (pbs_planner.hpp): the same search again
// with RHCR's window `fallback_window` (default 10; 0 = off), collision-free for that many ticks.
// The low level is SIPP or space-time A* (`low_level`, default sipp, as PBS's).
#include <cstdint>

#include "mapf/low_level_search.hpp"
#include "mapf/planner.hpp"
#include "util/param_reader.hpp"
#include "util/rng.hpp"

namespace m2m {

struct PpParams {
  // iterations = orders tried per call (the first, fixed one included); 1 s of wall time per
  // call as the paper gives every method.
  Budget budget{100, 1.0};
  std::int64_t seed = 1;
  int fallback_window = 10;
  LowLevelKind low_level = LowLevelKind::kSipp;
};

// Reads {budget: {iterations, time_limit_s}, seed, fallback_window, low_level}.
PpParams read_pp_params(ParamReader& reader);

class PpPlanner : public Planner {
 public:
  explicit PpPlanner(PpParams params, nlohmann::json echo = {});
  PlanResult plan(const PlanningProblem& problem, const Budget& budget) override;
  PlanResult recover(const PlanningProblem& problem, const Budget& budget) override;
  Budget budget() const override { return params_.budget; }
  nlohmann::json params() const override { return echo_; }

 private:
  PlanResult solve(const PlanningProblem& problem, const Budget& budget, int window);

  PpParams params_;
  nlohmann::json echo_;
  Rng rng_;
};

void register_pp_planner(PlannerRegistry& registry);

}  // namespace m2m
