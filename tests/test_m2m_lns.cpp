// M2M's LNS (paper §IV-B): Shaw removal by hand, acceptance and budget, determinism, plugins.
#include <algorithm>
#include <catch2/catch.hpp>

#include "alloc/m2m_allocator.hpp"
#include "alloc/m2m_lns.hpp"
#include "m2m_reference.hpp"

namespace m2m {
namespace {

struct Corridor20 {
  Grid grid;
  std::unique_ptr<DistanceTable> dist;
  AllocationProblem problem;
  Plan plan;
  Corridor20() {
    grid.height = 1;
    grid.width = 20;
    grid.cells.assign(20, CellKind::Free);
    finalize_grid(grid);
    dist = std::make_unique<DistanceTable>(grid);
    problem.grid = &grid;
    problem.dist = dist.get();
    problem.beta = 3;
    problem.robots = {{0, kNoTask, 0, 0}, {19, kNoTask, 19, 0}, {10, kNoTask, 10, 0}};
    // Tasks A (id 10), B (11), C (12), D (13): their own singleton sets.
    problem.cell_sets = {{1}, {2}, {3}, {4}, {18}, {17}, {11}, {12}};
    for (int n = 0; n < 4; ++n) {
      FreeTaskView t;
      t.id = 10 + n;
      t.start_set = 2 * n;
      t.destination_set = 2 * n + 1;
      problem.tasks.push_back(t);
    }
    // Robot 0: A 1->2 (times 1, 2), B 3->4 (3, 4); robot 1: C 18->17 (1, 2); robot 2: D 11->12.
    plan.steps = {{{0, 1, 2}, {1, 3, 4}}, {{2, 18, 17}}, {{3, 11, 12}}};
  }
};

// The index uniform_int draws for the seed task, without disturbing `rng`.
int seed_index(const Rng& rng, int placed) {
  Rng copy = rng;
  return static_cast<int>(uniform_int(copy, 0, placed - 1));
}

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST_CASE("Shaw removal takes the most related task and every later task", "[m2m]") {
  // Relatedness (w1 = 9, w2 = 3): A-B 48, A-C 288, A-D 180, B-C 264, B-D 156, C-D 108.
  // remove = 2: seed A or B -> {A, B}; seed C or D -> {C, D}. remove = 1: A takes B with it.
  const std::vector<std::vector<int>> with_two = {{0, 1}, {0, 1}, {2, 3}, {2, 3}};
  const std::vector<std::vector<int>> with_one = {{0, 1}, {1}, {2}, {3}};
  for (std::uint64_t s = 0; s < 40; ++s) {
    for (const int remove : {1, 2}) {
      Corridor20 c;
      Rng rng(s);
      const int seed = seed_index(rng, 4);  // placed in robot order: A, B, C, D
      LnsParams params;
      params.remove = remove;
      const std::vector<int> removed = shaw_removal(c.problem, params, c.plan, rng);
      INFO("seed task " << seed << ", remove " << remove);
      REQUIRE(!removed.empty());
      CHECK(removed.front() == seed);
      const auto& expected = remove == 2 ? with_two : with_one;
      CHECK(sorted(removed) == expected[static_cast<std::size_t>(seed)]);
      int left = 0;
      for (const auto& steps : c.plan.steps) left += static_cast<int>(steps.size());
      CHECK(left + static_cast<int>(removed.size()) == 4);
    }
  }
}

TEST_CASE("Shaw removal ranks by estimated arrival times from ready_in", "[m2m]") {
  // Robot 2 now finishes a committed task first: it reaches 11 at 30 + 1, so D is far in time
  // from A (times 1, 2): r(A, D) = 180 + 3 * (30 + 30) = 360 > r(A, C) = 288.
  LnsParams params;
  params.remove = 2;
  int checked = 0;
  for (std::uint64_t s = 0; s < 20; ++s) {
    Corridor20 c;
    c.problem.robots[2] = {5, 99, 10, 30};
    c.plan.steps[0].pop_back();  // robot 0: only A
    Rng rng(s);
    if (seed_index(rng, 3) != 0) continue;  // seed A
    CHECK(sorted(shaw_removal(c.problem, params, c.plan, rng)) == std::vector<int>{0, 2});
    ++checked;
  }
  CHECK(checked > 0);
}

TEST_CASE("LNS never returns worse than A_initial, spends its iterations, is valid", "[m2m]") {
  Rng gen(5);
  for (int i = 0; i < 60; ++i) {
    const test::RandomInstance in = test::random_instance(gen, {12, 16, 12, 24, 8, 20, 3, 4});
    const CostModel model(in.problem, {1.0, 0.25, i % 2 == 1});
    const GreedyContext context(model);
    Rng rng(static_cast<std::uint64_t>(i));
    const LnsResult r = run_m2m_lns(context, LnsParams{}, Budget{300}, rng);
    REQUIRE(check_allocation(in.problem, to_allocation(in.problem, r.plan)).empty());
    CHECK(r.objective <= r.initial_objective);
    CHECK(r.objective == plan_objective(model, r.plan, 5.0));
    const bool any = std::any_of(r.plan.steps.begin(), r.plan.steps.end(),
                                 [](const auto& s) { return !s.empty(); });
    CHECK(r.iterations == (any ? 300 : 0));
  }
}

TEST_CASE("M2M is deterministic for a seed and an iteration budget", "[m2m]") {
  Rng gen(9);
  for (int i = 0; i < 20; ++i) {
    const test::RandomInstance in = test::random_instance(gen, {12, 16, 12, 24, 8, 20, 3, 4});
    for (const bool wsku : {false, true}) {
      M2mParams params;
      params.wsku = wsku;
      Rng a(123), b(123);
      const Allocation x = allocate_m2m(in.problem, params, Budget{200}, a);
      const Allocation y = allocate_m2m(in.problem, params, Budget{200}, b);
      REQUIRE(check_allocation(in.problem, x).empty());
      CHECK(x.sequences == y.sequences);
      CHECK(x.iterations == y.iterations);
    }
  }
}

TEST_CASE("m2m and m2m-wsku plugins: defaults, echo, overrides, bad keys", "[m2m]") {
  AllocatorRegistry registry("allocator");
  register_m2m_allocators(registry);
  const auto plain = registry.make("m2m", YAML::Node(), "test.yaml", "methods.m2m");
  CHECK(plain->beta() == 3);
  CHECK(plain->budget().iterations == 100);
  CHECK(plain->budget().time_limit_s == 1.0);
  CHECK_FALSE(plain->needs_sku_index());
  const nlohmann::json e = plain->params();
  CHECK(e["beta"] == 3);
  CHECK(e["remove"] == 3);
  CHECK(e["w1"] == 9.0);
  CHECK(e["w2"] == 3.0);
  CHECK(e["t0"] == 1.0);
  CHECK(e["alpha"] == 0.99);
  CHECK(e["unallocated_penalty"] == 5.0);
  CHECK(e["budget"]["iterations"] == 100);
  CHECK_FALSE(e.contains("w_s"));

  const auto wsku =
      registry.make("m2m-wsku", YAML::Load("{w_s: 0.5, beta: 2}"), "test.yaml", "methods.m2m-wsku");
  CHECK(wsku->needs_sku_index());
  CHECK(wsku->beta() == 2);
  CHECK(wsku->params()["w_s"] == 0.5);
  CHECK(wsku->params()["w_b"] == 1.0);

  CHECK_THROWS_AS(registry.make("m2m", YAML::Load("{w_s: 0.5}"), "test.yaml", "methods.m2m"),
                  InputError);
  CHECK_THROWS_AS(registry.make("m2m", YAML::Load("{beta: 0}"), "test.yaml", "methods.m2m"),
                  InputError);
}

}  // namespace m2m
