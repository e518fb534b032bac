#include "alloc/m2m_allocator.hpp"

#include <algorithm>
#include <memory>

#include "alloc/candidate_bound.hpp"
#include "alloc/m2m_greedy.hpp"
#include "alloc/m2m_warm_start.hpp"

namespace m2m {

M2mParams read_m2m_params(ParamReader& reader, bool wsku) {
  M2mParams p;
  p.wsku = wsku;
  reader.read("beta", p.beta, 1, 1000);
  reader.read("remove", p.lns.remove, 1, 1000000);
  reader.read("w1", p.lns.w1, 0.0, 1e9);
  reader.read("w2", p.lns.w2, 0.0, 1e9);
  reader.read("t0", p.lns.t0, 1e-300, 1e300);
  reader.read("alpha", p.lns.alpha, 0.0, 1.0);
  reader.read("unallocated_penalty", p.lns.unallocated_penalty, 0.0, 1e12);
  reader.read("budget", p.budget);
  reader.read("incremental", p.incremental);
  reader.read("lns_per_change", p.lns_per_change, 1, 1000000);
  // Read and echoed only when given, so that the paper's method (no bound) keeps the parameter
  // echo of results files written before the key existed (they stay resumable and checkable).
  reader.read_if_given("candidates", p.candidates, 1, 1000000);
  if (wsku) {
    reader.read("w_b", p.w_b, 0.0, 1e9);
    reader.read("w_s", p.w_s, 0.0, 1e9);
  }
  return p;
}

CostWeights cost_weights(const M2mParams& params) {
  if (!params.wsku) return {1.0, 0.0, false};
  return {params.w_b, params.w_s, true};
}

Allocation allocate_m2m(const AllocationProblem& full, const M2mParams& params,
                        const Budget& budget, Rng& rng, PreviousAllocation* previous) {
  // The bounded problem has the same robots and tasks in the same order, so its allocation is
  // one of `full`.
  AllocationProblem bounded;
  if (params.candidates > 0) bounded = bound_candidates(full, params.candidates);
  const AllocationProblem& problem = params.candidates > 0 ? bounded : full;
  const CostModel model(problem, cost_weights(params));
  const GreedyContext context(model);
  LnsResult r;
  if (previous != nullptr && previous->valid) {
    // The search starts from the better of today's A_initial and the previous plan repaired (by
    // the objective the LNS minimises), so that a stale old plan never replaces a better fresh
    // one, and improvements found in earlier calls are carried over; a tie keeps the old plan
    // (fewer reassignments).
    WarmStart start = warm_start(problem, *previous);
    greedy_fill(context, start.plan);
    const Plan fresh = initial_plan(context);
    const double penalty = params.lns.unallocated_penalty;
    const bool keep_old =
        plan_objective(model, start.plan, penalty) <= plan_objective(model, fresh, penalty);
    Budget bounded = budget;
    bounded.iterations = std::min<std::int64_t>(
        budget.iterations, std::int64_t{params.lns_per_change} * start.changes);
    r = run_m2m_lns(context, params.lns, bounded, rng, keep_old ? &start.plan : &fresh);
  } else {
    r = run_m2m_lns(context, params.lns, budget, rng);
  }
  Allocation out = to_allocation(problem, r.plan);
  out.iterations = r.iterations;
  out.seconds = r.seconds;
  if (previous != nullptr) *previous = remember(problem, out);
  return out;
}

namespace {

class M2mAllocator : public Allocator {
 public:
  M2mAllocator(M2mParams params, nlohmann::json echo) : params_(params), echo_(std::move(echo)) {}
  Allocation allocate(const AllocationProblem& problem, const Budget& budget, Rng& rng) override {
    return allocate_m2m(problem, params_, budget, rng, params_.incremental ? &previous_ : nullptr);
  }
  Budget budget() const override { return params_.budget; }
  nlohmann::json params() const override { return echo_; }
  bool needs_sku_index() const override { return params_.wsku; }
  int beta() const override { return params_.beta; }

 private:
  M2mParams params_;
  nlohmann::json echo_;
  PreviousAllocation previous_;  // incremental mode: what the last call allocated
};

std::unique_ptr<Allocator> make(ParamReader& reader, bool wsku) {
  const M2mParams p = read_m2m_params(reader, wsku);
  return std::make_unique<M2mAllocator>(p, reader.echo());
}

}  // namespace

void register_m2m_allocators(AllocatorRegistry& registry) {
  registry.add({"m2m",
                "M2M (paper IV-A,B): decomposed greedy A_initial + LNS (Shaw removal, greedy "
                "repair, simulated annealing) on travel cost; incremental: true starts each call "
                "from the previous plan, lns_per_change LNS iterations per change; candidates: k keeps "
                "each task group's g + k - 1 cells nearest to the task's other end",
                [](ParamReader& r) { return make(r, false); }});
  registry.add({"m2m-wsku",
                "M2M-wSKU (paper IV-C): M2M with the SKU-distribution cost term (pick clustered "
                "items, store away from twins)",
                [](ParamReader& r) { return make(r, true); }});
}

}  // namespace m2m
