// A_initial (paper §IV-A): hand-checked cases and the literal reference as the oracle.
#include <catch2/catch.hpp>

#include "alloc/m2m_greedy.hpp"
#include "m2m_reference.hpp"

namespace m2m {
namespace {

// A 1 x width corridor of free cells: d(a, b) = |a - b|.
struct Corridor {
  Grid grid;
  std::unique_ptr<DistanceTable> dist;
  explicit Corridor(int width) {
    grid.height = 1;
    grid.width = width;
    grid.cells.assign(static_cast<std::size_t>(width), CellKind::Free);
    finalize_grid(grid);
    dist = std::make_unique<DistanceTable>(grid);
  }
  AllocationProblem problem(int beta) const {
    AllocationProblem p;
    p.grid = &grid;
    p.dist = dist.get();
    p.beta = beta;
    return p;
  }
};

RobotView idle_at(Cell c) { return {c, kNoTask, c, 0}; }

FreeTaskView task(int id, int start_set, int destination_set) {
  FreeTaskView t;
  t.id = id;
  t.start_set = start_set;
  t.destination_set = destination_set;
  return t;
}

}  // namespace

TEST_CASE("A_initial commits the globally cheapest quadruple first", "[m2m]") {
  const Corridor c(10);
  for (const int beta : {1, 2}) {
    AllocationProblem p = c.problem(beta);
    p.robots = {idle_at(0), idle_at(9)};
    p.cell_sets = {{2}, {7}, {4, 8}};
    p.tasks = {task(5, 0, 2), task(6, 1, 2)};
    // (robot 1, task 6, 7, 8) costs 2 + 1 = 3 < (robot 0, task 5, 2, 4) = 2 + 2; then 8 is
    // used, robot 0 takes task 5 via 2 -> 4 (robot 1 from 8 would pay 6 + 2 = 8).
    const Allocation a = initial_allocation(p, {});
    REQUIRE(check_allocation(p, a).empty());
    CHECK(a.sequences[0] == std::vector<Assignment>{{5, 2, 4}});
    CHECK(a.sequences[1] == std::vector<Assignment>{{6, 7, 8}});
  }
}

TEST_CASE("A_initial chains tasks from the new sequence end and respects beta", "[m2m]") {
  const Corridor c(12);
  AllocationProblem p = c.problem(3);
  // Robot 0 is committed (ends at 0, so it may take two more); robot 1 idle at 11.
  p.robots = {{5, 99, 0, 4}, idle_at(11)};
  p.cell_sets = {{1}, {2}, {3}, {4}, {6}};
  // Task 0: 1 -> 2, task 1: 3 -> 4, task 2: 6 -> 4 is blocked once 4 is used.
  p.tasks = {task(0, 0, 1), task(1, 2, 3), task(2, 4, 3)};
  const Allocation a = initial_allocation(p, {});
  REQUIRE(check_allocation(p, a).empty());
  // Robot 0: 0->1->2 costs 2 (first), then from 2: 3->4 costs 1 + 1 = 2; full at 3 tasks.
  CHECK(a.sequences[0] == std::vector<Assignment>{{0, 1, 2}, {1, 3, 4}});
  CHECK(a.sequences[1].empty());  // task 2 has no destination left
}

TEST_CASE("A_initial breaks ties by robot, task, start, destination", "[m2m]") {
  const Corridor c(9);
  AllocationProblem p = c.problem(1);
  // Two robots at 4, two identical tasks with starts {3, 5} and destinations {2, 6}: every
  // cheapest quadruple costs 2; the lowest is (robot 0, task 0, 3, 2), then (1, 1, 5, 6).
  p.robots = {idle_at(4), idle_at(4)};
  p.cell_sets = {{3, 5}, {2, 6}};
  p.tasks = {task(1, 0, 1), task(0, 0, 1)};
  const Allocation a = initial_allocation(p, {});
  REQUIRE(check_allocation(p, a).empty());
  CHECK(a.sequences[0] == std::vector<Assignment>{{1, 3, 2}});
  CHECK(a.sequences[1] == std::vector<Assignment>{{0, 5, 6}});
}

TEST_CASE("A_initial with nothing to allocate", "[m2m]") {
  const Corridor c(4);
  AllocationProblem p = c.problem(3);
  p.robots = {idle_at(0)};
  p.cell_sets = {{}, {1}};
  p.tasks = {task(0, 0, 1), task(1, 1, 1)};  // no start; start == only destination
  const Allocation a = initial_allocation(p, {});
  REQUIRE(check_allocation(p, a).empty());
  CHECK(a.sequences[0].empty());
}

TEST_CASE("fast A_initial equals the literal reference on random instances", "[m2m]") {
  Rng rng(20240601);
  int allocated = 0;
  for (int i = 0; i < 300; ++i) {
    test::RandomInstanceShape shape;
    if (i % 3 == 1) shape = {16, 20, 20, 30, 8, 25, 4, 4};  // larger ones
    const test::RandomInstance in = test::random_instance(rng, shape);
    for (const bool sku : {false, true}) {
      const CostModel model(in.problem, {1.0, sku ? 0.25 : 0.0, sku});
      const GreedyContext context(model);
      const Plan fast = initial_plan(context);
      const Plan literal = test::literal_initial_plan(model);
      INFO("instance " << i << (sku ? " wsku" : " plain"));
      REQUIRE(check_allocation(in.problem, to_allocation(in.problem, fast)).empty());
      REQUIRE(fast == literal);
      CHECK(plan_objective(model, fast, 5.0) == plan_objective(model, literal, 5.0));
      CHECK(test::is_maximal(in.problem, fast));
      for (const auto& s : fast.steps) allocated += static_cast<int>(s.size());
    }
  }
  CHECK(allocated > 1000);  // the instances are not trivially empty
}

TEST_CASE("the fast repair equals the literal repair from partial plans", "[m2m]") {
  Rng rng(77);
  for (int i = 0; i < 200; ++i) {
    const test::RandomInstance in = test::random_instance(rng);
    for (const bool sku : {false, true}) {
      const CostModel model(in.problem, {1.0, sku ? 0.25 : 0.0, sku});
      const GreedyContext context(model);
      Plan partial = test::literal_initial_plan(model);
      for (auto& s : partial.steps)
        s.resize(
            static_cast<std::size_t>(uniform_int(rng, 0, static_cast<std::int64_t>(s.size()))));
      Plan fast = partial, literal = partial;
      greedy_fill(context, fast);
      test::literal_greedy_fill(model, literal);
      INFO("instance " << i);
      REQUIRE(check_allocation(in.problem, to_allocation(in.problem, fast)).empty());
      REQUIRE(fast == literal);
    }
  }
}

}  // namespace m2m

