#pragma once
// The cost of one assignment for M2M and M2M-wSKU (paper §IV-A, §IV-C; DESIGN.md §2), split the
// way the decomposed greedy uses it:
//
//   cost(m, n, p, q) = approach(end_m, p) + service(n, p, q)
//   approach         = w_b * d(end_m, p)                                   (C_AS[m, p])
//   service          = w_b * d(p, q) + w_s * (start_term(n, p) + destination_term(n, q))
//
// d is the exact BFS distance. The SKU terms follow DESIGN.md (whose signs agree with the
// paper's prose; the paper's formula writes them the other way round): an outbound task gets
// +L1 distance from p to the second-nearest item of its SKU (the nearest is p itself), so
// clustered items are picked first; an inbound task gets -L1 distance from q to the nearest item
// of its SKU, so items are stored away from their twins; both are 0 when the SKU has <= 1 stored
// item, and 0 for plain M2M (w_s unused). Every cost is computed by exactly these expressions, in
// this order, by both the fast and the literal greedy, so their comparisons agree bit for bit.
// (With the paper's weights 1.0 / 0.25 every cost is a small multiple of 1/4, exact in double.)
#include <cstdint>
#include <limits>
#include <vector>

#include "alloc/allocation_problem.hpp"

namespace m2m {

struct CostWeights {
  double w_b = 1.0;
  double w_s = 0.0;
  bool use_sku = false;  // M2M-wSKU: needs AllocationProblem::skus
};

// One task of a sequence, by index into AllocationProblem::tasks (not by id).
struct Step {
  int task = -1;
  Cell start = kNoCell;
  Cell destination = kNoCell;
  friend bool operator==(const Step&, const Step&) = default;
};

// Per robot, the steps after its committed task (the working form of an Allocation).
struct Plan {
  std::vector<std::vector<Step>> steps;
  friend bool operator==(const Plan&, const Plan&) = default;
};

class CostModel {
 public:
  // Throws std::invalid_argument if use_sku is set and the problem has no SKU index.
  CostModel(const AllocationProblem& problem, const CostWeights& weights);

  const AllocationProblem& problem() const { return *problem_; }
  const CostWeights& weights() const { return weights_; }

  double approach_from(int distance) const { return weights_.w_b * distance; }
  double service_from(int distance, int term) const {
    return weights_.w_b * distance + weights_.w_s * term;
  }
  double approach(Cell from, Cell p) const { return approach_from(d(from, p)); }
  double service(int n, Cell p, Cell q) const {
    return service_from(d(p, q), start_term(n, p) + destination_term(n, q));
  }
  double cost(Cell from, int n, Cell p, Cell q) const {
    return approach(from, p) + service(n, p, q);
  }

  // SKU terms (0 without use_sku), memoized per (SKU, cell).
  int start_term(int n, Cell p) const;
  int destination_term(int n, Cell q) const;

  int d(Cell a, Cell b) const { return (*problem_->dist)(a, b); }

 private:
  const AllocationProblem* problem_;
  CostWeights weights_;
  // Memo per SKU, one entry per grid cell (kNotComputed until asked): a hash map was rehashed and
  // probed about 200,000 times an allocation call at 1,000 robots (every empty storage cell for
  // each SKU of an inbound task).
  static constexpr int kNotComputed = std::numeric_limits<int>::min();
  int& slot(std::vector<std::vector<int>>& table, int sku, Cell c) const;
  mutable std::vector<std::vector<int>> start_memo_, destination_memo_;
};

// Objective f (DESIGN.md §2): the sum of the costs of every allocated assignment along each
// sequence (travel legs, plus the SKU terms for M2M-wSKU) + `unallocated_penalty` per robot with
// an empty sequence (no committed task and nothing allocated).
double plan_objective(const CostModel& model, const Plan& plan, double unallocated_penalty);

// Where robot m's sequence ends after the steps of `plan`.
Cell plan_end(const AllocationProblem& problem, const Plan& plan, std::size_t m);

// Task indices -> ids; iterations and seconds are left 0.
Allocation to_allocation(const AllocationProblem& problem, const Plan& plan);

}  // namespace m2m
