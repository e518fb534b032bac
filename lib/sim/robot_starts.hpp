#pragma once
// Where robots start (and park when idle): distinct cells drawn uniformly from the home cells
// ('r', DESIGN.md §1). A fleet larger than the map's home cells (the 500-robot load test on
// 125x150, which has 279 homes) parks the rest on distinct free travel cells ('.') drawn
// uniformly; those cells are then the extra robots' homes. Drawing the homes first keeps every
// run with robots <= homes exactly as before.
#include <vector>

#include "grid/grid.hpp"
#include "util/rng.hpp"

namespace m2m {

// The most robots a map can start: its home cells plus its free travel cells.
int robot_capacity(const Grid& grid);

// `count` distinct start cells; throws std::invalid_argument when count > robot_capacity(grid).
std::vector<Cell> draw_robot_starts(const Grid& grid, int count, Rng& rng);

}  // namespace m2m
