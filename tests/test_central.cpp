// CENTRAL (lib/alloc/central): one Hungarian assignment of idle robots to converted tasks,
// checked against brute-force optimal matchings on tiny instances.
#include <algorithm>
#include <catch2/catch.hpp>
#include <memory>
#include <numeric>
#include <set>

#include "alloc/central.hpp"
#include "alloc/one_to_one.hpp"
#include "util/rng.hpp"

namespace {

// Best total cost of matching min(#idle, #tasks) pairs, by enumeration.
int brute_force(const std::vector<m2m::Cell>& robots, const m2m::OneToOneProblem& one) {
  const auto& dist = *one.dist;
  const std::size_t n = robots.size(), m = one.tasks.size();
  std::vector<int> perm(std::max(n, m));
  std::iota(perm.begin(), perm.end(), 0);
  int best = std::numeric_limits<int>::max();
  do {
    int sum = 0;
    for (std::size_t k = 0; k < std::min(n, m); ++k) {
      const std::size_t r = n <= m ? k : static_cast<std::size_t>(perm[k]);
      const std::size_t t = n <= m ? static_cast<std::size_t>(perm[k]) : k;
      const auto& task = one.tasks[t];
      sum += dist(robots[r], task.start) + dist(task.start, task.destination);
    }
    best = std::min(best, sum);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

}  // namespace

TEST_CASE("central: a hand-checked matching", "[central]") {
  m2m::Grid grid;
  grid.height = 1;
  grid.width = 11;
  grid.cells.assign(11, m2m::CellKind::Free);
  m2m::finalize_grid(grid);
  const m2m::DistanceTable dist(grid);
  m2m::AllocationProblem p;
  p.grid = &grid;
  p.dist = &dist;
  p.beta = 1;
  p.robots = {{0, m2m::kNoTask, 0, 0}, {10, m2m::kNoTask, 10, 0}, {5, 4, 6, 1}};
  p.cell_sets = {{1}, {2}, {9}, {8}, {4}, {7}};
  p.tasks = {{0, m2m::TaskType::Inbound, 0, 0, 0, 1},   // 1 -> 2
             {1, m2m::TaskType::Inbound, 0, 0, 2, 3},   // 9 -> 8
             {2, m2m::TaskType::Inbound, 0, 0, 4, 5}};  // 4 -> 7
  const m2m::Allocation a = m2m::allocate_central(p);
  CHECK(m2m::check_allocation(p, a) == "");
  // Robot 0 takes 1 -> 2 (2), robot 1 takes 9 -> 8 (2); robot 2 is committed.
  CHECK(a.sequences == std::vector<std::vector<m2m::Assignment>>{{{0, 1, 2}}, {{1, 9, 8}}, {}});
}

TEST_CASE("central equals the brute-force optimal matching on tiny instances", "[central]") {
  m2m::Rng rng(5);
  m2m::Grid grid;
  grid.height = 4;
  grid.width = 6;
  grid.cells.assign(24, m2m::CellKind::Free);
  grid.cells[8] = grid.cells[15] = m2m::CellKind::Obstacle;
  m2m::finalize_grid(grid);
  const m2m::DistanceTable dist(grid);
  std::vector<m2m::Cell> cells;
  for (m2m::Cell c = 0; c < 24; ++c)
    if (grid.passable(c)) cells.push_back(c);
  auto pick = [&] {
    return cells[static_cast<std::size_t>(
        m2m::uniform_int(rng, 0, static_cast<std::int64_t>(cells.size()) - 1))];
  };
  for (int instance = 0; instance < 150; ++instance) {
    m2m::AllocationProblem p;
    p.grid = &grid;
    p.dist = &dist;
    p.beta = 1;
    const int robots = static_cast<int>(m2m::uniform_int(rng, 1, 5));
    const int tasks = static_cast<int>(m2m::uniform_int(rng, 1, 5));
    std::vector<m2m::Cell> idle_cells;
    for (int r = 0; r < robots; ++r) {
      const m2m::Cell c = pick();
      if (m2m::uniform_real(rng) < 0.25) {
        p.robots.push_back({c, 100 + r, pick(), 3});
      } else {
        p.robots.push_back({c, m2m::kNoTask, c, 0});
        idle_cells.push_back(c);
      }
    }
    for (int n = 0; n < tasks; ++n) {
      std::set<m2m::Cell> s{pick(), pick()}, d{pick(), pick()};
      p.cell_sets.emplace_back(s.begin(), s.end());
      p.cell_sets.emplace_back(d.begin(), d.end());
      p.tasks.push_back({n, m2m::TaskType::Outbound, 0, 0, 2 * n, 2 * n + 1});
    }
    INFO("instance " << instance);
    const m2m::Allocation a = m2m::allocate_central(p);
    REQUIRE(m2m::check_allocation(p, a) == "");
    const m2m::OneToOneProblem one = m2m::convert_one_to_one(p);
    int cost = 0, served = 0;
    for (std::size_t r = 0; r < p.robots.size(); ++r) {
      const auto& seq = a.sequences[r];
      REQUIRE(seq.size() <= (p.robots[r].committed_task == m2m::kNoTask ? 1u : 0u));
      for (const auto& x : seq) {
        // Every task served is a converted one, at its converted cells.
        const auto it = std::find_if(one.tasks.begin(), one.tasks.end(),
                                     [&](const auto& t) { return t.id == x.task; });
        REQUIRE(it != one.tasks.end());
        CHECK(it->start == x.start);
        CHECK(it->destination == x.destination);
        cost += dist(p.robots[r].cell, x.start) + dist(x.start, x.destination);
        ++served;
      }
    }
    CHECK(served == static_cast<int>(std::min(idle_cells.size(), one.tasks.size())));
    if (!idle_cells.empty() && !one.tasks.empty()) CHECK(cost == brute_force(idle_cells, one));
  }
}
