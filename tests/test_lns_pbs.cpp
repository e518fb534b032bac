// LNS-PBS (lib/alloc/lns_pbs): flowtime and Hungarian rounds by hand, regret-2 order on a
// hand-made case, the LNS against its initial solution on random instances, determinism, and the
// plugin's parameters.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <memory>
#include <set>

#include "alloc/allocator.hpp"
#include "alloc/baseline_allocators.hpp"
#include "alloc/lns_pbs.hpp"
#include "util/input_error.hpp"

namespace {

constexpr double kNoTime = std::numeric_limits<double>::infinity();

// A 1 x w corridor: d(a, b) = |a - b|.
struct Line {
  m2m::Grid grid;
  std::unique_ptr<m2m::DistanceTable> dist;
  m2m::OneToOneProblem problem;
  explicit Line(int w) {
    grid.height = 1;
    grid.width = w;
    grid.cells.assign(static_cast<std::size_t>(w), m2m::CellKind::Free);
    m2m::finalize_grid(grid);
    dist = std::make_unique<m2m::DistanceTable>(grid);
    problem.dist = dist.get();
  }
  void robot(m2m::Cell cell, std::int64_t ready, int capacity) {
    problem.robots.push_back({cell, ready, capacity});
  }
  void task(m2m::Cell s, m2m::Cell d, std::int64_t release) {
    problem.tasks.push_back({static_cast<int>(problem.tasks.size()), s, d, release});
  }
};

// A random allocation problem on an open h x w grid: robots (some committed) and tasks with
// random disjoint start/destination sets.
struct RandomWorld {
  m2m::Grid grid;
  std::unique_ptr<m2m::DistanceTable> dist;
  m2m::AllocationProblem problem;
  RandomWorld(std::uint64_t seed, int robots, int tasks, int beta) {
    m2m::Rng rng(seed);
    grid.height = 8;
    grid.width = 12;
    grid.cells.assign(96, m2m::CellKind::Free);
    for (m2m::Cell c = 13; c < 96; c += 7)
      grid.cells[static_cast<std::size_t>(c)] = m2m::CellKind::Obstacle;
    m2m::finalize_grid(grid);
    dist = std::make_unique<m2m::DistanceTable>(grid);
    std::vector<m2m::Cell> cells;
    for (m2m::Cell c = 0; c < grid.size(); ++c)
      if (grid.passable(c)) cells.push_back(c);
    std::shuffle(cells.begin(), cells.end(), rng);
    problem.grid = &grid;
    problem.dist = dist.get();
    problem.now = 50;
    problem.beta = beta;
    auto pick = [&] {
      return cells[static_cast<std::size_t>(
          m2m::uniform_int(rng, 0, static_cast<std::int64_t>(cells.size()) - 1))];
    };
    for (int r = 0; r < robots; ++r) {
      const m2m::Cell c = pick();
      if (m2m::uniform_real(rng) < 0.3) {
        problem.robots.push_back(
            {c, 1000 + r, pick(), static_cast<int>(m2m::uniform_int(rng, 1, 9))});
      } else {
        problem.robots.push_back({c, m2m::kNoTask, c, 0});
      }
    }
    // Starts from the first half of the shuffled cells, destinations from the second.
    const std::size_t half = cells.size() / 2;
    for (int n = 0; n < tasks; ++n) {
      std::set<m2m::Cell> s, d;
      for (int k = 0; k < 3; ++k) {
        s.insert(cells[static_cast<std::size_t>(
            m2m::uniform_int(rng, 0, static_cast<std::int64_t>(half) - 1))]);
        d.insert(cells[half + static_cast<std::size_t>(
                                  m2m::uniform_int(rng, 0, static_cast<std::int64_t>(half) - 1))]);
      }
      problem.cell_sets.emplace_back(s.begin(), s.end());
      problem.cell_sets.emplace_back(d.begin(), d.end());
      m2m::FreeTaskView t;
      t.id = 3 * n + 1;
      t.release_tick = m2m::uniform_int(rng, 0, 50);
      t.start_set = static_cast<int>(problem.cell_sets.size()) - 2;
      t.destination_set = static_cast<int>(problem.cell_sets.size()) - 1;
      problem.tasks.push_back(t);
    }
  }
};

}  // namespace

