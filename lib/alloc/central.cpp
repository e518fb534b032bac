#include "alloc/central.hpp"

#include "alloc/linear_assignment.hpp"
#include "alloc/one_to_one.hpp"
#include "util/budget.hpp"

namespace m2m {

Allocation allocate_central(const AllocationProblem& problem) {
  const Stopwatch clock;
  Allocation out;
  out.sequences.resize(problem.robots.size());
  std::vector<int> idle;
  for (std::size_t r = 0; r < problem.robots.size(); ++r)
    if (problem.robots[r].committed_task == kNoTask && problem.beta >= 1)
      idle.push_back(static_cast<int>(r));
  if (idle.empty() || problem.tasks.empty()) {
    out.seconds = clock.seconds();
    return out;
  }
  const OneToOneProblem one = convert_one_to_one(problem);
  if (one.tasks.empty()) {
    out.seconds = clock.seconds();
    return out;
  }
  const DistanceTable& dist = *problem.dist;
  // Unreachable pairs get a finite penalty (the assignment stays complete) and are dropped.
  const double unreachable = 1e12;
  Eigen::MatrixXd cost(static_cast<Eigen::Index>(idle.size()),
                       static_cast<Eigen::Index>(one.tasks.size()));
  for (std::size_t j = 0; j < one.tasks.size(); ++j) {
    const OneToOneTask& t = one.tasks[j];
    const int leg = dist(t.start, t.destination);
    for (std::size_t i = 0; i < idle.size(); ++i) {
      const int to_start =
          dist(problem.robots[static_cast<std::size_t>(idle[i])].sequence_end, t.start);
      cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          to_start == DistanceTable::kUnreachable || leg == DistanceTable::kUnreachable
              ? unreachable
              : static_cast<double>(to_start + leg);
    }
  }
  const auto assignment = solve_linear_assignment(cost);
  if (assignment) {
    for (std::size_t i = 0; i < idle.size(); ++i) {
      const int j = assignment->column_of_row[i];
      if (j < 0 || cost(static_cast<Eigen::Index>(i), j) >= unreachable) continue;
      const OneToOneTask& t = one.tasks[static_cast<std::size_t>(j)];
      out.sequences[static_cast<std::size_t>(idle[i])].push_back({t.id, t.start, t.destination});
    }
  }
  out.seconds = clock.seconds();
  return out;
}

}  // namespace m2m
