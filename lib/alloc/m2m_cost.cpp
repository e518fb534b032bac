#include "alloc/m2m_cost.hpp"

#include <stdexcept>

namespace m2m {

CostModel::CostModel(const AllocationProblem& problem, const CostWeights& weights)
    : problem_(&problem), weights_(weights) {
  if (!problem.dist) throw std::invalid_argument("CostModel: the problem has no distance table");
  if (weights.use_sku && (!problem.skus || !problem.grid))
    throw std::invalid_argument("CostModel: M2M-wSKU needs the problem's SKU index and grid");
}

int CostModel::start_term(int n, Cell p) const {
  if (!weights_.use_sku) return 0;
  const FreeTaskView& t = problem_->tasks[static_cast<std::size_t>(n)];
  if (t.type != TaskType::Outbound || problem_->skus->count(t.sku) <= 1) return 0;
  const std::int64_t key = std::int64_t{t.sku} * problem_->grid->size() + p;
  const auto [it, fresh] = start_memo_.try_emplace(key, 0);
  // The nearest same-SKU item is the one at p; the second-nearest measures the cluster.
  if (fresh) it->second = problem_->skus->kth_nearest_distance(p, t.sku, 2);
  return it->second;
}

int CostModel::destination_term(int n, Cell q) const {
  if (!weights_.use_sku) return 0;
  const FreeTaskView& t = problem_->tasks[static_cast<std::size_t>(n)];
  if (t.type != TaskType::Inbound || problem_->skus->count(t.sku) <= 1) return 0;
  const std::int64_t key = std::int64_t{t.sku} * problem_->grid->size() + q;
  const auto [it, fresh] = destination_memo_.try_emplace(key, 0);
  if (fresh) it->second = -problem_->skus->kth_nearest_distance(q, t.sku, 1);
  return it->second;
}

Cell plan_end(const AllocationProblem& problem, const Plan& plan, std::size_t m) {
  const auto& steps = plan.steps[m];
  return steps.empty() ? problem.robots[m].sequence_end : steps.back().destination;
}

double plan_objective(const CostModel& model, const Plan& plan, double unallocated_penalty) {
  const AllocationProblem& problem = model.problem();
  double f = 0.0;
  for (std::size_t m = 0; m < plan.steps.size(); ++m) {
    Cell end = problem.robots[m].sequence_end;
    for (const Step& s : plan.steps[m]) {
      f += model.cost(end, s.task, s.start, s.destination);
      end = s.destination;
    }
    if (plan.steps[m].empty() && problem.robots[m].committed_task == kNoTask)
      f += unallocated_penalty;
  }
  return f;
}

Allocation to_allocation(const AllocationProblem& problem, const Plan& plan) {
  Allocation out;
  out.sequences.resize(plan.steps.size());
  for (std::size_t m = 0; m < plan.steps.size(); ++m)
    for (const Step& s : plan.steps[m])
      out.sequences[m].push_back(
          {problem.tasks[static_cast<std::size_t>(s.task)].id, s.start, s.destination});
  return out;
}

}  // namespace m2m
