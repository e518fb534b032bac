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
// varies (e.g. &EcbsOptions::aisle_reasoning) set to `on`.
inline PlanResult solve_ecbs_tiny(const Grid& grid, const std::vector<Cell>& starts,
                                  const std::vector<Cell>& goals, double w, bool EcbsOptions::*flag,
                                  bool on, bool target, HighLevelHeuristic heuristic) {
  EcbsOptions options{w};
  options.*flag = on;
  options.target_reasoning = target;
  options.heuristic = heuristic;
  return solve_ecbs_tiny(grid, starts, goals, options);
}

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

}  // namespace m2m::test
