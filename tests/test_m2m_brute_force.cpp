// Exhaustive search on tiny instances as the oracle for M2M's A_initial and LNS (paper §IV-A, B).
#include <catch2/catch.hpp>

#include "alloc/m2m_greedy.hpp"
#include "alloc/m2m_lns.hpp"
#include "m2m_reference.hpp"

namespace m2m {

TEST_CASE("LNS reaches the exhaustive optimum on tiny instances", "[m2m]") {
  Rng gen(4242);
  const test::RandomInstanceShape tiny{3, 4, 3, 4, 4, 3, 3, 2};
  int reached = 0, improved = 0, total = 0;
  for (int i = 0; i < 300; ++i) {
    const test::RandomInstance in = test::random_instance(gen, tiny);
    for (const bool sku : {false, true}) {
      const CostModel model(in.problem, {1.0, sku ? 0.25 : 0.0, sku});
      const GreedyContext context(model);
      const double optimum = test::exhaustive_best_objective(model, 5.0);
      const double initial = plan_objective(model, initial_plan(context), 5.0);
      Rng rng(static_cast<std::uint64_t>(i));
      const LnsResult r = run_m2m_lns(context, LnsParams{}, Budget{2000}, rng);
      INFO("instance " << i << (sku ? " wsku" : " plain") << ": optimum " << optimum
                       << ", A_initial " << initial << ", LNS " << r.objective);
      REQUIRE(check_allocation(in.problem, to_allocation(in.problem, r.plan)).empty());
      CHECK(initial >= optimum);
      CHECK(r.objective >= optimum);
      CHECK(r.objective <= initial);
      ++total;
      reached += r.objective == optimum;
      improved += r.objective < initial;
    }
  }
  // The paper's repair is the deterministic greedy, so a neighbourhood that covers the whole plan
  // rebuilds A_initial exactly; on these tiny instances (remove = 3 of <= 4 tasks) it almost
  // always does, and the LNS cannot leave a greedy trap (see the next test). It reaches the
  // optimum wherever A_initial already is optimal: 556 of 600 runs with these seeds.
  INFO("reached " << reached << " / " << total << ", improved on A_initial " << improved);
  CHECK(reached * 10 >= total * 9);
}

TEST_CASE("a greedy trap that the paper's LNS cannot leave", "[m2m]") {
  // Corridor 0..9, beta 1. Robot 0 at 4, robot 1 at 0; task X: 3 -> 2, task Y: 6 -> 7.
  // Greedy: (robot 0, X) = 2, then (robot 1, Y) = 7: f = 9. Optimum: robot 0 takes Y (3),
  // robot 1 takes X (4): f = 7. Removing 3 related tasks removes both, and the greedy repair
  // rebuilds the same plan, so the LNS stays at 9 (a departure of the paper's method from the
  // optimum, not of this implementation from the paper).
  Grid grid;
  grid.height = 1;
  grid.width = 10;
  grid.cells.assign(10, CellKind::Free);
  finalize_grid(grid);
  const DistanceTable dist(grid);
  AllocationProblem p;
  p.grid = &grid;
  p.dist = &dist;
  p.beta = 1;
  p.robots = {{4, kNoTask, 4, 0}, {0, kNoTask, 0, 0}};
  p.cell_sets = {{3}, {2}, {6}, {7}};
  FreeTaskView x, y;
  x.id = 0, x.start_set = 0, x.destination_set = 1;
  y.id = 1, y.start_set = 2, y.destination_set = 3;
  p.tasks = {x, y};
  const CostModel model(p, {});
  const GreedyContext context(model);
  CHECK(test::exhaustive_best_objective(model, 5.0) == 7.0);
  CHECK(plan_objective(model, initial_plan(context), 5.0) == 9.0);
  Rng rng(1);
  const LnsResult r = run_m2m_lns(context, LnsParams{}, Budget{500}, rng);
  CHECK(r.objective == 9.0);
  CHECK(r.iterations == 500);
}

}  // namespace m2m
