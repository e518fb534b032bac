#include "sim/tick_validation.hpp"

#include <unordered_map>

namespace m2m {

std::string validate_tick(const Grid& grid, const std::vector<Cell>& before,
                          const std::vector<Cell>& after) {
  auto where = [&](Cell c) {
    return "(" + std::to_string(grid.row(c)) + "," + std::to_string(grid.col(c)) + ")";
  };
  if (before.size() != after.size()) return "robot count changed";
  std::unordered_map<Cell, std::size_t> at_before, at_after;
  for (std::size_t i = 0; i < before.size(); ++i) at_before[before[i]] = i;
  for (std::size_t i = 0; i < after.size(); ++i) {
    const Cell a = before[i], b = after[i];
    if (b < 0 || b >= grid.size() || !grid.passable(b))
      return "robot " + std::to_string(i) + " moved onto a blocked cell " + where(b);
    if (a != b && !grid.adjacent(a, b))
      return "robot " + std::to_string(i) + " jumped from " + where(a) + " to " + where(b);
    const auto [it, fresh] = at_after.emplace(b, i);
    if (!fresh)
      return "vertex conflict: robots " + std::to_string(it->second) + " and " + std::to_string(i) +
             " at " + where(b);
    if (a != b) {
      const auto other = at_before.find(b);
      if (other != at_before.end() && after[other->second] == a)
        return "edge conflict: robots " + std::to_string(other->second) + " and " +
               std::to_string(i) + " swap " + where(a) + " and " + where(b);
    }
  }
  return "";
}

}  // namespace m2m
