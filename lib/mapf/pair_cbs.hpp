#pragma once
// The optimal cost of a two-robot problem under given constraints, the other robots ignored: the
// edge weights of the DG and WDG heuristics of CBS (Li, Felner, Boyarski, Sharon & Koenig,
// "Improved heuristics for multi-agent path finding with conflict-based search", IJCAI 2019,
// §4.2-4.3; EECBS, Li, Ruml & Koenig AAAI 2021, uses them for ECBS's high level).
//
// A small CBS (Sharon et al. 2015) with w = 1: a best-first search over constraint-tree nodes
// ordered by the sum of the two robots' optimal costs under each node's constraints (the low
// level is mapf/focal_space_time_search.hpp with w = 1, the other robot's path as its soft
// table, so ties go to paths that avoid it). The earliest target conflict is split first, on the
// resting robot's finish time (target reasoning, as in mapf/ecbs.hpp), else the earliest vertex
// or swap conflict. Goal holding is exact, and `fixed` paths in the given constraints stay hard.
//
// Best first, the cost of the node popped is a lower bound on the pair's optimum; the search
// stops at the first conflict-free node (the optimum), with `dependence_only` as soon as that
// bound exceeds the sum of the single-robot optima (DG only asks whether it does), or when its
// `node_budget` expansions or the clock run out: then the bound proved so far is returned, never
// more than the optimum.
#include <array>
#include <cstdint>
#include <limits>

#include "grid/distance_table.hpp"
#include "grid/grid.hpp"
#include "mapf/focal_space_time_search.hpp"
#include "mapf/reservation_table.hpp"
#include "util/budget.hpp"

namespace m2m {

struct PairCost {
  std::array<int, 2> single{0, 0};  // each robot's optimal cost under its constraints alone
  long long cost = 0;               // the pair's optimal cost, or a lower bound when !exact
  bool exact = false;
  bool infeasible = false;  // no joint plan exists (proved: OPEN emptied)
  bool timed_out = false;   // the clock ended the search (cost: the bound proved by then)
};

class PairCbs {
 public:
  PairCbs(const Grid& grid, const DistanceTable& dist);

  PairCost solve(const std::array<Cell, 2>& starts, const std::array<Cell, 2>& goals,
                 const std::array<AgentConstraints, 2>& constraints, std::int64_t node_budget,
                 bool dependence_only = false, const Stopwatch* clock = nullptr,
                 double time_limit_s = std::numeric_limits<double>::infinity());

  std::int64_t low_level_calls() const { return low_level_calls_; }

 private:
  FocalSpaceTimeSearch low_;
  ReservationTable soft_;
  std::int64_t low_level_calls_ = 0;
};

}  // namespace m2m
