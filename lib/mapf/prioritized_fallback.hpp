#pragma once
// A fallback joint plan for the lifelong simulation when PBS fails (a departure from DESIGN.md
// §2, which keeps the previous plan: see the README). One unsolvable pair of goals, such as two
// robots crossing in a dead-end aisle, makes the whole PBS instance fail; keeping the previous plan
// then freezes every robot of the warehouse, and the goals never change, so the run deadlocks.
//
// Prioritized planning with substitute goals: robots are planned one at a time in the given order,
// each against the full paths of those before it (space-time A*, goal holding). A robot whose goal
// cannot be reached gets the nearest cell (by BFS from where it stands, itself first) that it can
// reach and hold, that is no other robot's goal and where no earlier robot passes or rests; so the
// robots that can reach their goals do, and the others step aside. A robot that can neither reach
// its goal nor any such cell (hemmed in by the paths before it) moves to the front of the order
// and planning restarts (prioritized planning with restarts), at most `max_restarts` times. The
// plan is collision-free for all time.
#include <vector>

#include "mapf/planner.hpp"
#include "util/budget.hpp"

namespace m2m {

struct FallbackPlan {
  PlanResult result;        // success, paths (to the substitute goals where taken)
  std::vector<Cell> goals;  // the goal each robot's path ends at
  int substituted = 0;      // robots that did not get their own goal
};

// `order`: the first planning order (a permutation of the robots). `max_candidates` bounds the
// substitute cells tried per robot.
FallbackPlan plan_prioritized_fallback(const PlanningProblem& problem, std::vector<int> order,
                                       const Budget& budget, int max_candidates = 64,
                                       int max_restarts = 16);

}  // namespace m2m
