// Every allocator of the project, registered explicitly (DESIGN.md §3).
#include "alloc/allocator.hpp"
#include "alloc/baseline_allocators.hpp"
#include "alloc/m2m_allocator.hpp"
#include "alloc/nearest.hpp"

namespace m2m {

void register_builtin_allocators(AllocatorRegistry& registry) {
  register_nearest_allocator(registry);
  register_baseline_allocators(registry);
  register_m2m_allocators(registry);
}

}  // namespace m2m
