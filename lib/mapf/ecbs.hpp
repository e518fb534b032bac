#pragma once
// Enhanced Conflict-Based Search (Barer, Sharon, Stern & Felner, SoCS 2014), a bounded-suboptimal
// MAPF solver: the plan it returns costs (sum of costs) at most w times the optimum, and it
// reports the lower bound that certifies this (PlanResult::lower_bound: cost <= w * lower_bound).
//
// High level: a best-first search over constraint-tree nodes, as in CBS (Sharon et al. 2015). A
// node holds one path per robot and the constraints that produced them; its LB is the sum of the
// robots' low-level lower bounds (with EcbsOptions::heuristic plus the DG or WDG h of its
// conflicting pairs, mapf/dependency_graph.hpp, computed when the node reaches the front of
// OPEN; never below its parent's LB), its cost the sum of their path costs. OPEN is ordered by
// LB; FOCAL holds the open nodes with max(cost, LB) <= w * min LB and is ordered by the number of
// conflicting robot pairs, then LB, then cost (EECBS's order). The node popped from FOCAL is
// checked: without conflicts it is the solution; otherwise its earliest target conflict (else its
// earliest conflict) splits it into two children, each adding one constraint, and the robots whose
// paths break it are replanned by the low level (mapf/focal_space_time_search.hpp, a focal search
// with the same w against the other robots' paths). A child with a robot that has no path is
// dropped. Bypass: a child whose new paths have fewer conflicts, each within w x its robot's bound
// and the node within the focal bound, replaces the node's paths instead of the split. Flex
// distribution (Chan, Li, Gange, Harabor, Stuckey & Koenig, "Flex distribution for
// bounded-suboptimal multi-agent path finding", AAAI 2022; EcbsOptions::flex): a replanned
// robot's low level may use the slack the other robots' paths leave below w x the node's lower
// bound, not only w x its own bound. The certificate (cost <= w x min LB) is unchanged.
//
// Conflicts and their constraints (goal holding exact: a robot rests at its goal from the end of
// its path on):
//  - vertex, robots a and b at cell c at t: a not at c at t | b not at c at t;
//  - edge, a moves u -> v while b moves v -> u at t -> t+1: a not u -> v at t | b not v -> u at t;
//  - corridor (EcbsOptions::corridor_reasoning): a vertex or swap conflict of two robots
//    crossing a corridor in opposite directions: a not at the far end u1 during [0, ta] | b not
//    at the far end u0 during [0, tb] (mapf/corridor_reasoning.hpp says why no solution is lost);
//  - rectangle (EcbsOptions::rectangle_reasoning): a vertex conflict of two robots on shortest
//    paths from their starts that cross a rectangle R at right angles: the one crossing "up" not
//    on R's far row at its arrival times | the other not on R's far column at its arrival times
//    (barrier constraints, mapf/rectangle_reasoning.hpp);
//  - aisle (EcbsOptions::aisle_reasoning): robots x and y whose goals lie in one dead-end aisle,
//    y's deeper, both starting outside it, can never pass each other inside it, so y's final
//    entry must come before x's. When x's final entry (its last move from the junction J into
//    the aisle) is not after y's, at t_y in the current plan: x is at J at some time >= t_y
//    (enters later) | x is not at J from t_y on and y not at J from t_y - 1 on (both entered by
//    then, y first);
//  - target, a rests at its goal g from t_a and b is at g at t >= t_a (target reasoning, Li et
//    al., "Pairwise symmetry reasoning for MAPF search", AIJ 2021): a finishes after t (a length
//    constraint) | a finishes by t, and then no robot may be at g at any time >= t (every robot
//    whose path uses g then is replanned). The children share no solution and every solution of
//    the node lies in one of them, so the split loses none: with w = 1 the search is CBS and its
//    plan is optimal. With EcbsOptions::target_reasoning off, a vertex conflict like any other.
// Fixed paths (PlanningProblem::fixed) are hard constraints of every low-level search, never
// conflicts of the high level: a robot cannot be planned into them at all.
// It stops at the first conflict-free node from FOCAL, or fails when OPEN empties or the budget
// ends (iterations = high-level nodes expanded; wall time, also checked inside the low level).
// Plans are full (valid_for unbounded) unless EcbsOptions::window is set: then conflicts after
// the window are left alone, as in windowed PBS (mapf/pbs.hpp), and the lower bound certifies
// the cost of that relaxed problem only. A failed full-horizon round can fall back to windowed
// mode (EcbsOptions::fallback_window; docs/PLANNERS.md, "Lifelong failures").
#include <cstdint>

