#include "mapf/dead_end_aisles.hpp"

#include <array>

namespace m2m {

namespace {

// The time of p's last move from `junction` to `entrance` (its final entry into the aisle), or
// -1 if it has none.
int final_entry(const Path& p, Cell junction, Cell entrance) {
  for (std::size_t i = p.size(); i-- > 1;)
    if (p[i] == entrance && p[i - 1] == junction) return static_cast<int>(i);
  return -1;
}

}  // namespace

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

std::optional<AisleOrderSplit> DeadEndAisles::order_split(int a, Cell start_a, Cell goal_a,
                                                          const Path& path_a, int b, Cell start_b,
                                                          Cell goal_b, const Path& path_b) const {
  const int k = aisle_of(goal_a);
  if (k < 0 || aisle_of(goal_b) != k || aisle_of(start_a) == k || aisle_of(start_b) == k)
    return std::nullopt;
  const bool a_shallower = depth(goal_a) < depth(goal_b);
  const Aisle& at = aisle(k);
  const int ta = final_entry(path_a, at.junction, at.entrance);
  const int tb = final_entry(path_b, at.junction, at.entrance);
  const int tx = a_shallower ? ta : tb, ty = a_shallower ? tb : ta;
  if (tx < 1 || ty < 1 || tx > ty) return std::nullopt;  // y already enters first
  return AisleOrderSplit{a_shallower ? a : b, a_shallower ? b : a, at.junction, ty};
}

}  // namespace m2m