namespace m2m {

TEST_CASE("the wSKU term picks clustered items and stores away from twins", "[m2m]") {
  const Corridor c(11);
  SkuIndex skus(c.grid, 2);
  AllocationProblem p = c.problem(1);
  p.skus = &skus;
  const CostWeights plain{}, wsku{1.0, 0.25, true};

  SECTION("outbound: the item with a near twin") {
    for (const Cell item : {2, 8, 9}) skus.add(item, 0);
    p.robots = {idle_at(5)};
    p.cell_sets = {{2, 8}, {5}};
    FreeTaskView t = task(3, 0, 1);
    t.type = TaskType::Outbound;
    t.sku = 0;
    p.tasks = {t};
    // Both starts cost 3 + 3 = 6; plain M2M takes the lower cell 2. Terms: 2nd nearest of 2 is
    // 6 away, of 8 is 1 away: 6 + 1.5 vs 6 + 0.25.
    CHECK(initial_allocation(p, plain).sequences[0] == std::vector<Assignment>{{3, 2, 5}});
    CHECK(initial_allocation(p, wsku).sequences[0] == std::vector<Assignment>{{3, 8, 5}});
    const CostModel model(p, wsku);
    CHECK(model.start_term(0, 2) == 6);
    CHECK(model.start_term(0, 8) == 1);
    CHECK(model.cost(5, 0, 8, 5) == 6.25);
  }
  SECTION("inbound: the slot far from stored twins") {
    for (const Cell item : {0, 1}) skus.add(item, 0);
    skus.add(10, 1);  // another SKU does not count
    p.robots = {idle_at(4)};
    p.cell_sets = {{5}, {3, 7}};
    FreeTaskView t = task(3, 0, 1);
    t.type = TaskType::Inbound;
    t.sku = 0;
    p.tasks = {t};
    // Both destinations cost 1 + 2 = 3; terms -2 (q = 3) and -6 (q = 7).
    CHECK(initial_allocation(p, plain).sequences[0] == std::vector<Assignment>{{3, 5, 3}});
    CHECK(initial_allocation(p, wsku).sequences[0] == std::vector<Assignment>{{3, 5, 7}});
    const CostModel model(p, wsku);
    CHECK(model.destination_term(0, 7) == -6);
    CHECK(model.cost(4, 0, 5, 7) == 1.5);
  }
  SECTION("no term with a single stored item") {
    skus.add(0, 0);
    p.robots = {idle_at(4)};
    p.cell_sets = {{5}, {3, 7}};
    FreeTaskView t = task(3, 0, 1);
    t.type = TaskType::Inbound;
    t.sku = 0;
    p.tasks = {t};
    const CostModel model(p, wsku);
    CHECK(model.destination_term(0, 3) == 0);
    CHECK(initial_allocation(p, wsku).sequences[0] == std::vector<Assignment>{{3, 5, 3}});
  }
}

}  // namespace m2m

