// Every allocator of the project, registered explicitly (DESIGN.md §3).
#include "alloc/allocator.hpp"
#include "alloc/nearest.hpp"

namespace m2m {

void register_builtin_allocators(AllocatorRegistry& registry) {
  register_nearest_allocator(registry);
}

}  // namespace m2m
