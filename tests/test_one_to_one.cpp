// The many-to-one -> one-to-one conversion of LNS-PBS and CENTRAL: hand-checked pairs, and brute
// force (every pair of every task, in id order) on random small instances.
#include <algorithm>
#include <catch2/catch.hpp>
#include <memory>
#include <set>
#include <tuple>

#include "alloc/one_to_one.hpp"
#include "util/rng.hpp"

namespace {

// An h x w grid of free cells with the given obstacles.
std::unique_ptr<m2m::Grid> open_grid(int h, int w, const std::vector<m2m::Cell>& obstacles = {}) {
  auto g = std::make_unique<m2m::Grid>();
  g->height = h;
  g->width = w;
  g->cells.assign(static_cast<std::size_t>(h * w), m2m::CellKind::Free);
  for (const m2m::Cell c : obstacles)
    g->cells[static_cast<std::size_t>(c)] = m2m::CellKind::Obstacle;
  m2m::finalize_grid(*g);
  return g;
}

struct World {
  std::unique_ptr<m2m::Grid> grid;
  std::unique_ptr<m2m::DistanceTable> dist;
  m2m::AllocationProblem problem;
};

World make_world(int h, int w, const std::vector<m2m::Cell>& obstacles = {}) {
  World world;
  world.grid = open_grid(h, w, obstacles);
  world.dist = std::make_unique<m2m::DistanceTable>(*world.grid);
  world.problem.grid = world.grid.get();
  world.problem.dist = world.dist.get();
  return world;
}

void add_task(m2m::AllocationProblem& p, int id, std::vector<m2m::Cell> s,
              std::vector<m2m::Cell> d) {
  std::sort(s.begin(), s.end());
  std::sort(d.begin(), d.end());
  p.cell_sets.push_back(s);
  p.cell_sets.push_back(d);
  m2m::FreeTaskView t;
  t.id = id;
  t.release_tick = id;
  t.start_set = static_cast<int>(p.cell_sets.size()) - 2;
  t.destination_set = static_cast<int>(p.cell_sets.size()) - 1;
  p.tasks.push_back(t);
}

}  // namespace

TEST_CASE("one-to-one: tasks in id order take the closest free pair", "[lnspbs]") {
  World w = make_world(3, 5);  // cell = 5 * row + col
  add_task(w.problem, 5, {0, 14}, {4, 10});
  add_task(w.problem, 2, {0}, {4, 1});
  add_task(w.problem, 7, {0}, {12});  // its only start is taken by task 2: it waits
  const m2m::OneToOneProblem one = m2m::convert_one_to_one(w.problem);
  REQUIRE(one.tasks.size() == 2);
  // Task 2 first: d(0, 1) = 1 beats d(0, 4) = 4.
  CHECK(one.tasks[0].id == 2);
  CHECK(one.tasks[0].start == 0);
  CHECK(one.tasks[0].destination == 1);
  CHECK(one.tasks[0].release_tick == 2);
  // Task 5: 0 is taken; d(14, 4) = 2 beats d(14, 10) = 4.
  CHECK(one.tasks[1].id == 5);
  CHECK(one.tasks[1].start == 14);
  CHECK(one.tasks[1].destination == 4);
}

TEST_CASE("one-to-one: ties go to the lowest start, then the lowest destination", "[lnspbs]") {
  World w = make_world(3, 5);
  add_task(w.problem, 0, {2, 0}, {1});        // d(0, 1) = d(2, 1) = 1: start 0
  add_task(w.problem, 1, {12}, {13, 11, 7});  // all at distance 1: destination 7
  const m2m::OneToOneProblem one = m2m::convert_one_to_one(w.problem);
  REQUIRE(one.tasks.size() == 2);
  CHECK(std::tie(one.tasks[0].start, one.tasks[0].destination) == std::tuple{0, 1});
  CHECK(std::tie(one.tasks[1].start, one.tasks[1].destination) == std::tuple{12, 7});
}

