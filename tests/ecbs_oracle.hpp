#pragma once
// ECBS on tiny instances against the joint-state oracle (tiny_mapf.hpp), for the tests of its
// reasoning switches: a node budget and no clock, so a run is the same on every machine.
#include <catch2/catch.hpp>
#include <cstdint>
#include <limits>
#include <vector>

#include "grid/distance_table.hpp"
#include "mapf/ecbs.hpp"
#include "mapf/plan_validation.hpp"
#include "mapf/planner.hpp"

namespace m2m::test {

inline constexpr std::int64_t kEcbsTinyNodes = 20000;

inline PlanResult solve_ecbs_tiny(const Grid& grid, const std::vector<Cell>& starts,
                                  const std::vector<Cell>& goals, const EcbsOptions& options) {
  const DistanceTable dist(grid);
  return solve_ecbs({&grid, &dist, starts, goals},
                    Budget{kEcbsTinyNodes, std::numeric_limits<double>::infinity()}, options);
}

// ECBS with bound w, target reasoning `target`, heuristic `heuristic`, and the switch a test
// varies (Flag, e.g. &EcbsOptions::aisle_reasoning) set to `on`. A test file declares
// `constexpr m2m::test::EcbsSwitch<&m2m::EcbsOptions::aisle_reasoning> solve;`.
template <bool EcbsOptions::*Flag>
struct EcbsSwitch {
  PlanResult operator()(const Grid& grid, const std::vector<Cell>& starts,
                        const std::vector<Cell>& goals, double w, bool on, bool target,
                        HighLevelHeuristic heuristic = HighLevelHeuristic::kNone) const {
    EcbsOptions options{w};
    options.*Flag = on;
    options.target_reasoning = target;
    options.heuristic = heuristic;
    return solve_ecbs_tiny(grid, starts, goals, options);
  }
};

// Checks a run with bound w against the optimum: a valid plan, cost <= w x LB, LB <= optimum,
// and with w = 1 the optimum itself. A run out of its nodes must have spent them all (it never
// claims an instance unsolvable); returns whether the run solved it.
inline bool check_against_optimum(const Grid& grid, const std::vector<Cell>& starts,
                                  const std::vector<Cell>& goals, const PlanResult& r, double w,
                                  long long optimum) {
  if (!r.success) {
    CHECK(r.nodes >= kEcbsTinyNodes);
    return false;
  }
  REQUIRE(validate_plan(grid, starts, goals, r.paths, 0).empty());
  const long long cost = sum_of_costs(r.paths);
  CHECK(r.lower_bound <= optimum);
  CHECK(static_cast<double>(cost) <= w * static_cast<double>(r.lower_bound) + 1e-9);
  if (w == 1.0) CHECK(cost == optimum);
  return true;
}

// Instance-level tallies of check_switch: runs solved (with the switch on), and how many of those
// expanded a different number of nodes, and fewer, with it off.
struct SwitchTally {
  int solved = 0, changed = 0, fewer = 0;
};

// One instance with the switch Flag on against the optimum (check_against_optimum), for target
// reasoning off and on x heuristic none and wdg x w in {1, 1.5}; each solved run is compared with
// the same run with the switch off. Adds to `tally`.
template <bool EcbsOptions::*Flag>
void check_switch(const Grid& grid, const std::vector<Cell>& starts, const std::vector<Cell>& goals,
                  long long optimum, SwitchTally& tally) {
  constexpr EcbsSwitch<Flag> solve;
  for (const bool target : {false, true})
    for (const auto heuristic : {HighLevelHeuristic::kNone, HighLevelHeuristic::kWdg})
      for (const double w : {1.0, 1.5}) {
        INFO("target " << target << ", heuristic " << high_level_heuristic_name(heuristic) << ", w "
                       << w);
        const PlanResult r = solve(grid, starts, goals, w, true, target, heuristic);
        // Plain CBS (target off, w = 1) can run out of its nodes.
        if (!check_against_optimum(grid, starts, goals, r, w, optimum)) continue;
        ++tally.solved;
        const PlanResult plain = solve(grid, starts, goals, w, false, target, heuristic);
        tally.changed += plain.nodes != r.nodes ? 1 : 0;
        tally.fewer += plain.nodes > r.nodes ? 1 : 0;
      }
}

}  // namespace m2m::test
