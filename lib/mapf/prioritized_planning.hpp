#pragma once
// Prioritized planning (Erdmann & Lozano-Perez 1987; with restarts, Bennewitz, Burgard & Thrun
// 2002), the one implementation behind the `pp` planner (mapf/pp_planner.hpp) and the lifelong
// simulation's deadlock fallback (sim/simulation.cpp). Robots are planned one at a time in a
// priority order, each against the full paths of those before it (space-time A* of
// space_time_astar.hpp: no vertex or swap conflict, goal holding both ways), so a finished pass is
// collision-free for all time (valid_for unbounded). A pass fails at the first robot without a
// path; planning then restarts with a new order, as the restart rule says:
//  - kFailedFirst: the robot that failed moves to the front (the fallback's rule);
//  - kShuffle: a uniformly random order from the caller's seeded Rng (random restarts).
// It stops at the first finished pass, after `max_restarts` restarts, or when the budget ends
// (passes: Budget::iterations counts every pass, the first included; wall time).
// Windowed mode (`window` = w > 0, RHCR's bounded horizon, Li et al. AAAI 2021): each robot avoids
// the earlier paths only up to time w, so a pass succeeds more often and the plan is
// collision-free for its first w ticks (PlanResult::valid_for = w); the pp plugin uses it to
// recover lifelong rounds that no full-horizon order solves, as PBS and ECBS do.
//
// Substitute goals (the fallback, a departure from DESIGN.md §2, which keeps the previous plan:
// see the README). One unsolvable pair of goals, such as two robots crossing in a dead-end aisle,
// makes a whole PBS instance fail; keeping the previous plan then freezes every robot of the
// warehouse, and the goals never change, so the run deadlocks. With `substitute_goals` a robot
// whose goal cannot be reached gets the nearest cell (by BFS from where it stands, itself first)
// that it can reach and hold, that is no other robot's goal and where no earlier robot passes or
// rests; so the robots that can reach their goals do, and the others step aside. Only a robot
// that can neither reach its goal nor any such cell (hemmed in by the paths before it) fails the
// pass.
#include <cstdint>
#include <limits>
#include <vector>

#include "mapf/low_level_search.hpp"
#include "mapf/planner.hpp"
#include "util/budget.hpp"
#include "util/rng.hpp"

namespace m2m {

enum class RestartRule { kFailedFirst, kShuffle };

struct PrioritizedOptions {
  bool substitute_goals = false;
  int max_candidates = 64;  // substitute cells tried per robot
  std::int64_t max_restarts = std::numeric_limits<std::int64_t>::max();
  RestartRule restart = RestartRule::kFailedFirst;
  Rng* rng = nullptr;  // required by kShuffle
  int window = 0;      // 0: full paths
  LowLevelKind low_level = LowLevelKind::kAStar;
};

struct PrioritizedPlan {
  PlanResult result;  // success, paths (to the substitute goals where taken); nodes = restarts
  std::vector<Cell> goals;  // the goal each robot's path ends at
  int substituted = 0;      // robots that did not get their own goal
};

// `order`: the first planning order (a permutation of the robots).
PrioritizedPlan plan_prioritized(const PlanningProblem& problem, std::vector<int> order,
                                 const Budget& budget, const PrioritizedOptions& options);

// The deadlock fallback: substitute goals, failed robot first, at most `max_restarts` restarts,
// the budget's wall time only.
PrioritizedPlan plan_prioritized_fallback(const PlanningProblem& problem, std::vector<int> order,
                                          const Budget& budget, int max_candidates = 64,
                                          int max_restarts = 16);

}  // namespace m2m