TEST_CASE("lns-pbs: flowtime by hand", "[lnspbs]") {
  Line line(10);
  line.robot(0, 2, 3);  // at cell 0, ready at tick 2
  line.robot(9, 0, 3);
  line.task(3, 5, 0);  // A
  line.task(6, 9, 1);  // B
  // [A, B] on robot 0: A delivered at 2 + 3 + 2 = 7 (flow 7), B at 7 + 1 + 3 = 11 (flow 10).
  CHECK(m2m::sequence_flowtime(line.problem, 0, {0, 1}) == 17);
  // [B, A]: B at 2 + 6 + 3 = 11 (flow 10), A at 11 + 6 + 2 = 19 (flow 19).
  CHECK(m2m::sequence_flowtime(line.problem, 0, {1, 0}) == 29);
  CHECK(m2m::sequence_flowtime(line.problem, 0, {}) == 0);
  // A on robot 0 (7) and B on robot 1: 0 + 3 + 3 = 6, flow 5.
  CHECK(m2m::flowtime(line.problem, {{0}, {1}}) == 12);
}

TEST_CASE("lns-pbs: Hungarian rounds by hand", "[lnspbs]") {
  Line line(11);
  line.robot(0, 0, 2);
  line.robot(10, 0, 2);
  line.task(1, 2, 0);  // A: robot 0 for 2, robot 1 for 10
  line.task(9, 8, 0);  // B: robot 0 for 10, robot 1 for 2
  line.task(4, 5, 0);  // C: robot 0 for 5, robot 1 for 7
  // Round 1: A -> 0, B -> 1 (4). Round 2: C costs 2 + 2 + 1 = 5 on robot 0, 2 + 4 + 1 = 7 on 1.
  CHECK(m2m::hungarian_rounds(line.problem) == m2m::Sequences{{0, 2}, {1}});
  // With room for one task each C is left out.
  line.problem.robots[0].capacity = 1;
  line.problem.robots[1].capacity = 1;
  CHECK(m2m::hungarian_rounds(line.problem) == m2m::Sequences{{0}, {1}});
  // A full robot takes nothing: robot 1 serves A, B, C in rounds of one.
  line.problem.robots[0].capacity = 0;
  line.problem.robots[1].capacity = 3;
  CHECK(m2m::hungarian_rounds(line.problem) == m2m::Sequences{{}, {1, 2, 0}});
}

TEST_CASE("lns-pbs: regret-2 inserts the task with the largest regret first", "[lnspbs]") {
  Line line(21);
  line.robot(0, 10, 1);
  line.robot(20, 10, 1);
  line.task(2, 3, 0);    // Q: robot 0 costs 10 + 3 = 13, robot 1 10 + 19 = 29: regret 16
  line.task(9, 10, 10);  // P: robot 0 costs 10 + 10 - 10 = 10, robot 1 10 + 12 - 10 = 12: regret 2
  m2m::Sequences seq(2);
  // Cheapest first would put P on robot 0 (10) and Q on robot 1 (29); regret puts Q first.
  CHECK(m2m::regret_insert(line.problem, seq, {1, 0}) == std::vector<int>{0, 1});
  CHECK(seq == m2m::Sequences{{0}, {1}});
  CHECK(m2m::flowtime(line.problem, seq) == 25);
  // With room for more, P goes to its best position: after Q on robot 0 (Q 13, P 20 - 10 = 10).
  line.problem.robots[0].capacity = 3;
  line.problem.robots[1].capacity = 3;
  m2m::Sequences roomy(2);
  CHECK(m2m::regret_insert(line.problem, roomy, {1, 0}) == std::vector<int>{0, 1});
  CHECK(roomy == m2m::Sequences{{0, 1}, {}});
  // No room at all: nothing is inserted.
  line.problem.robots[0].capacity = 0;
  line.problem.robots[1].capacity = 0;
  m2m::Sequences none(2);
  CHECK(m2m::regret_insert(line.problem, none, {0, 1}).empty());
}

