#include "sim/goals.hpp"

#include <unordered_set>

namespace m2m {

namespace {

Cell nearest_free(const Grid& grid, Cell from, const std::unordered_set<Cell>& taken) {
  std::vector<char> seen(static_cast<std::size_t>(grid.size()), 0);
  std::vector<Cell> queue{from};
  seen[static_cast<std::size_t>(from)] = 1;
  std::array<Cell, 4> nb;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell c = queue[head];
    if (!taken.count(c)) return c;
    const int k = grid.neighbors(c, nb);
    for (int i = 0; i < k; ++i) {
      if (seen[static_cast<std::size_t>(nb[i])]) continue;
      seen[static_cast<std::size_t>(nb[i])] = 1;
      queue.push_back(nb[i]);
    }
  }
  return from;  // every reachable cell is a goal: more robots than cells; PBS will fail
}

}  // namespace

std::vector<Cell> assign_goals(const Grid& grid, const std::vector<GoalRequest>& robots) {
  std::vector<Cell> goals(robots.size(), kNoCell);
  std::unordered_set<Cell> taken;
  for (std::size_t i = 0; i < robots.size(); ++i)
    if (robots[i].task_goal != kNoCell) {
      goals[i] = robots[i].task_goal;
      taken.insert(goals[i]);
    }
  // Idle robots stay where they are if they can, before any robot is moved elsewhere.
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (goals[i] != kNoCell || robots[i].send_home || taken.count(robots[i].cell)) continue;
    goals[i] = robots[i].cell;
    taken.insert(goals[i]);
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (goals[i] != kNoCell) continue;
    const GoalRequest& r = robots[i];
    Cell g = r.home;
    if (taken.count(g)) g = nearest_free(grid, r.cell, taken);
    goals[i] = g;
    taken.insert(g);
  }
  return goals;
}

}  // namespace m2m
