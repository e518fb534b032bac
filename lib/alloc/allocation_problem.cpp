#include "alloc/allocation_problem.hpp"

#include <algorithm>
#include <string>
#include <unordered_map>
#include <unordered_set>

namespace m2m {

std::string check_allocation(const AllocationProblem& problem, const Allocation& allocation) {
  if (allocation.sequences.size() != problem.robots.size())
    return "returned " + std::to_string(allocation.sequences.size()) + " sequences for " +
           std::to_string(problem.robots.size()) + " robots";
  std::unordered_map<int, const FreeTaskView*> tasks;
  for (const auto& t : problem.tasks) tasks[t.id] = &t;
  std::unordered_set<int> used_tasks;
  std::unordered_set<Cell> used_cells;
  auto in_set = [&](int set, Cell c) {
    const auto& s = problem.cell_sets[static_cast<std::size_t>(set)];
    return std::binary_search(s.begin(), s.end(), c);
  };
  for (std::size_t r = 0; r < allocation.sequences.size(); ++r) {
    const auto& seq = allocation.sequences[r];
    const int committed = problem.robots[r].committed_task != kNoTask ? 1 : 0;
    const std::string who = "robot " + std::to_string(r);
    if (static_cast<int>(seq.size()) + committed > problem.beta)
      return who + " holds " + std::to_string(seq.size() + committed) + " tasks, beta is " +
             std::to_string(problem.beta);
    for (const auto& a : seq) {
      const auto it = tasks.find(a.task);
      if (it == tasks.end())
        return who + " got task " + std::to_string(a.task) + ", which is not free";
      if (!used_tasks.insert(a.task).second)
        return "task " + std::to_string(a.task) + " is allocated twice";
      if (!in_set(it->second->start_set, a.start))
        return "task " + std::to_string(a.task) + ": start cell " + std::to_string(a.start) +
               " is not a valid start";
      if (!in_set(it->second->destination_set, a.destination))
        return "task " + std::to_string(a.task) + ": destination cell " +
               std::to_string(a.destination) + " is not a valid destination";
      if (!used_cells.insert(a.start).second)
        return "cell " + std::to_string(a.start) + " is used twice";
      if (!used_cells.insert(a.destination).second)
        return "cell " + std::to_string(a.destination) + " is used twice";
    }
  }
  return "";
}

}  // namespace m2m
