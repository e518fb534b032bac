#pragma once
// The low level of ECBS (Barer, Sharon, Stern & Felner, SoCS 2014, §4): a focal search over
// (cell, time) for one robot, from its start (t = 0) to its goal, under its own CBS constraints.
// OPEN is ordered by f = g + h (g = t; h the exact distance of grid/distance_table.hpp, raised to
// the earliest time the robot may finish); FOCAL holds the open nodes with f <= w * f_min and is
// ordered by the number of conflicts with the other robots' paths (`soft`), then f, then larger
// t. The search pops from FOCAL, so the path found costs at most w * f_min, and f_min at that
// moment is a lower bound on the robot's optimal cost under its constraints (returned beside it;
// ECBS sums them into the node's lower bound). `min_bound` raises FOCAL's bound to at least that
// f (flex distribution, mapf/ecbs.hpp): the path may then cost more than w * f_min, up to it.
// Conflicts after `conflict_horizon` are not counted (windowed ECBS: they do not matter there).
// FocalOrder (below) says how equal choices are ordered; kOriginal does not raise h.
//
// Goal holding is exact: a robot rests at its goal from its finish time on, and the finish time
// is the time of its last arrival there (by a move, or t = 0 when it starts there). The robot may
// finish at t only when no vertex or range constraint forbids the goal at t or later, t > every
// `finish_after` and t <= `finish_by` (the two length constraints of a target conflict); a node
// from which the goal is farther than `finish_by` allows is not generated. Finishing nodes
// are their own search states, so a robot may still pass through its goal early. A visit
// requirement (`visit_cell` at a time >= `visit_after`) adds one bit to the state, whether it is
// met yet; the robot may finish only once it is, and h counts the detour until then.
//
// `fixed` (PlanningProblem::fixed) holds paths of robots outside the search that are hard: no
// vertex or swap conflict with them, and no finish at the goal while one of them visits it later
// (one resting there forever makes the goal unreachable).
//
// The search is finite without a guessed horizon: after the time T of its last constraint and of
// the last move in `soft` and `fixed`, the world is static, so states (cell, t > T) are merged into
// (cell, T + 1), keeping the earliest t. An unreachable goal empties OPEN. It also stops when
// `clock` passes `time_limit_s`.
#include <array>
#include <cstdint>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

#include "grid/distance_table.hpp"
#include "grid/grid.hpp"
#include "mapf/planner.hpp"
#include "mapf/reservation_table.hpp"
#include "mapf/state_index.hpp"
#include "util/budget.hpp"

namespace m2m {

// The order among equal choices, which decides which of several paths of equal cost is returned.
//  - kTight (the default): h is the distance raised to the earliest finish time (fewer nodes under
//    a late finish_after); among open nodes equal in conflicts, f and t the oldest pops first;
//    successors are generated north, west, east, south, then wait.
//  - kOriginal: the order of the original ECBS code (Barer et al. 2014) as the reference CENTRAL
//    of Ma et al. 2017 runs it: h the plain distance; the newest node first (its Fibonacci heap
//    makes a pushed node the top when it ties with it); successors wait, north, east, south,
//    west. A path to a goal that must be left again then reaches the goal early and waits on
//    it, where the raised h ties every way of waiting; CENTRAL picks a task up wherever a free
//    robot stands on its pickup, so where robots wait matters there (mapd/central_ma.hpp).
enum class FocalOrder { kTight, kOriginal };

// One robot's constraints, as the high level of ECBS collects them.
struct AgentConstraints {
  std::vector<std::pair<Cell, int>> vertex;       // not at cell at time t
  // Not at cell at any time in [lo, hi] (corridor reasoning's range constraints, Li et al.,
  // "Pairwise symmetry reasoning for MAPF search", AIJ 2021, §5; mapf/corridor_reasoning.hpp).
  std::vector<std::tuple<Cell, int, int>> range;
  std::vector<std::tuple<Cell, Cell, int>> edge;  // no move from -> to during t -> t+1
  std::vector<std::pair<Cell, int>> from_time;    // not at cell at any time >= t
  int finish_after = -1;                          // the rest at the goal begins after this
  // The rest at the goal begins at or before this (target reasoning's other branch, Li et al.
  // AIJ 2021): paths that cannot reach the goal by then are pruned.
  int finish_by = std::numeric_limits<int>::max();
  // The robot must be at `visit_cell` at some time >= `visit_after` (aisle reasoning,
  // mapf/ecbs.hpp: with its goal in a dead-end aisle, its final entry comes after visit_after).
  // visit_cell < 0: no such requirement.
  Cell visit_cell = -1;
  int visit_after = -1;
  const ReservationTable* fixed = nullptr;  // hard paths (above); null or empty: none
};

struct FocalPath {
  Path path;             // empty: none found (or out of time)
  int lower_bound = -1;  // f_min when the path was popped
};

class FocalSpaceTimeSearch {
 public:
  FocalSpaceTimeSearch(const Grid& grid, const DistanceTable& dist,
                       FocalOrder order = FocalOrder::kTight);

  FocalPath find_path(Cell start, Cell goal, const AgentConstraints& constraints,
                      const ReservationTable& soft, double w, const Stopwatch* clock = nullptr,
                      double time_limit_s = std::numeric_limits<double>::infinity(),
                      int min_bound = 0,
                      int conflict_horizon = std::numeric_limits<int>::max());

  std::int64_t expansions() const { return expansions_; }

 private:
  struct Node {
    Cell cell;
    int t;
    int f;
    int conflicts;
    int parent;
    bool finish;   // the robot rests at the goal from t
    bool visited;  // the path has met the visit requirement (or there is none)
    bool closed;   // expanded, or replaced by an earlier-t node of the same merged state
  };
  struct FocalItem {
    int conflicts, f, t, node;
  };
  void open_node(int id);
  void push_focal(int id);
  // The cells a robot at `cell` may go to next, in the order's generation order; returns how many.
  int successors(Cell cell, std::array<Cell, 4>& nb, std::array<Cell, 5>& out) const;

  const Grid& grid_;
  const DistanceTable& dist_;
  FocalOrder order_;
  std::vector<Node> nodes_;
  std::vector<FocalItem> focal_;
  std::vector<std::vector<int>> buckets_;  // open node ids by f (closed ones skipped lazily)
  std::vector<int> open_count_;            // open nodes by f
  StateIndex index_;
  std::vector<int> banned_from_;  // per cell: the time from which from_time forbids it
  // Per cell, the constraint times: vertex and range (at the cell, as [lo, hi]; a vertex
  // constraint is [t, t]) and edge (leaving it, with the target).
  std::vector<std::vector<std::pair<int, int>>> vertex_times_;
  std::vector<std::vector<std::pair<Cell, int>>> edges_from_;
  std::vector<Cell> constrained_cells_;
  int bound_ = 0;  // max(floor(w * f_min), min_bound): FOCAL holds the open nodes with f <= it
  std::int64_t expansions_ = 0;
};

}  // namespace m2m
