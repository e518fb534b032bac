#pragma once
// The simulator validates every executed tick (DESIGN.md §2): every move goes to an adjacent
// passable cell or waits, no two robots share a cell (vertex conflict), no two robots swap cells
// (edge conflict). A violation is a hard error, never a statistic.
#include <string>
#include <vector>

#include "grid/grid.hpp"

namespace m2m {

// "" if the step from `before` to `after` (cells per robot) is legal, else the first violation.
std::string validate_tick(const Grid& grid, const std::vector<Cell>& before,
                          const std::vector<Cell>& after);

}  // namespace m2m
