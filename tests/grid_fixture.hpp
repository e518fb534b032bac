#pragma once
// Tiny hand-made grids for tests, written as rows of map characters.
#include <string>
#include <vector>

#include "grid/grid.hpp"

namespace m2m::test {

inline Grid grid_from_rows(const std::vector<std::string>& rows, const std::string& name = "test") {
  Grid g;
  g.name = name;
  g.height = static_cast<int>(rows.size());
  g.width = static_cast<int>(rows.front().size());
  for (const auto& r : rows)
    for (const char ch : r) g.cells.push_back(static_cast<CellKind>(ch));
  finalize_grid(g);
  return g;
}

}  // namespace m2m::test
