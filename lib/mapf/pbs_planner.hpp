#pragma once
// The `pbs` planner plugin (DESIGN.md §2 "Path finding", §4 config `planner:`): solve_pbs behind
// the Planner interface, with its parameters parsed from YAML and echoed into the results.
//
// Lifelong failure recovery (RHCR, Li et al. AAAI 2021; docs/PLANNERS.md, "Lifelong failures"):
// PBS with goal holding is incomplete, and robots resting in 1-wide aisles make lifelong rounds
// unsolvable at full horizon (the tree is exhausted, within milliseconds). When full PBS and the
// simulation's own retries (idle robots sent home, deadlock breaking) have failed, recover()
// plans the round with PBS in windowed mode, window W = fallback_window: conflicts resolved for
// t <= W only, valid_for = W, and the simulation replans when the window ends. plan() itself
// always returns full paths (`m2m plan` stays one-shot).
#include "mapf/pbs.hpp"
#include "mapf/planner.hpp"
#include "util/param_reader.hpp"

namespace m2m {

struct PbsParams {
  // Per call. 1 s of wall time, as the paper gives every method per call; the node cap only
  // keeps a hopeless search from running to the clock on a small instance (a 40-robot solve on
  // the 27x50 maps needs tens to hundreds of nodes).
  Budget budget{100000, 1.0};
  int window = 0;        // w: resolve conflicts only within w ticks (0: full paths, the paper's)
  int replan_every = 5;  // h: windowed mode replans every h ticks (ignored when window = 0)
  PbsLowLevel low_level = PbsLowLevel::kSipp;  // `low_level: sipp | astar`
  int restarts = 0;  // searches from a shuffled root after an exhausted tree (PbsOptions)
  int restart_backtracks = PbsOptions{}.restart_backtracks;  // stalled-tree restarts (PbsOptions)
  // W: recover() plans a round that full PBS and the simulation's retries could not solve with
  // window W (0: off; ignored in windowed mode).
  int fallback_window = 10;
};

// Reads {budget: {iterations, time_limit_s}, window, replan_every, low_level, restarts,
// restart_backtracks, fallback_window};
// replan_every <=
// window when windowed (otherwise robots would execute unchecked ticks).
PbsParams read_pbs_params(ParamReader& reader);

class PbsPlanner : public Planner {
 public:
  explicit PbsPlanner(PbsParams params, nlohmann::json echo = {});
  PlanResult plan(const PlanningProblem& problem, const Budget& budget) override;
  Budget budget() const override { return params_.budget; }
  nlohmann::json params() const override { return echo_; }
  int replan_period() const override { return params_.window > 0 ? params_.replan_every : 0; }
  PlanResult recover(const PlanningProblem& problem, const Budget& budget) override;

 private:
  PbsOptions options(int window) const;

  PbsParams params_;
  nlohmann::json echo_;
};

void register_pbs_planner(PlannerRegistry& registry);

}  // namespace m2m
