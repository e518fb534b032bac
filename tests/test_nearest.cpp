// The `nearest` allocator (alloc/nearest.hpp) against its literal rule, written out here as the
// oracle: every idle robot in order scans every free task, start and destination and keeps the
// first strictly cheaper d(robot, s) + d(s, d). The allocator groups tasks by cell sets and keeps
// each start's cheapest destination; the choices must be identical, ties included.
#include <catch2/catch.hpp>
#include <limits>
#include <unordered_set>

#include "alloc/nearest.hpp"
#include "m2m_reference.hpp"

using namespace m2m;

namespace {

Allocation literal_nearest(const AllocationProblem& problem) {
  Allocation out;
  out.sequences.resize(problem.robots.size());
  std::vector<char> task_taken(problem.tasks.size(), 0);
  std::unordered_set<Cell> used;
  const DistanceTable& dist = *problem.dist;
  for (std::size_t r = 0; r < problem.robots.size(); ++r) {
    const RobotView& robot = problem.robots[r];
    if (robot.committed_task != kNoTask || problem.beta < 1) continue;
    int best = std::numeric_limits<int>::max();
    Assignment choice;
    std::size_t choice_index = 0;
    for (std::size_t n = 0; n < problem.tasks.size(); ++n) {
      if (task_taken[n]) continue;
      const FreeTaskView& task = problem.tasks[n];
      for (const Cell s : problem.cell_sets[static_cast<std::size_t>(task.start_set)]) {
        if (used.count(s)) continue;
        for (const Cell d : problem.cell_sets[static_cast<std::size_t>(task.destination_set)]) {
          if (d == s || used.count(d)) continue;
          const int cost = dist(robot.cell, s) + dist(s, d);
          if (cost < best) {
            best = cost;
            choice = {task.id, s, d};
            choice_index = n;
          }
        }
      }
    }
    if (choice.task == kNoTask) continue;
    task_taken[choice_index] = 1;
    used.insert(choice.start);
    used.insert(choice.destination);
    out.sequences[r].push_back(choice);
  }
  return out;
}

// `count` random instances of `shape`: the allocator's choices equal the literal rule's.
void require_literal_on_random(std::uint64_t seed, const test::RandomInstanceShape& shape,
                               int count) {
  Rng rng(seed);
  for (int k = 0; k < count; ++k) {
    const test::RandomInstance in = test::random_instance(rng, shape);
    const Allocation fast = allocate_nearest(in.problem);
    const Allocation literal = literal_nearest(in.problem);
    INFO("instance " << k);
    REQUIRE(fast.sequences == literal.sequences);
  }
}

}  // namespace

TEST_CASE("nearest equals its literal rule on random instances", "[nearest]") {
  test::RandomInstanceShape shape;
  shape.max_robots = 10;
  shape.max_tasks = 16;
  shape.max_sets = 4;  // few sets: many tasks share them, which is what the grouping exploits
  require_literal_on_random(4242, shape, 400);
}

TEST_CASE("nearest equals its literal rule when destinations run past a start's head",
          "[nearest]") {
  // Large shared destination sets and many robots: commits take more than a head's 32 nearest
  // destinations of a start, so heads are rebuilt (doubled) from the unused cells, and a few
  // small sets run out of destinations altogether.
  test::RandomInstanceShape shape;
  shape.max_height = 24;
  shape.max_width = 24;
  shape.max_robots = 120;
  shape.max_tasks = 120;
  shape.max_sets = 3;
  shape.max_set_size = 200;
  require_literal_on_random(77, shape, 30);
}