TEST_CASE("one-to-one: robots' states and capacities", "[lnspbs]") {
  World w = make_world(1, 4);
  w.problem.now = 100;
  w.problem.beta = 3;
  w.problem.robots.push_back({0, m2m::kNoTask, 0, 0});
  w.problem.robots.push_back({1, 9, 3, 2});  // committed task 9 ending at cell 3 in 2 ticks
  const m2m::OneToOneProblem one = m2m::convert_one_to_one(w.problem);
  REQUIRE(one.robots.size() == 2);
  CHECK(one.robots[0].cell == 0);
  CHECK(one.robots[0].ready_tick == 100);
  CHECK(one.robots[0].capacity == 3);
  CHECK(one.robots[1].cell == 3);
  CHECK(one.robots[1].ready_tick == 102);
  CHECK(one.robots[1].capacity == 2);
}

TEST_CASE("one-to-one equals brute force and never reserves a cell twice", "[lnspbs]") {
  m2m::Rng rng(99);
  for (int instance = 0; instance < 200; ++instance) {
    const int h = 4, wd = 5;
    std::vector<m2m::Cell> obstacles;
    for (m2m::Cell c = 0; c < h * wd; ++c)
      if (m2m::uniform_real(rng) < 0.15) obstacles.push_back(c);
    World w = make_world(h, wd, obstacles);
    std::vector<m2m::Cell> passable;
    for (m2m::Cell c = 0; c < h * wd; ++c)
      if (w.grid->passable(c)) passable.push_back(c);
    auto random_set = [&](int max_size) {
      std::set<m2m::Cell> s;
      const int k = static_cast<int>(m2m::uniform_int(rng, 0, max_size));
      for (int i = 0; i < k; ++i)
        s.insert(passable[static_cast<std::size_t>(
            m2m::uniform_int(rng, 0, static_cast<std::int64_t>(passable.size()) - 1))]);
      return std::vector<m2m::Cell>(s.begin(), s.end());
    };
    const int tasks = static_cast<int>(m2m::uniform_int(rng, 1, 7));
    std::vector<int> ids(static_cast<std::size_t>(tasks));
    for (int i = 0; i < tasks; ++i) ids[static_cast<std::size_t>(i)] = 10 * i;
    std::shuffle(ids.begin(), ids.end(), rng);
    for (int i = 0; i < tasks; ++i)
      add_task(w.problem, ids[static_cast<std::size_t>(i)], random_set(4), random_set(5));
    INFO("instance " << instance);

    // Brute force: tasks by id, every (s, d) with both cells unused, lexicographic minimum of
    // (distance, s, d) over reachable pairs with s != d.
    std::vector<m2m::OneToOneTask> expected;
    std::set<m2m::Cell> used;
    std::vector<const m2m::FreeTaskView*> by_id;
    for (const auto& t : w.problem.tasks) by_id.push_back(&t);
    std::sort(by_id.begin(), by_id.end(), [](auto* a, auto* b) { return a->id < b->id; });
    for (const auto* t : by_id) {
      std::tuple<int, m2m::Cell, m2m::Cell> best{m2m::DistanceTable::kUnreachable, 0, 0};
      bool found = false;
      for (const m2m::Cell s : w.problem.cell_sets[static_cast<std::size_t>(t->start_set)])
        for (const m2m::Cell d :
             w.problem.cell_sets[static_cast<std::size_t>(t->destination_set)]) {
          if (s == d || used.count(s) || used.count(d)) continue;
          const int dist = (*w.dist)(s, d);
          if (dist == m2m::DistanceTable::kUnreachable) continue;
          if (!found || std::tuple{dist, s, d} < best) best = {dist, s, d};
          found = true;
        }
      if (!found) continue;
      used.insert(std::get<1>(best));
      used.insert(std::get<2>(best));
      expected.push_back({t->id, std::get<1>(best), std::get<2>(best), t->release_tick});
    }

    const m2m::OneToOneProblem one = m2m::convert_one_to_one(w.problem);
    REQUIRE(one.tasks.size() == expected.size());
    std::set<m2m::Cell> seen;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      CHECK(one.tasks[k].id == expected[k].id);
      CHECK(one.tasks[k].start == expected[k].start);
      CHECK(one.tasks[k].destination == expected[k].destination);
      CHECK(seen.insert(one.tasks[k].start).second);
      CHECK(seen.insert(one.tasks[k].destination).second);
    }
    // All converted tasks on one robot of unlimited room form a valid allocation.
    w.problem.beta = 100;
    w.problem.robots.push_back({passable[0], m2m::kNoTask, passable[0], 0});
    m2m::Sequences all(1);
    for (std::size_t k = 0; k < one.tasks.size(); ++k) all[0].push_back(static_cast<int>(k));
    CHECK(m2m::check_allocation(w.problem, m2m::to_allocation(one, all)) == "");
  }
}

