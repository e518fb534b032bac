#pragma once
// Records a lifelong run into a replay (replay/replay_format.hpp) as it runs: a TickObserver that,
// after every tick, compares the Simulation's robots and open tasks with their state after the
// previous tick and writes what changed as events, with each robot's cell and phase.
//  - a task id not seen before: Release (with its station for an inbound item);
//  - a task's robot, start or destination changed: Assign (or Unassign when it went back to the
//    free pool): the allocator's rounds cut every sequence back to the committed task and rebuild
//    it (DESIGN.md §2), so only real changes are written, not the round's repeats;
//  - a task picked since: Pick; a task gone: Drop (its robot's cell, where it was completed);
//  - a robot's committed task or its goal (start before the pick, destination after) changed:
//    Commit;
//  - the run's counters of failed planner calls, fallback plans and deadlock exchanges grew:
//    PlannerFailure, Fallback, Exchange with the increase.
// It only reads the Simulation, so results are the same with and without it (tests/test_replay).
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "replay/replay_format.hpp"
#include "sim/simulation.hpp"
#include "sim/tick_observer.hpp"

namespace m2m {

class RunRecorder : public TickObserver {
 public:
  // Takes frame 0 from `sim` as it is now (before its first step).
  RunRecorder(const Simulation& sim, nlohmann::json meta, int window_ticks,
              int keyframe_interval = 64);
  void after_tick(const Simulation& sim) override;
  // The replay's bytes, up to the last tick recorded (a failed run's replay ends at its failure).
  std::string finish() { return writer_.finish(); }
  std::int64_t frames() const { return writer_.frames(); }

 private:
  void add_frame(const Simulation& sim, const std::vector<ReplayEvent>& events);

  ReplayWriter writer_;
  std::map<int, TaskRecord> tasks_;  // open tasks after the previous tick
  std::vector<int> committed_;       // per robot, kNoTask when idle
  std::vector<Cell> goals_;
  std::int64_t failures_ = 0, fallbacks_ = 0, exchanges_ = 0;
  std::vector<Cell> cells_;  // scratch, per robot
  std::vector<RobotPhase> phases_;
};

}  // namespace m2m
