#pragma once
// Tiny random MAPF instances and their optimal sum of costs, for the planners' tests.
//
// The optimal sum of costs of a tiny MAPF instance by Dijkstra over joint states, an oracle for
// the planners' tests (ECBS with w = 1 must match it; no planner may beat it). Conventions of
// mapf/planner.hpp: a robot's cost is the time of its last arrival at its goal, after which it
// rests there forever. A joint state is every robot's cell and whether it has begun its final
// rest (then it never moves again); a step moves the resting robots nowhere and every other
// robot to a neighbour or nowhere, without vertex or swap conflicts, and costs one per robot
// not resting; a robot on its goal may begin its rest at no cost. 3 robots on 12 cells is about
// 14,000 states.
#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <queue>
#include <string>
#include <unordered_map>
#include <vector>

#include "grid/grid.hpp"
#include "grid_fixture.hpp"
#include "util/rng.hpp"

namespace m2m::test {

struct TinyInstance {
  Grid grid;
  std::vector<Cell> starts, goals;  // empty when the grid has too few passable cells
};

// An h x w grid, each cell an obstacle with probability 0.2, and `agents` robots with distinct
// starts and distinct goals on passable cells, drawn from `rng`.
inline TinyInstance random_tiny_instance(Rng& rng, int agents, int h, int w) {
  std::vector<std::string> rows(static_cast<std::size_t>(h), std::string(w, '.'));
  for (auto& row : rows)
    for (char& ch : row)
      if (uniform_real(rng) < 0.2) ch = '@';
  TinyInstance out{grid_from_rows(rows), {}, {}};
  std::vector<Cell> free;
  for (Cell c = 0; c < out.grid.size(); ++c)
    if (out.grid.passable(c)) free.push_back(c);
  if (static_cast<int>(free.size()) < agents + 1) return out;
  for (auto* v : {&out.starts, &out.goals})
    while (static_cast<int>(v->size()) < agents) {
      const Cell c = free[static_cast<std::size_t>(
          uniform_int(rng, 0, static_cast<std::int64_t>(free.size()) - 1))];
      if (std::find(v->begin(), v->end(), c) == v->end()) v->push_back(c);
    }
  return out;
}

// -1 when the goals cannot be reached.
inline long long optimal_soc(const Grid& grid, const std::vector<Cell>& starts,
                             const std::vector<Cell>& goals) {
  const std::size_t n = starts.size();
  const auto cells = static_cast<std::uint64_t>(grid.size());
  struct State {
    std::vector<Cell> at;
    std::uint32_t resting;
  };
  const auto encode = [&](const State& s) {
    std::uint64_t k = s.resting;
    for (const Cell c : s.at) k = k * cells + static_cast<std::uint64_t>(c);
    return k;
  };
  std::unordered_map<std::uint64_t, long long> best;
  using Item = std::pair<long long, std::uint64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  std::unordered_map<std::uint64_t, State> states;
  const auto relax = [&](const State& s, long long d) {
    const std::uint64_t k = encode(s);
    const auto it = best.find(k);
    if (it != best.end() && it->second <= d) return;
    best[k] = d;
    states[k] = s;
    queue.emplace(d, k);
  };
  relax({starts, 0}, 0);
  const std::uint32_t all = (std::uint32_t{1} << n) - 1;
  while (!queue.empty()) {
    const auto [d, k] = queue.top();
    queue.pop();
    if (best[k] != d) continue;
    const State s = states[k];
    if (s.resting == all) return d;
    for (std::size_t i = 0; i < n; ++i)  // begin a rest
      if (!(s.resting >> i & 1U) && s.at[i] == goals[i]) relax({s.at, s.resting | 1U << i}, d);
    // Every joint move of the robots not resting.
    std::vector<std::vector<Cell>> options(n);
    long long moving = 0;
    for (std::size_t i = 0; i < n; ++i) {
      options[i].push_back(s.at[i]);
      if (s.resting >> i & 1U) continue;
      ++moving;
      std::array<Cell, 4> nb;
      const int m = grid.neighbors(s.at[i], nb);
      options[i].insert(options[i].end(), nb.begin(), nb.begin() + m);
    }
    std::vector<std::size_t> pick(n, 0);
    while (true) {
      State next{std::vector<Cell>(n), s.resting};
      for (std::size_t i = 0; i < n; ++i) next.at[i] = options[i][pick[i]];
      bool ok = true;
      for (std::size_t i = 0; i < n && ok; ++i)
        for (std::size_t j = i + 1; j < n && ok; ++j)
          ok = next.at[i] != next.at[j] && !(next.at[i] == s.at[j] && next.at[j] == s.at[i]);
      if (ok) relax(next, d + moving);
      std::size_t i = 0;
      while (i < n && ++pick[i] == options[i].size()) pick[i++] = 0;
      if (i == n) break;
    }
  }
  return -1;
}

}  // namespace m2m::test