TEST_CASE("one-to-one ablation rules: shared pairs wait, kept pairs stay", "[lnspbs]") {
  World w = make_world(3, 5);
  add_task(w.problem, 5, {0, 14}, {4, 10});
  add_task(w.problem, 2, {0}, {4, 1});
  SECTION("shared: a task whose best pair an earlier task holds waits") {
    World v = make_world(3, 5);
    add_task(v.problem, 5, {0, 14}, {1, 4});
    add_task(v.problem, 2, {0}, {1, 4});
    // Task 2 takes (0, 1). Task 5's own best is (0, 1) too (distance 1): it waits, where the
    // exclusive rule gives it the best pair left, (14, 4) at distance 2.
    const m2m::OneToOneProblem shared =
        m2m::convert_one_to_one(v.problem, m2m::ConversionRule::Shared);
    REQUIRE(shared.tasks.size() == 1);
    CHECK(std::tie(shared.tasks[0].id, shared.tasks[0].start, shared.tasks[0].destination) ==
          std::tuple{2, 0, 1});
    const m2m::OneToOneProblem exclusive = m2m::convert_one_to_one(v.problem);
    REQUIRE(exclusive.tasks.size() == 2);
    CHECK(std::tie(exclusive.tasks[1].id, exclusive.tasks[1].start,
                   exclusive.tasks[1].destination) == std::tuple{5, 14, 4});
  }
  SECTION("once: a kept pair survives a better pair appearing") {
    m2m::KeptPairs kept;
    m2m::OneToOneProblem one = m2m::convert_one_to_one(w.problem, m2m::ConversionRule::Once, &kept);
    REQUIRE(one.tasks.size() == 2);
    CHECK(kept == m2m::KeptPairs{{2, {0, 1}}, {5, {14, 4}}});
    // Task 2 is gone (allocated); task 5 now could take (0, 4) or (14, 4): it keeps (14, 4)
    // even when a closer destination 9 appears, where Exclusive takes (14, 9).
    m2m::AllocationProblem next = w.problem;
    next.tasks.erase(next.tasks.begin() + 1);
    next.cell_sets[1] = {4, 9, 10};
    one = m2m::convert_one_to_one(next, m2m::ConversionRule::Once, &kept);
    REQUIRE(one.tasks.size() == 1);
    CHECK(std::tie(one.tasks[0].start, one.tasks[0].destination) == std::tuple{14, 4});
    CHECK(kept == m2m::KeptPairs{{5, {14, 4}}});
    const m2m::OneToOneProblem fresh = m2m::convert_one_to_one(next);
    CHECK(std::tie(fresh.tasks[0].start, fresh.tasks[0].destination) == std::tuple{14, 9});
    // A kept cell that leaves the task's set forces a fresh conversion.
    next.cell_sets[1] = {9, 10};
    one = m2m::convert_one_to_one(next, m2m::ConversionRule::Once, &kept);
    CHECK(std::tie(one.tasks[0].start, one.tasks[0].destination) == std::tuple{14, 9});
    CHECK(kept == m2m::KeptPairs{{5, {14, 9}}});
  }
}
