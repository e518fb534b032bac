#pragma once
// An independent check of a joint plan (DESIGN.md §2: "check before you trust"), written apart
// from the planners so that a planner bug cannot hide in a shared helper. Conventions of
// planner.hpp: path[t] is the robot's cell at time t; after its path ends a robot stays at its last
// cell. Also the two standard MAPF objectives.
#include <string>
#include <vector>

#include "grid/grid.hpp"
#include "mapf/planner.hpp"

namespace m2m {

// Checks, up to time `horizon` (at least the longest path): one non-empty path per robot, path[0]
// = start, last cell = goal, every step a wait or a move to an adjacent passable cell, no two
// robots on one cell at one time (vertex conflict), no two robots swapping cells (edge conflict),
// robots resting at their last cell after their path ends. Returns "" when valid, else a
// description of the first violation ("robots 0 and 2 both at (3,4) at t=5"; cells as (row,col)).
std::string validate_plan(const Grid& grid, const std::vector<Cell>& starts,
                          const std::vector<Cell>& goals, const std::vector<Path>& paths,
                          int horizon);

// The time a robot last arrives at its final cell and stays: path length - 1 minus the trailing
// waits at the end.
int path_cost(const Path& path);
// Sum of path_cost over robots.
long long sum_of_costs(const std::vector<Path>& paths);
// Max path_cost over robots (0 for no robots).
int makespan(const std::vector<Path>& paths);
// Whether the robot of `path` is at cell c at some time in [lo, hi] (it rests at its last cell
// after the path ends).
bool visits(const Path& path, Cell c, int lo, int hi);

}  // namespace m2m
