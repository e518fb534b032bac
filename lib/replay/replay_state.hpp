#pragma once
// The state a replay shows at one frame, rebuilt from frame 0 and the events up to it: the robots'
// cells, phases and goals, the items on storage and station cells, and the counts of completed
// tasks and failed planner calls. The C++ twin of what the viewer draws (experiments/viewer/), used
// by `m2m replay --at TICK`, the browser test, and the round-trip tests.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "replay/replay_format.hpp"
#include "warehouse/inventory.hpp"  // kNoTask

namespace m2m {

struct ReplayState {
  std::int64_t tick = 0;
  std::vector<Cell> cells;  // per robot
  std::vector<RobotPhase> phases;
  std::vector<int> committed;  // per robot: task id, kNoTask when idle
  std::vector<Cell> goals;     // per robot, kNoCell when none
  std::vector<int> items;      // per cell: SKU or -1
  std::int64_t completed = 0, planner_failures = 0;
};

// `frame` in [0, replay.frames.size()).
ReplayState replay_state_at(const Replay& replay, std::int64_t frame);

const char* to_string(RobotPhase phase);

// {"tick", "robots": [{"cell", "row", "col", "phase", "task", "goal"}], "items": [[cell, sku]],
//  "completed", "planner_failures"}.
nlohmann::json to_json(const ReplayState& state, const Grid& grid);

}  // namespace m2m
