#pragma once
// The `pbs` planner plugin (DESIGN.md §2 "Path finding", §4 config `planner:`): solve_pbs behind
// the Planner interface, with its parameters parsed from YAML and echoed into the results.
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
};

// Reads {budget: {iterations, time_limit_s}, window, replan_every, low_level, restarts};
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

 private:
  PbsParams params_;
  nlohmann::json echo_;
};

void register_pbs_planner(PlannerRegistry& registry);

}  // namespace m2m
