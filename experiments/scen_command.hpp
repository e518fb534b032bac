#pragma once
// `m2m scen MAP -n N -k COUNT [--seed S] -o DIR` (issue 11): writes COUNT one-shot MAPF instances
// for `m2m plan` and for other solvers. Each instance has N robots from distinct random home
// cells to distinct random endpoint cells ('e' or 's'), MovingAI .scen format
// (mapf/scen.hpp); instance i draws from derive_seed(S, i), so it does not depend on COUNT. The map
// is written beside them as a MovingAI .map (grid/map_io.hpp), which public solvers read.
// Files: DIR/<map>.map and DIR/<map>-<N>-<i>.scen, i = 1..COUNT, <map> the map's name without
// extension (restricted-61x100, rhcr_kiva).
#include <cstdint>
#include <string>

namespace m2m {

// Returns 0; bad input (map spec, too many robots, an unwritable DIR) throws InputError.
int run_scen_command(const std::string& map, int n, int count, std::uint64_t seed,
                     const std::string& out_dir);

}  // namespace m2m
