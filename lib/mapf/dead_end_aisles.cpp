#include "mapf/dead_end_aisles.hpp"

#include <array>

namespace m2m {

DeadEndAisles::DeadEndAisles(const Grid& grid)
    : aisle_(static_cast<std::size_t>(grid.size()), -1),
      depth_(static_cast<std::size_t>(grid.size()), 0) {
  std::array<Cell, 4> nb;
  std::vector<Cell> chain;
  for (Cell d = 0; d < grid.size(); ++d) {
    if (!grid.passable(d) || grid.neighbors(d, nb) != 1) continue;
    chain.assign(1, d);
    Cell prev = d, cur = nb[0];
    int degree = grid.neighbors(cur, nb);
    while (degree == 2) {
      chain.push_back(cur);
      const Cell next = nb[0] == prev ? nb[1] : nb[0];
      prev = cur;
      cur = next;
      degree = grid.neighbors(cur, nb);
    }
    if (degree == 1) continue;  // a path with two dead ends: no junction
    const int k = static_cast<int>(aisles_.size());
    aisles_.push_back({cur, chain.back()});
    const int length = static_cast<int>(chain.size());
    for (int i = 0; i < length; ++i) {
      const auto c = static_cast<std::size_t>(chain[static_cast<std::size_t>(i)]);
      aisle_[c] = k;
      depth_[c] = length - i;  // chain[0] is the dead end
    }
  }
}

}  // namespace m2m