TEST_CASE("lns-pbs: the LNS never returns worse than its initial solution", "[lnspbs]") {
  int improved = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    RandomWorld world(seed, static_cast<int>(2 + seed % 5), static_cast<int>(3 + seed % 11),
                      static_cast<int>(1 + seed % 3));
    INFO("seed " << seed);
    const m2m::OneToOneProblem one = m2m::convert_one_to_one(world.problem);
    const m2m::Sequences initial = m2m::hungarian_rounds(one);
    const std::int64_t initial_flowtime = m2m::flowtime(one, initial);
    m2m::Rng rng(seed);
    const m2m::LnsResult result = m2m::improve_lns_pbs(one, initial, 2, {300, kNoTime}, rng);
    CHECK(result.iterations == 300);
    CHECK(result.flowtime <= initial_flowtime);
    CHECK(result.flowtime == m2m::flowtime(one, result.sequences));  // incremental bookkeeping
    improved += result.flowtime < initial_flowtime;
    // The same tasks stay placed, each robot within its capacity.
    std::multiset<int> before, after;
    for (const auto& s : initial) before.insert(s.begin(), s.end());
    for (std::size_t r = 0; r < result.sequences.size(); ++r) {
      after.insert(result.sequences[r].begin(), result.sequences[r].end());
      CHECK(static_cast<int>(result.sequences[r].size()) <= one.robots[r].capacity);
    }
    CHECK(before == after);
    // The whole method gives a valid allocation.
    m2m::Rng rng2(seed);
    const m2m::Allocation a = m2m::allocate_lns_pbs(world.problem, {}, {300, kNoTime}, rng2);
    CHECK(m2m::check_allocation(world.problem, a) == "");
    CHECK(a.iterations == (before.empty() ? 0 : 300));
  }
  CHECK(improved >= 5);  // the search does find improvements
}

TEST_CASE("lns-pbs: same seed and iteration budget, same allocation", "[lnspbs]") {
  RandomWorld world(7, 6, 14, 3);
  m2m::Rng a(123), b(123);
  const m2m::Allocation x = m2m::allocate_lns_pbs(world.problem, {}, {500, kNoTime}, a);
  const m2m::Allocation y = m2m::allocate_lns_pbs(world.problem, {}, {500, kNoTime}, b);
  CHECK(m2m::check_allocation(world.problem, x) == "");
  CHECK(x.sequences == y.sequences);
  CHECK(x.iterations == 500);
  CHECK(y.iterations == 500);
}

TEST_CASE("lns-pbs and central plugins: parameters and defaults", "[lnspbs]") {
  m2m::AllocatorRegistry registry("method");
  m2m::register_baseline_allocators(registry);
  const auto defaults = registry.make("lns-pbs", YAML::Node(), "test.yaml", "methods.lns-pbs");
  CHECK(defaults->beta() == 3);
  CHECK(defaults->budget().iterations == 100);
  CHECK(defaults->budget().time_limit_s == 1.0);
  CHECK(defaults->params()["remove"] == 2);
  const auto custom =
      registry.make("lns-pbs", YAML::Load("{beta: 2, remove: 3, budget: {iterations: 7}}"),
                    "test.yaml", "methods.lns-pbs");
  CHECK(custom->beta() == 2);
  CHECK(custom->budget().iterations == 7);
  CHECK(custom->params()["remove"] == 3);
  CHECK_THROWS_AS(
      registry.make("lns-pbs", YAML::Load("{remove: 0}"), "test.yaml", "methods.lns-pbs"),
      m2m::InputError);
  CHECK_THROWS_AS(
      registry.make("lns-pbs", YAML::Load("{remov: 2}"), "test.yaml", "methods.lns-pbs"),
      m2m::InputError);
  const auto central = registry.make("central", YAML::Node(), "test.yaml", "methods.central");
  CHECK(central->beta() == 1);
}
