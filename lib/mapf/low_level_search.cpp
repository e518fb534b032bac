#include "mapf/low_level_search.hpp"

#include <string>

#include "mapf/sipp.hpp"
#include "mapf/space_time_astar.hpp"

namespace m2m {

std::unique_ptr<LowLevelSearch> make_low_level_search(LowLevelKind kind, const Grid& grid,
                                                      const DistanceTable& dist) {
  if (kind == LowLevelKind::kSipp) return std::make_unique<Sipp>(grid, dist);
  return std::make_unique<SpaceTimeAStar>(grid, dist);
}

LowLevelKind read_low_level(ParamReader& reader) {
  std::string name = "sipp";
  reader.read("low_level", name, {"sipp", "astar"});
  return name == "astar" ? LowLevelKind::kAStar : LowLevelKind::kSipp;
}

}  // namespace m2m
