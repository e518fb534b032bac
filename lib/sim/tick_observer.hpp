#pragma once
// The seam through which a run is watched (issue 13: recorded replays). A Simulation with an
// observer calls `after_tick` once at the end of every step (after release, allocation, planning,
// the validated move and the picks and drops), with `tick()` already advanced. The observer reads
// the run through the Simulation's const accessors only, so it cannot change the run: a run with
// an observer gives the same results as one without. Without an observer (the default) the cost is
// one null-pointer test per tick.
//
// One hook rather than one per event (release, assignment, commit, pick, drop, planner failure):
// an observer that compares the state after a tick with the state after the previous one sees
// every change, including those made on paths a per-event hook could miss (deadlock exchanges),
// and the tick loop stays as it is. lib/replay/run_recorder.hpp is such an observer.
namespace m2m {

class Simulation;

class TickObserver {
 public:
  virtual ~TickObserver() = default;
  virtual void after_tick(const Simulation& sim) = 0;
};

}  // namespace m2m
