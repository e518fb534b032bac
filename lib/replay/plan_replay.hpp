#pragma once
// A one-shot MAPF plan as a replay (`m2m plan ... --replay FILE`), so that the viewer that plays
// lifelong runs shows it too. Frame t holds every robot's cell at time t (a robot stays at its
// goal after its path ends) up to the makespan; a robot is "to pickup" while it still has to
// move and "idle" once it has reached its goal for good; frame 0 has one Commit per robot naming
// its goal (task -1: a one-shot instance has no tasks).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "grid/grid.hpp"

namespace m2m {

std::string one_shot_replay(const Grid& grid, const std::vector<Cell>& starts,
                            const std::vector<Cell>& goals,
                            const std::vector<std::vector<Cell>>& paths, nlohmann::json meta);

}  // namespace m2m
