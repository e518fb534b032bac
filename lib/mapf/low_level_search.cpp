#include "mapf/low_level_search.hpp"

#include "mapf/sipp.hpp"
#include "mapf/space_time_astar.hpp"

namespace m2m {

std::unique_ptr<LowLevelSearch> make_low_level_search(LowLevelKind kind, const Grid& grid,
                                                      const DistanceTable& dist) {
  if (kind == LowLevelKind::kSipp) return std::make_unique<Sipp>(grid, dist);
  return std::make_unique<SpaceTimeAStar>(grid, dist);
}

}  // namespace m2m
