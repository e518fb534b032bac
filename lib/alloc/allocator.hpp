#pragma once
// The allocator plugin interface and its registry (DESIGN.md §2, §3). An allocator is built from
// its parameter struct (parsed from the YAML `methods:` section, paper defaults) and called once
// per allocation round with an explicit budget and a seeded RNG.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "alloc/allocation_problem.hpp"
#include "util/budget.hpp"
#include "util/param_reader.hpp"
#include "util/registry.hpp"
#include "util/rng.hpp"

namespace m2m {

class Allocator {
 public:
  virtual ~Allocator() = default;
  virtual Allocation allocate(const AllocationProblem& problem, const Budget& budget, Rng& rng) = 0;
  // The budget configured in the method's parameters; the simulation passes it to allocate().
  virtual Budget budget() const { return {}; }
  // The resolved parameters (budget included), echoed into results.
  virtual nlohmann::json params() const = 0;
  // Whether the simulation must keep a SkuIndex up to date for this allocator.
  virtual bool needs_sku_index() const { return false; }
  // Maximum sequence length beta (the committed task included).
  virtual int beta() const { return 3; }
};

using AllocatorRegistry = Registry<Allocator>;  // Registry<Allocator> registry("method");

// Registers every allocator of the project (explicit, so static linking drops none).
void register_builtin_allocators(AllocatorRegistry& registry);

}  // namespace m2m