#include "mapf/dependency_graph.hpp"
#include "mapf/focal_space_time_search.hpp"
#include "mapf/planner.hpp"
#include "util/budget.hpp"

namespace m2m {

struct EcbsOptions {
  double w = 1.2;  // suboptimality bound, >= 1 (the public EECBS driver's default)
  // Windowed mode (RHCR, Li et al. AAAI 2021): only conflicts at times <= window are resolved;
  // the plan is collision-free for `window` ticks (valid_for). 0: full paths.
  int window = 0;
  // Flex distribution (above). In lifelong rounds paths are short, so w x a robot's own bound
  // leaves it a step or two: a robot that must wait for another to leave a dead-end aisle got
  // there one split per step of delay, and several such pairs multiplied the nodes (windowed
  // searches of 25,000-80,000 nodes that hit the clock). The windowed fallback turns it on.
  bool flex = false;
  // Failure recovery for lifelong runs: when the full-horizon search fails within its first
  // `fallback_after` high-level nodes (0: within the whole budget), search again in windowed
  // mode with this window and flex on, on what is left of the budget (nodes and time). 0: off.
  int fallback_window = 0;
  std::int64_t fallback_after = 0;
  // Which of several equal-cost paths the low level returns (mapf/focal_space_time_search.hpp).
  FocalOrder low_level_order = FocalOrder::kTight;
  // Target reasoning (above; Li et al. AIJ 2021 §6): target conflicts are split first, on the
  // resting robot's finish time. Off: they are plain vertex conflicts, split in time order.
  bool target_reasoning = true;
  // Corridor reasoning (mapf/corridor_reasoning.hpp; Li et al. AIJ 2021 §5): robots crossing a
  // corridor in opposite directions split on who crosses first, with range constraints on its
  // ends. Full-horizon searches only (ignored in windowed mode).
  bool corridor_reasoning = false;
  // Aisle reasoning (mapf/dead_end_aisles.hpp; this code's own, docs/ECBS.md): two robots whose
  // goals lie in one dead-end aisle, the deeper goal's robot entering last in the current plan,
  // split on the shallower one's final entry time. Full-horizon searches only. Off here; the
  // `ecbs` planner turns it on by default (mapf/ecbs_planner.hpp), CENTRAL-MA's ECBS does not.
  bool aisle_reasoning = false;
  // Rectangle reasoning (mapf/rectangle_reasoning.hpp; Li et al. AAAI 2019, AIJ 2021 §4): two
  // robots still on shortest paths from their starts that cross a rectangle at right angles
  // split on barrier constraints on its far sides. Full-horizon searches only.
  bool rectangle_reasoning = false;
  // The high-level heuristic (mapf/dependency_graph.hpp; Li et al. IJCAI 2019, as EECBS uses
  // it): a node's LB becomes the sum of the robots' bounds plus the DG or WDG h of its conflicting
  // pairs. Full-horizon searches only (ignored in windowed mode). kNone: the plain sum.
  HighLevelHeuristic heuristic = HighLevelHeuristic::kNone;
  // Expansions per two-robot search of the heuristic (DependencyGraphOptions::pair_nodes).
  std::int64_t heuristic_pair_nodes = DependencyGraphOptions{}.pair_nodes;
};

PlanResult solve_ecbs(const PlanningProblem& problem, const Budget& budget,
                      const EcbsOptions& options = {});

}  // namespace m2m
