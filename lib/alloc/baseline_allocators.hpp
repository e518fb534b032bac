#pragma once
// The baseline allocator plugins (DESIGN.md §2; paper §V): `lns-pbs`, the paper's baseline after
// Xu et al. 2022 (lns_pbs.hpp), and `central`, the classic CENTRAL assignment of Ma et al. 2017
// (central.hpp). Parameters (YAML `methods.lns-pbs`), paper defaults:
//   lns-pbs: {beta: 3, remove: 2, budget: {iterations: 100, time_limit_s: 1.0},
//             conversion: exclusive}   (shared, once: ablations, one_to_one.hpp)
//   central: none (one task per robot, beta 1)
#include "alloc/allocator.hpp"

namespace m2m {

void register_baseline_allocators(AllocatorRegistry& registry);

}  // namespace m2m
