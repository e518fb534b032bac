#include "replay/replay_state.hpp"

namespace m2m {

ReplayState replay_state_at(const Replay& replay, std::int64_t frame) {
  const ReplayInfo& info = replay.info;
  ReplayState s;
  s.tick = frame;
  const auto n = static_cast<std::size_t>(info.robots);
  s.committed.assign(n, kNoTask);
  s.goals.assign(n, kNoCell);
  s.items.assign(static_cast<std::size_t>(info.grid.size()), -1);
  for (const auto& [c, sku] : info.initial_items) s.items[static_cast<std::size_t>(c)] = sku;
  for (std::int64_t f = 0; f <= frame; ++f) {
    for (const ReplayEvent& e : replay.frames[static_cast<std::size_t>(f)].events) {
      switch (e.type) {
        case ReplayEventType::Release:
          if (e.cell != kNoCell) s.items[static_cast<std::size_t>(e.cell)] = e.sku;
          break;
        case ReplayEventType::Pick:
          s.items[static_cast<std::size_t>(e.cell)] = -1;
          break;
        case ReplayEventType::Drop:
          ++s.completed;
          if (e.value == 0) s.items[static_cast<std::size_t>(e.cell)] = e.sku;
          break;
        case ReplayEventType::Commit:
          s.committed[static_cast<std::size_t>(e.robot)] = e.task;
          s.goals[static_cast<std::size_t>(e.robot)] = e.cell;
          break;
        case ReplayEventType::PlannerFailure:
          s.planner_failures += e.value;
          break;
        default:
          break;
      }
    }
  }
  const ReplayFrame& f = replay.frames[static_cast<std::size_t>(frame)];
  s.cells = f.cells;
  s.phases = f.phases;
  return s;
}

const char* to_string(RobotPhase phase) {
  switch (phase) {
    case RobotPhase::Idle:
      return "idle";
    case RobotPhase::ToPickup:
      return "to_pickup";
    case RobotPhase::Carrying:
      return "carrying";
  }
  return "?";
}

nlohmann::json to_json(const ReplayState& state, const Grid& grid) {
  nlohmann::json robots = nlohmann::json::array();
  for (std::size_t i = 0; i < state.cells.size(); ++i) {
    const Cell c = state.cells[i];
    robots.push_back({{"cell", c},
                      {"row", grid.row(c)},
                      {"col", grid.col(c)},
                      {"phase", to_string(state.phases[i])},
                      {"task", state.committed[i]},
                      {"goal", state.goals[i]}});
  }
  nlohmann::json items = nlohmann::json::array();
  for (std::size_t c = 0; c < state.items.size(); ++c)
    if (state.items[c] >= 0) items.push_back({c, state.items[c]});
  return {{"tick", state.tick},
          {"robots", robots},
          {"items", items},
          {"completed", state.completed},
          {"planner_failures", state.planner_failures}};
}

}  // namespace m2m
