#pragma once
// Priority-Based Search (Ma, Harabor, Stuckey, Li, Koenig, AAAI 2019), the paper's path finder
// (paper §IV-D, DESIGN.md §2 "Path finding"). A depth-first search over partial priority orders:
// the root plans every robot alone (shortest paths, ties broken by fewest conflicts with the
// robots planned before); a node's conflict (vertex or swap; the last one found, a conflict of the
// robot replanned last, as the public PBS does) between robots a and b gives two children, one
// adding a > b and one b > a to the priority order. A child replans the newly lower robot and then,
// in topological order, every robot below it whose path conflicts with a robot of higher priority,
// each against the paths of all its higher-priority robots (the low-level search, SIPP or
// space-time A*). A child whose replanning fails is dropped; of the two children the cheaper (sum
// of costs) is explored first. The search ends at the first conflict-free node, or fails when the
// tree is exhausted or the budget ends (nodes expanded, wall time).
//
// Restarts (randomized restarts of a backtracking search, Gomes, Selman & Kautz AAAI 1998): the
// DFS either goes straight down (the solved one-shot instances of issue 11 need 0-2 backtracks in
// 150-600 nodes) or stalls in one subtree, backtracking hundreds of times without closing,
// because the decision that made it unsolvable lies far above the conflicts it keeps branching
// on. So a tree that has backtracked more than PbsOptions::restart_backtracks times is abandoned
// and the search starts again from a root planned in a shuffled order (seeded), with the cap
// doubled each time; a tree exhausted within the budget is searched again the same way at most
// PbsOptions::restarts times. The budget is shared by all trees; same seed and node budget, same
// result.
//
// Windowed mode (RHCR, Li et al. AAAI 2021): with window w > 0 only conflicts at times <= w are
// resolved and the low level ignores other robots after w; paths still reach the goals, and the
// plan is collision-free for the first w ticks (PlanResult::valid_for = w).
// The pbs plugin uses it to recover lifelong rounds that full PBS cannot solve (pbs_planner.hpp).
#include <cstdint>

#include "mapf/low_level_search.hpp"
#include "mapf/planner.hpp"
#include "util/budget.hpp"

namespace m2m {

// The low-level search: SIPP (sipp.hpp, the default, as in the public PBS) or space-time A*
// (space_time_astar.hpp). Both return shortest paths under the same constraints.
using PbsLowLevel = LowLevelKind;

struct PbsOptions {
  int window = 0;  // 0: full paths
  PbsLowLevel low_level = PbsLowLevel::kSipp;
  // Searches again from a root planned in a shuffled order (seeded by `seed`) when the tree is
  // exhausted within the budget, at most this many times.
  int restarts = 0;
  // Abandons a tree after this many backtracks and restarts from a shuffled root, the cap doubled
  // at each restart (0: off, one tree). 8 is well above the 0-2 backtracks of a search that goes
  // straight down (docs/PLANNERS.md, "Restarts on a stalled tree").
  int restart_backtracks = 8;
  std::uint64_t seed = 1;
};

PlanResult solve_pbs(const PlanningProblem& problem, const Budget& budget,
                     const PbsOptions& options = {});

}  // namespace m2m
