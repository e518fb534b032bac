// The candidate bound of m2m / m2m-wsku (alloc/candidate_bound.hpp, `candidates: k`): the kept
// cells equal the literal rule on random instances, a bound no set reaches changes nothing, and a
// bounded allocation is an allocation of the full problem.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <map>

#include "alloc/candidate_bound.hpp"
#include "alloc/m2m_allocator.hpp"
#include "m2m_reference.hpp"

using namespace m2m;

namespace {

// The `need` cells of `cells` with least (min over `others` of d, cell), increasing; all of
// `cells` when there are no more than `need`.
std::vector<Cell> literal_nearest(const DistanceTable& dist, const std::vector<Cell>& cells,
                                  const std::vector<Cell>& others, std::size_t need) {
  if (cells.size() <= need) return cells;
  std::vector<std::pair<int, Cell>> ranked;
  for (const Cell c : cells) {
    int best = std::numeric_limits<int>::max();
    for (const Cell o : others) best = std::min(best, dist(c, o));
    ranked.emplace_back(best, c);
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<Cell> out;
  for (std::size_t i = 0; i < need; ++i) out.push_back(ranked[i].second);
  std::sort(out.begin(), out.end());
  return out;
}

test::RandomInstanceShape wide_sets() {
  test::RandomInstanceShape shape;
  shape.max_set_size = 14;
  shape.max_tasks = 14;
  return shape;
}

}  // namespace

TEST_CASE("candidate bound: each group keeps the g + k - 1 cells nearest to the other end",
          "[m2m][candidates]") {
  Rng instances(2301);
  int bounded_sets = 0;
  for (int n = 0; n < 200; ++n) {
    const test::RandomInstance in = test::random_instance(instances, wide_sets());
    const AllocationProblem& p = in.problem;
    std::map<std::pair<int, int>, std::size_t> group;
    for (const FreeTaskView& t : p.tasks) ++group[{t.start_set, t.destination_set}];
    for (const int k : {1, 2, 3, 5}) {
      const AllocationProblem b = bound_candidates(p, k);
      REQUIRE(b.robots.size() == p.robots.size());
      REQUIRE(b.tasks.size() == p.tasks.size());
      for (std::size_t i = 0; i < p.tasks.size(); ++i) {
        const FreeTaskView& t = p.tasks[i];
        const auto& s = p.cell_sets[static_cast<std::size_t>(t.start_set)];
        const auto& d = p.cell_sets[static_cast<std::size_t>(t.destination_set)];
        const std::size_t need = group[{t.start_set, t.destination_set}] + k - 1;
        std::vector<Cell> want_s = s, want_d = d;
        if (!s.empty() && !d.empty()) {
          want_s = literal_nearest(*p.dist, s, d, need);
          want_d = literal_nearest(*p.dist, d, want_s, need);
        }
        INFO("instance " << n << ", k " << k << ", task " << i);
        REQUIRE(b.tasks[i].id == t.id);
        CHECK(b.cell_sets[static_cast<std::size_t>(b.tasks[i].start_set)] == want_s);
        CHECK(b.cell_sets[static_cast<std::size_t>(b.tasks[i].destination_set)] == want_d);
        bounded_sets += (want_s.size() < s.size()) + (want_d.size() < d.size());
      }
    }
  }
  CHECK(bounded_sets > 500);  // the rule cut sets, not only copied them
}

TEST_CASE("candidate bound: a bound no set reaches gives the paper's allocation",
          "[m2m][candidates]") {
  Rng instances(2302);
  for (int n = 0; n < 60; ++n) {
    const test::RandomInstance in = test::random_instance(instances, wide_sets());
    M2mParams full;
    full.beta = in.problem.beta;
    M2mParams bounded = full;
    bounded.candidates = 1000;
    const Budget budget{30, 1e9};
    Rng a(n), b(n);
    INFO("instance " << n);
    CHECK(allocate_m2m(in.problem, bounded, budget, b).sequences ==
          allocate_m2m(in.problem, full, budget, a).sequences);
  }
}

TEST_CASE("candidate bound: bounded allocations are allocations of the full problem",
          "[m2m][candidates]") {
  Rng instances(2303);
  for (int n = 0; n < 120; ++n) {
    const test::RandomInstance in = test::random_instance(instances, wide_sets());
    for (const bool wsku : {false, true}) {
      for (const bool incremental : {false, true}) {
        M2mParams params;
        params.beta = in.problem.beta;
        params.wsku = wsku;
        params.candidates = 1 + n % 3;
        Rng rng(n);
        PreviousAllocation previous;
        for (int call = 0; call < 2; ++call) {
          const Allocation a = allocate_m2m(in.problem, params, Budget{20, 1e9}, rng,
                                            incremental ? &previous : nullptr);
          INFO("instance " << n << ", wsku " << wsku << ", incremental " << incremental);
          CHECK(check_allocation(in.problem, a) == "");
        }
      }
    }
  }
}
