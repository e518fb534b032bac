#pragma once
// The `pibt` planner plugin (issue 12): one PIBT step per call (mapf/pibt.hpp). Every robot's path
// is [its cell now, its cell next tick] (a robot that stays has [c, c]) and the plan is valid for
// one tick, so the simulation calls the planner every tick (sim/simulation.cpp: tick >=
// valid_until replans). PIBT never fails: every call returns a collision-free step.
//
// The planner object carries PIBT's priorities from one call to the next, so it must follow one
// fleet: the runner makes one planner per run, and robot i of a call is robot i of the next. A call
// with a different robot count starts the priorities over. The budget is unused (a step is not an
// anytime search).
#include <cstdint>
#include <memory>
#include <optional>

#include "mapf/pibt.hpp"
#include "mapf/planner.hpp"
#include "util/param_reader.hpp"

namespace m2m {

struct PibtParams {
  int window = 1;  // planned ticks; only 1 is supported (PIBT plans one step at a time)
  bool swap = true;
  std::int64_t seed = 0;  // tie-breaking stream
};

// Reads {window, swap, seed}; window other than 1 is an InputError.
PibtParams read_pibt_params(ParamReader& reader);

class PibtPlanner : public Planner {
 public:
  explicit PibtPlanner(PibtParams params, nlohmann::json echo = {});
  PlanResult plan(const PlanningProblem& problem, const Budget& budget) override;
  nlohmann::json params() const override { return echo_; }

 private:
  PibtParams params_;
  nlohmann::json echo_;
  // Made on the first call, for that call's grid and distance table; a new grid makes a new one.
  std::unique_ptr<Pibt> pibt_;
  const Grid* grid_ = nullptr;
};

void register_pibt_planner(PlannerRegistry& registry);

}  // namespace m2m
