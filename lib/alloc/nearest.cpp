#include "alloc/nearest.hpp"

#include <limits>
#include <unordered_set>

namespace m2m {

Allocation allocate_nearest(const AllocationProblem& problem) {
  const Stopwatch clock;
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
        const int to_start = dist(robot.cell, s);
        if (to_start >= best) continue;
        for (const Cell d : problem.cell_sets[static_cast<std::size_t>(task.destination_set)]) {
          if (d == s || used.count(d)) continue;
          const int cost = to_start + dist(s, d);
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
  out.seconds = clock.seconds();
  return out;
}

namespace {

class NearestAllocator : public Allocator {
 public:
  Allocation allocate(const AllocationProblem& problem, const Budget&, Rng&) override {
    return allocate_nearest(problem);
  }
  nlohmann::json params() const override { return nlohmann::json::object(); }
  int beta() const override { return 1; }
};

}  // namespace

void register_nearest_allocator(AllocatorRegistry& registry) {
  registry.add({"nearest",
                "each idle robot takes the free task with the closest cheapest (start, "
                "destination) pair; one task per robot (a simulation test baseline)",
                [](ParamReader&) -> std::unique_ptr<Allocator> {
                  return std::make_unique<NearestAllocator>();
                }});
}

}  // namespace m2m
