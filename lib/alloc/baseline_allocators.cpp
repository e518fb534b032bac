#include "alloc/baseline_allocators.hpp"

#include "alloc/central.hpp"
#include "alloc/lns_pbs.hpp"

namespace m2m {

namespace {

class LnsPbsAllocator : public Allocator {
 public:
  LnsPbsAllocator(const LnsPbsParams& params, nlohmann::json echo)
      : params_(params), echo_(std::move(echo)) {}
  Allocation allocate(const AllocationProblem& problem, const Budget& budget, Rng& rng) override {
    return allocate_lns_pbs(problem, params_, budget, rng, &kept_);
  }
  Budget budget() const override { return params_.budget; }
  nlohmann::json params() const override { return echo_; }
  int beta() const override { return params_.beta; }

 private:
  LnsPbsParams params_;
  nlohmann::json echo_;
  KeptPairs kept_;  // ConversionRule::Once only
};

class CentralAllocator : public Allocator {
 public:
  Allocation allocate(const AllocationProblem& problem, const Budget&, Rng&) override {
    return allocate_central(problem);
  }
  nlohmann::json params() const override { return nlohmann::json::object(); }
  int beta() const override { return 1; }
};

}  // namespace

void register_baseline_allocators(AllocatorRegistry& registry) {
  registry.add({"lns-pbs",
                "the paper's baseline (Xu et al. 2022): tasks fixed to min-distance (s, d) pairs, "
                "Hungarian rounds, Shaw removal + regret-2 insertion on flowtime",
                [](ParamReader& reader) -> std::unique_ptr<Allocator> {
                  LnsPbsParams p;
                  reader.read("beta", p.beta, 1, 100);
                  reader.read("remove", p.remove, 1, 1000);
                  reader.read("budget", p.budget);
                  std::string conversion = "exclusive";
                  reader.read("conversion", conversion, {"exclusive", "shared", "once"});
                  if (conversion == "shared") p.conversion = ConversionRule::Shared;
                  if (conversion == "once") p.conversion = ConversionRule::Once;
                  return std::make_unique<LnsPbsAllocator>(p, reader.echo());
                }});
  registry.add({"central",
                "CENTRAL (Ma et al. 2017): idle robots matched to min-distance (s, d) tasks by one "
                "Hungarian assignment; one task per robot",
                [](ParamReader&) -> std::unique_ptr<Allocator> {
                  return std::make_unique<CentralAllocator>();
                }});
}

}  // namespace m2m
