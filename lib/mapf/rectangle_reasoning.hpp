#pragma once
// Rectangle reasoning for CBS-style searches on 4-neighbour grids (Li, Harabor, Stuckey, Ma &
// Koenig, "Symmetry-breaking constraints for grid-based multi-agent path finding", AAAI 2019; Li
// et al., "Pairwise symmetry reasoning for multi-agent path finding search", AIJ 2021, §4). Two
// robots whose shortest paths cross a rectangle of the grid at right angles, arriving at its
// corner at the same time, collide at every crossing cell of their many equally short paths;
// CBS resolves that one vertex at a time, a number of nodes that grows with the rectangle's area.
// One split on barrier constraints on the rectangle's far sides resolves them all.
//
// In a frame where both robots move right (+i) and up (+j), take the rectangle R = [i0, i1] x
// [j0, j1] around the conflict cell v (0, 0) at time t, let tau(i, j) = t + i + j, and let D_k be
// robot k's distance from its start (where every plan has it at time 0). Robot P crosses R
// upwards, robot Q rightwards:
//   P not at (i, j1) at tau(i, j1) for i0 <= i <= i1  |
//   Q not at (i1, j) at tau(i1, j) for j0 <= j <= j1.
// Why no solution is lost, when
//   (a) D_P(c) = D_Q(c) = tau(c) at every passable cell c of R;
//   (b) P's shortest paths enter R only through its bottom row j0 (no passable neighbour o
//       outside R of a cell e of R above j0 has D_P(o) = D_P(e) - 1, and P's start is not in R
//       above j0), and Q's only through its left column i0 (the same with columns):
// if both constraints were broken, P is at some (i, j1) at time D_P of it, so it got there on a
// shortest path, on which it is at each cell c at time D_P(c); the last part of it inside R
// starts on row j0 by (b) and climbs monotonically (by (a), each step inside R adds one to tau)
// to row j1. Likewise Q's last part inside R runs from column i0 to column i1. A 4-connected
// bottom-to-top path and a left-to-right path of one rectangle share a cell c, with or without
// obstacles, and both robots are at c at tau(c): a vertex collision. The current paths break both
// constraints (the split must make progress).
//
// Departures from the papers (docs/ECBS.md): the papers' RM rectangles take the robots' start
// and goal "candidates" from MDD singletons, an argument over a robot's shortest paths only; ECBS
// replans robots with longer paths, so this version keeps the AAAI 2019 setting (distances from
// the real starts, time 0), checked cell by cell on the grid's distances rather than assumed from
// Manhattan geometry, which makes it sound next to walls and obstacles. It applies while both
// robots are still on a shortest path from their start at the conflict. No cardinal/semi/non
// classification: the largest rectangle that passes the checks is taken (the papers' tie-break).
// Full-horizon searches only (the argument needs collision-freedom inside R at every time).
#include <optional>
#include <utility>
#include <vector>

#include "grid/distance_table.hpp"
#include "grid/grid.hpp"
#include "mapf/planner.hpp"

namespace m2m {

// `agent` may not be at the k-th cell of the straight run first .. last (one row or one column)
// at time t + k.
struct BarrierConstraint {
  int agent = -1;
  Cell first = kNoCell, last = kNoCell;
  int t = 0;
};

// The barrier's (cell, time) pairs on passable cells, appended to `out`.
void append_barrier_cells(const Grid& grid, const BarrierConstraint& barrier,
                          std::vector<std::pair<Cell, int>>& out);

class RectangleReasoning {
 public:
  RectangleReasoning(const Grid& grid, const DistanceTable& dist);

  // The rectangle split of a vertex conflict of robots a and b (starts sa, sb; paths pa, pb) at
  // cell v at time t: the barrier on the robot crossing upwards, then the one on the robot
  // crossing rightwards. Empty when no rectangle of two cells or more passes the checks above.
  std::optional<std::pair<BarrierConstraint, BarrierConstraint>> split(int a, Cell sa,
                                                                       const Path& pa, int b,
                                                                       Cell sb, const Path& pb,
                                                                       Cell v, int t) const;

 private:
  const Grid& grid_;
  const DistanceTable& dist_;
};

}  // namespace m2m
