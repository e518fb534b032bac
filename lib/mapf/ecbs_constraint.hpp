#pragma once
// The constraints of ECBS's constraint tree (mapf/ecbs.hpp): the one a split adds to a child,
// which robots' current paths break it (they are replanned), and what it asks of one robot's
// low-level search (mapf/focal_space_time_search.hpp).
#include <limits>
#include <vector>

#include "grid/grid.hpp"
#include "mapf/focal_space_time_search.hpp"
#include "mapf/planner.hpp"

namespace m2m {

// kFinishAfter: the agent's rest at its goal `to` begins after t; kFinishBy: it begins at or
// before t, so no other robot may be at `to` at any time >= t (a constraint on every robot);
// kRange: the agent is not at `to` at any time in [t, t_end] (corridor reasoning); kEnterAfter:
// the agent is at the junction `to` at some time >= t; kEnterBy: it is not at `to` from t on,
// and robot `other` not from t - 1 on (aisle reasoning); kBarrier: the agent is not at the k-th
// cell of the straight run from .. to at time t + k (rectangle reasoning).
struct EcbsConstraint {
  enum class Kind {
    kVertex,
    kEdge,
    kFinishAfter,
    kFinishBy,
    kRange,
    kEnterAfter,
    kEnterBy,
    kBarrier,
    kNone
  };
  Kind kind = Kind::kVertex;  // kNone: a bypass
  int agent = -1;
  Cell from = -1, to = -1;  // kEdge: from -> to; kBarrier: the run; the others: `to` is the cell
  int t = 0;
  int t_end = 0;   // kRange only
  int other = -1;  // kEnterBy only
};

// The robots whose path in `paths` breaks `c`. In windowed mode (`window` below the int maximum)
// only times up to the window count for kFinishBy's ban on the goal.
std::vector<int> ecbs_violators(const EcbsConstraint& c, const std::vector<const Path*>& paths,
                                int window = std::numeric_limits<int>::max());

// Adds what `c` asks of robot `a` to `out`. In windowed mode the goal of a robot that finishes
// by t is forbidden to the others only up to the window: a robot may pass a resting robot's goal
// after it, as it may pass the robot itself.
void add_ecbs_constraint(AgentConstraints& out, int a, const EcbsConstraint& c, const Grid& grid,
                         int window = std::numeric_limits<int>::max());

}  // namespace m2m
