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
  int& e = slot(start_memo_, t.sku, p);
  // The nearest same-SKU item is the one at p; the second-nearest measures the cluster.
  if (e == kNotComputed) e = problem_->skus->kth_nearest_distance(p, t.sku, 2);
  return e;
}

int CostModel::destination_term(int n, Cell q) const {
  if (!weights_.use_sku) return 0;
  const FreeTaskView& t = problem_->tasks[static_cast<std::size_t>(n)];
  if (t.type != TaskType::Inbound || problem_->skus->count(t.sku) <= 1) return 0;
  int& e = slot(destination_memo_, t.sku, q);
  if (e == kNotComputed) e = -problem_->skus->kth_nearest_distance(q, t.sku, 1);
  return e;
}

int& CostModel::slot(std::vector<std::vector<int>>& table, int sku, Cell c) const {
  if (table.size() <= static_cast<std::size_t>(sku))
    table.resize(static_cast<std::size_t>(sku) + 1);
  auto& row = table[static_cast<std::size_t>(sku)];
  if (row.empty()) row.assign(static_cast<std::size_t>(problem_->grid->size()), kNotComputed);
  return row[static_cast<std::size_t>(c)];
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
