#pragma once
// What `m2m map NAME|FILE` prints (issue 2): a first look at a warehouse before running anything
// on it. The grid's roles and reachability are what every simulation needs (DESIGN.md §1).
#include <string>

#include "grid/grid.hpp"

namespace m2m {

// The map's name and size, the count of each cell role, whether every storage, station and home
// cell is reachable from every other ("yes", or "no" with the first endpoint that is not), and an
// ASCII picture (the grid rows).
std::string describe_map(const Grid& grid);

// The grid rows alone, exactly as in the paper's format (`m2m map --grid`), each row followed by
// a newline.
std::string grid_text(const Grid& grid);

}  // namespace m2m
