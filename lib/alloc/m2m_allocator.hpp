#pragma once
// The `m2m` and `m2m-wsku` allocator plugins (paper §IV-A..C; DESIGN.md §2): A_initial by the
// decomposed greedy (m2m_greedy.hpp), improved by LNS (m2m_lns.hpp) within the budget, with the
// plain travel cost or the SKU-distribution cost (m2m_cost.hpp).
//
// Where the authors' code differs, this project follows the paper: Shaw removal by relatedness
// (their code sorts by task id) of N_remove = 3 tasks (their code removes 2), and w_s = 0.25 for
// M2M-wSKU (their run scripts set w_s = 0, which makes it plain M2M).
//
// The sequence limit used by allocate() is AllocationProblem::beta, which the simulation sets from
// beta(); beta is also a parameter here so that a config can change it.
#include <nlohmann/json.hpp>

#include "alloc/allocator.hpp"
#include "alloc/m2m_cost.hpp"
#include "alloc/m2m_lns.hpp"
#include "alloc/m2m_warm_start.hpp"
#include "util/budget.hpp"
#include "util/param_reader.hpp"

namespace m2m {

struct M2mParams {
  int beta = 3;
  LnsParams lns;  // remove 3, w1 9, w2 3, t0 1.0, alpha 0.99, unallocated_penalty 5.0
  Budget budget{100, 1.0};
  // Incremental M2M (m2m_warm_start.hpp): start each call from the previous call's plan and run
  // at most lns_per_change LNS iterations per change (within the budget).
  bool incremental = false;
  int lns_per_change = 2;
  // The candidate bound (candidate_bound.hpp): 0 = every cell of every set (the paper's), else
  // each task group keeps the g + k - 1 cells of each set nearest to the task's other end.
  int candidates = 0;
  // M2M-wSKU only.
  bool wsku = false;
  double w_b = 1.0;
  double w_s = 0.25;
};

// Reads the parameters (defaults are the paper's); the wSKU weights are keys of m2m-wsku only.
M2mParams read_m2m_params(ParamReader& reader, bool wsku);

CostWeights cost_weights(const M2mParams& params);

// One allocation round: A_initial + LNS. Iterations and seconds are reported in the result.
// With `previous` (incremental mode) the round starts from the previous round's plan instead,
// and `previous` is updated for the next round.
Allocation allocate_m2m(const AllocationProblem& problem, const M2mParams& params,
                        const Budget& budget, Rng& rng, PreviousAllocation* previous = nullptr);

void register_m2m_allocators(AllocatorRegistry& registry);

}  // namespace m2m
