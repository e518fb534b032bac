#pragma once
// The first `w + 1` ticks of a windowed plan (valid_for = w), as a full plan the independent
// validator (mapf/plan_validation.hpp) can check: one path per robot from its start, every step
// a wait or a move to a neighbour, no vertex or swap conflict up to time w.
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "mapf/plan_validation.hpp"

namespace m2m::test {

inline std::string validate_window(const Grid& grid, const std::vector<Cell>& starts,
                                   const std::vector<Path>& paths, int w) {
  std::vector<Path> cut;
  std::vector<Cell> ends;
  for (const Path& p : paths) {
    cut.emplace_back(p.begin(), p.begin() + std::min<std::ptrdiff_t>(
                                                static_cast<std::ptrdiff_t>(p.size()), w + 1));
    ends.push_back(cut.back().back());
  }
  return validate_plan(grid, starts, ends, cut, w);
}

}  // namespace m2m::test
