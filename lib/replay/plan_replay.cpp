#include "replay/plan_replay.hpp"

#include <algorithm>

#include "replay/replay_format.hpp"

namespace m2m {

std::string one_shot_replay(const Grid& grid, const std::vector<Cell>& starts,
                            const std::vector<Cell>& goals,
                            const std::vector<std::vector<Cell>>& paths, nlohmann::json meta) {
  ReplayInfo info;
  info.grid = grid;
  info.robots = static_cast<int>(starts.size());
  info.meta = std::move(meta);
  info.meta["kind"] = "one-shot";
  info.homes.assign(starts.size(), kNoCell);
  std::size_t makespan = 0;
  for (const auto& p : paths) makespan = std::max(makespan, p.empty() ? 0 : p.size() - 1);
  // The last time a robot's cell changes; from then on it is idle at its goal.
  std::vector<std::size_t> arrives(starts.size(), 0);
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (std::size_t t = 1; t < paths[i].size(); ++t)
      if (paths[i][t] != paths[i][t - 1]) arrives[i] = t;
  ReplayWriter w(info);
  std::vector<Cell> cells(starts);
  std::vector<RobotPhase> phases(starts.size());
  for (std::size_t t = 0; t <= makespan; ++t) {
    std::vector<ReplayEvent> events;
    for (std::size_t i = 0; i < starts.size(); ++i) {
      const auto& p = paths.size() > i ? paths[i] : std::vector<Cell>{};
      if (!p.empty()) cells[i] = p[std::min(t, p.size() - 1)];
      phases[i] = t < arrives[i] ? RobotPhase::ToPickup : RobotPhase::Idle;
      if (t == 0)
        events.push_back(
            {ReplayEventType::Commit, static_cast<int>(i), -1, goals[i], kNoCell, -1, 0});
    }
    w.add_frame(cells, phases, events);
  }
  return w.finish();
}

}  // namespace m2m
