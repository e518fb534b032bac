#include "mapf/plan_validation.hpp"

#include <algorithm>
#include <unordered_map>

#include "util/str_cat.hpp"

namespace m2m {

namespace {

std::string num(long long v) { return std::to_string(v); }

std::string cell_name(const Grid& grid, Cell c) {
  return cat("(", num(grid.row(c)), ",", num(grid.col(c)), ")");
}

Cell at_time(const Path& path, int t) {
  return path[static_cast<std::size_t>(std::min<int>(t, static_cast<int>(path.size()) - 1))];
}

std::string robot(std::size_t i) { return cat("robot ", num(static_cast<long long>(i))); }

}  // namespace

std::string validate_plan(const Grid& grid, const std::vector<Cell>& starts,
                          const std::vector<Cell>& goals, const std::vector<Path>& paths,
                          int horizon) {
  const std::size_t n = starts.size();
  if (goals.size() != n || paths.size() != n)
    return std::to_string(n) + " starts, " + std::to_string(goals.size()) + " goals and " +
           std::to_string(paths.size()) + " paths";
  int longest = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Path& p = paths[i];
    if (p.empty()) return robot(i) + " has an empty path";
    if (p.front() != starts[i])
      return robot(i) + " starts at " + cell_name(grid, p.front()) + ", not at its start " +
             cell_name(grid, starts[i]);
    if (p.back() != goals[i])
      return robot(i) + " ends at " + cell_name(grid, p.back()) + ", not at its goal " +
             cell_name(grid, goals[i]);
    for (std::size_t t = 0; t < p.size(); ++t) {
      if (p[t] < 0 || p[t] >= grid.size() || !grid.passable(p[t]))
        return robot(i) + " at t=" + std::to_string(t) + " is on a blocked or invalid cell " +
               std::to_string(p[t]);
      if (t > 0 && p[t] != p[t - 1] && !grid.adjacent(p[t], p[t - 1]))
        return robot(i) + " jumps from " + cell_name(grid, p[t - 1]) + " to " +
               cell_name(grid, p[t]) + " at t=" + std::to_string(t);
    }
    longest = std::max(longest, static_cast<int>(p.size()) - 1);
  }
  const int end = std::max(horizon, longest);
  // Who is where at t, and at t-1 (cell -> robot).
  std::unordered_map<Cell, std::size_t> now, before;
  for (int t = 0; t <= end; ++t) {
    now.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const Cell c = at_time(paths[i], t);
      const auto [it, fresh] = now.emplace(c, i);
      if (!fresh)
        return robot(it->second) + " and " + robot(i) + " both at " + cell_name(grid, c) +
               " at t=" + std::to_string(t);
    }
    if (t > 0) {
      for (std::size_t i = 0; i < n; ++i) {
        const Cell from = at_time(paths[i], t - 1), to = at_time(paths[i], t);
        if (from == to) continue;
        // Robot j was at `to` at t-1 and is at `from` at t: a swap.
        const auto it = before.find(to);
        if (it != before.end() && it->second != i && at_time(paths[it->second], t) == from)
          return robot(std::min(i, it->second)) + " and " + robot(std::max(i, it->second)) +
                 " swap " + cell_name(grid, from) + " and " + cell_name(grid, to) +
                 " at t=" + std::to_string(t - 1) + ".." + std::to_string(t);
      }
    }
    std::swap(now, before);
  }
  return "";
}

int path_cost(const Path& path) {
  int t = static_cast<int>(path.size()) - 1;
  while (t > 0 && path[static_cast<std::size_t>(t - 1)] == path.back()) --t;
  return std::max(t, 0);
}

bool visits(const Path& path, Cell c, int lo, int hi) {
  const int end = static_cast<int>(path.size()) - 1;
  for (int t = std::max(lo, 0); t <= std::min(hi, end); ++t)
    if (path[static_cast<std::size_t>(t)] == c) return true;
  return hi > end && path.back() == c;
}

long long sum_of_costs(const std::vector<Path>& paths) {
  long long s = 0;
  for (const Path& p : paths) s += path_cost(p);
  return s;
}

int makespan(const std::vector<Path>& paths) {
  int m = 0;
  for (const Path& p : paths) m = std::max(m, path_cost(p));
  return m;
}

}  // namespace m2m
