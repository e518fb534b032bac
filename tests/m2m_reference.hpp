#pragma once
// Test oracles for M2M (paper §IV-A): random allocation problems on small hand-built grids, the
// literal A_initial written straight from the paper's text (scan every quadruple per commit),
// and exhaustive search over every maximal plan of a tiny instance.
#include <algorithm>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "alloc/allocation_problem.hpp"
#include "alloc/m2m_cost.hpp"
#include "grid/distance_table.hpp"
#include "grid/grid.hpp"
#include "util/rng.hpp"
#include "warehouse/sku_index.hpp"

namespace m2m::test {

struct RandomInstance {
  std::unique_ptr<Grid> grid;
  std::unique_ptr<DistanceTable> dist;
  std::unique_ptr<SkuIndex> skus;
  AllocationProblem problem;
};

struct RandomInstanceShape {
  int max_height = 10, max_width = 14;
  int max_robots = 8, max_tasks = 12, max_sets = 6, max_set_size = 6;
  int max_beta = 4;
  int num_skus = 3;
};

// A grid of free cells with ~15% obstacles (components may be disconnected: unreachable pairs
// cost DistanceTable::kUnreachable for both greedy versions alike), robots (some with committed
// tasks), tasks drawing start/destination sets from a shared pool of random sorted cell sets,
// and a SKU index with random items.
inline RandomInstance random_instance(Rng& rng, const RandomInstanceShape& shape = {}) {
  RandomInstance in;
  in.grid = std::make_unique<Grid>();
  Grid& g = *in.grid;
  g.height = static_cast<int>(uniform_int(rng, 2, shape.max_height));
  g.width = static_cast<int>(uniform_int(rng, 2, shape.max_width));
  g.cells.assign(static_cast<std::size_t>(g.size()), CellKind::Free);
  std::vector<Cell> open;
  for (Cell c = 0; c < g.size(); ++c) {
    if (c > 0 && uniform_real(rng) < 0.15)
      g.cells[static_cast<std::size_t>(c)] = CellKind::Obstacle;
    else
      open.push_back(c);
  }
  finalize_grid(g);
  in.dist = std::make_unique<DistanceTable>(g);
  auto any_open = [&] {
    return open[static_cast<std::size_t>(
        uniform_int(rng, 0, static_cast<std::int64_t>(open.size()) - 1))];
  };
  in.skus = std::make_unique<SkuIndex>(g, shape.num_skus);
  for (const Cell c : open)
    if (uniform_real(rng) < 0.3)
      in.skus->add(c, static_cast<int>(uniform_int(rng, 0, shape.num_skus - 1)));

  AllocationProblem& p = in.problem;
  p.grid = &g;
  p.dist = in.dist.get();
  p.skus = in.skus.get();
  p.beta = static_cast<int>(uniform_int(rng, 1, shape.max_beta));
  const int robots = static_cast<int>(uniform_int(rng, 1, shape.max_robots));
  for (int m = 0; m < robots; ++m) {
    RobotView r;
    r.cell = any_open();
    r.sequence_end = r.cell;
    if (uniform_real(rng) < 0.3) {
      r.committed_task = 1000 + m;
      r.sequence_end = any_open();
      r.ready_in = static_cast<int>(uniform_int(rng, 0, 20));
    }
    p.robots.push_back(r);
  }
  const int sets = static_cast<int>(uniform_int(rng, 1, shape.max_sets));
  for (int s = 0; s < sets; ++s) {
    std::vector<Cell> set;
    const int size = static_cast<int>(uniform_int(rng, 0, shape.max_set_size));
    for (int i = 0; i < size; ++i) set.push_back(any_open());
    std::sort(set.begin(), set.end());
    set.erase(std::unique(set.begin(), set.end()), set.end());
    p.cell_sets.push_back(set);
  }
  const int tasks = static_cast<int>(uniform_int(rng, 0, shape.max_tasks));
  for (int n = 0; n < tasks; ++n) {
    FreeTaskView t;
    t.id = 10 * n + 7;  // ids differ from indices on purpose
    t.type = uniform_real(rng) < 0.5 ? TaskType::Inbound : TaskType::Outbound;
    t.sku = static_cast<int>(uniform_int(rng, 0, shape.num_skus - 1));
    t.start_set = static_cast<int>(uniform_int(rng, 0, sets - 1));
    t.destination_set = static_cast<int>(uniform_int(rng, 0, sets - 1));
    p.tasks.push_back(t);
  }
  return in;
}

// State shared by the literal greedy and the exhaustive search.
struct PlanState {
  std::vector<char> used, done;
  std::vector<int> count;
  std::vector<Cell> end;
  PlanState(const AllocationProblem& problem, const Plan& plan) {
    int max_cell = problem.grid ? problem.grid->size() : 0;
    for (const auto& s : problem.cell_sets)
      for (const Cell c : s) max_cell = std::max(max_cell, c + 1);
    used.assign(static_cast<std::size_t>(max_cell), 0);
    done.assign(problem.tasks.size(), 0);
    for (std::size_t m = 0; m < problem.robots.size(); ++m) {
      count.push_back(static_cast<int>(plan.steps[m].size()) +
                      (problem.robots[m].committed_task != kNoTask ? 1 : 0));
      end.push_back(plan_end(problem, plan, m));
      for (const Step& s : plan.steps[m]) {
        used[static_cast<std::size_t>(s.start)] = used[static_cast<std::size_t>(s.destination)] = 1;
        done[static_cast<std::size_t>(s.task)] = 1;
      }
    }
  }
  // Calls f(m, n, p, q) for every valid quadruple, in increasing (m, n, p, q) order.
  template <class F>
  void for_each_valid(const AllocationProblem& problem, F&& f) const {
    for (std::size_t m = 0; m < problem.robots.size(); ++m) {
      if (count[m] >= problem.beta) continue;
      for (std::size_t n = 0; n < problem.tasks.size(); ++n) {
        if (done[n]) continue;
        const FreeTaskView& t = problem.tasks[n];
        for (const Cell p : problem.cell_sets[static_cast<std::size_t>(t.start_set)]) {
          if (used[static_cast<std::size_t>(p)]) continue;
          for (const Cell q : problem.cell_sets[static_cast<std::size_t>(t.destination_set)]) {
            if (q == p || used[static_cast<std::size_t>(q)]) continue;
            f(static_cast<int>(m), static_cast<int>(n), p, q);
          }
        }
      }
    }
  }
};

// The paper's A_initial / repair, literally: per commit, scan every (m, n, p, q), keep the first
// strict minimum (so ties go to the lowest (m, n, p, q)), commit it, repeat until none is valid.
inline void literal_greedy_fill(const CostModel& model, Plan& plan) {
  const AllocationProblem& problem = model.problem();
  plan.steps.resize(problem.robots.size());
  PlanState st(problem, plan);
  for (;;) {
    bool found = false;
    double best = 0;
    Step pick;
    int pick_m = -1;
    st.for_each_valid(problem, [&](int m, int n, Cell p, Cell q) {
      const double c = model.cost(st.end[static_cast<std::size_t>(m)], n, p, q);
      if (!found || c < best) {
        found = true;
        best = c;
        pick = {n, p, q};
        pick_m = m;
      }
    });
    if (!found) return;
    plan.steps[static_cast<std::size_t>(pick_m)].push_back(pick);
    st.used[static_cast<std::size_t>(pick.start)] = 1;
    st.used[static_cast<std::size_t>(pick.destination)] = 1;
    st.done[static_cast<std::size_t>(pick.task)] = 1;
    st.end[static_cast<std::size_t>(pick_m)] = pick.destination;
    ++st.count[static_cast<std::size_t>(pick_m)];
  }
}

inline Plan literal_initial_plan(const CostModel& model) {
  Plan plan;
  literal_greedy_fill(model, plan);
  return plan;
}

// Whether no valid quadruple can be appended to the plan (the greedy's stopping condition).
inline bool is_maximal(const AllocationProblem& problem, const Plan& plan) {
  bool any = false;
  PlanState(problem, plan).for_each_valid(problem, [&](int, int, Cell, Cell) { any = true; });
  return !any;
}

// The least objective over every maximal plan (every plan the greedy or a repair can return is
// maximal; a non-maximal plan is never returned, so it is not a fair optimum to compare with).
inline double exhaustive_best_objective(const CostModel& model, double penalty) {
  const AllocationProblem& problem = model.problem();
  Plan plan;
  plan.steps.resize(problem.robots.size());
  double best = std::numeric_limits<double>::infinity();
  // Sequences are built robot by robot (robot m is extended only while no later robot has
  // steps), so every plan is visited exactly once.
  std::function<void(int)> extend = [&](int first_robot) {
    PlanState st(problem, plan);
    st.for_each_valid(problem, [&](int m, int n, Cell p, Cell q) {
      if (m < first_robot) return;
      plan.steps[static_cast<std::size_t>(m)].push_back({n, p, q});
      extend(m);
      plan.steps[static_cast<std::size_t>(m)].pop_back();
    });
    if (is_maximal(problem, plan)) best = std::min(best, plan_objective(model, plan, penalty));
  };
  extend(0);
  return best;
}

}  // namespace m2m::test