namespace m2m {

// The fast greedy has three ways to order and compare costs (m2m_greedy.hpp): exact integer
// sums (w_b a short binary fraction, the paper's 1.0), distance buckets with double sums (other
// w_b > 0), and the comparison sort (w_b = 0, or SKU terms); and two ways to read distances
// (pinned rows, or lookups when the table pins nothing). Each must equal the literal reference.
TEST_CASE("fast A_initial and repair equal the literal ones under every cost path", "[m2m]") {
  Rng rng(424242);
  const std::vector<CostWeights> weights = {{1.0, 0.0, false}, {0.5, 0.0, false}, {0.3, 0.0, false},
                                            {0.0, 0.0, false}, {1.0, 0.25, true}, {0.7, 0.3, true}};
  for (int i = 0; i < 80; ++i) {
    test::RandomInstanceShape shape;
    if (i % 2 == 1) shape = {16, 20, 20, 30, 8, 25, 4, 4};
    // More robots than the context's per-start list of nearest ones (16), few per task.
    if (i % 4 == 3) shape = {20, 24, 60, 100, 12, 40, 2, 4};
    const test::RandomInstance in = test::random_instance(rng, shape);
    // The same problem over a table that pins nothing: every row from its one-row clock cache.
    const DistanceTable unpinned(*in.grid, 0);
    AllocationProblem unpinned_problem = in.problem;
    unpinned_problem.dist = &unpinned;
    for (const CostWeights& w : weights) {
      const CostModel model(in.problem, w);
      const Plan literal = test::literal_initial_plan(model);
      // Three repairs in a row on one context, as the LNS does (slot heads carry over).
      std::vector<Plan> partials, repaired;
      for (int r = 0; r < 3; ++r) {
        Plan partial = literal;
        for (auto& s : partial.steps)
          s.resize(
              static_cast<std::size_t>(uniform_int(rng, 0, static_cast<std::int64_t>(s.size()))));
        partials.push_back(partial);
        test::literal_greedy_fill(model, partial);
        repaired.push_back(partial);
      }
      for (const AllocationProblem* problem :
           std::initializer_list<const AllocationProblem*>{&in.problem, &unpinned_problem}) {
        INFO("instance " << i << " w_b " << w.w_b << " sku " << w.use_sku << " pinned "
                         << (problem == &in.problem));
        const CostModel fast_model(*problem, w);
        const GreedyContext context(fast_model);
        REQUIRE(initial_plan(context) == literal);
        for (std::size_t r = 0; r < partials.size(); ++r) {
          Plan fast = partials[r];
          greedy_fill(context, fast);
          REQUIRE(fast == repaired[r]);
        }
      }
    }
  }
}

}  // namespace m2m
