// Allocation on live simulation states (issue 23): Allocate/<method>/<map>/<robots>/live.
//
// The tick-0 instances of m2m_bench (Allocate/<method>/.../1000) have every robot free at its
// home and a fresh task pool; a running simulation has robots mid-task with committed tasks and
// sequence ends far from their cells, and a pool shaped by what was served. What the simulation
// pays per call is measured here: the method itself drives a simulation of the scale sweep's
// setting (configs/scale.yaml: warehouse-20-40-10-2-1, 30% fill, 10 tasks per tick and 120 open
// tasks per 100 robots, pibt) for kWarmupTicks ticks with the sweep's budget of 100 LNS
// iterations (no time limit), and the allocation call at tick kWarmupTicks is timed, repeated on
// that very state (the problem and everything it points to are live inside the call; each
// repetition starts from the same seeded RNG). The warm-up is not timed.
// `m2m@a_initial` is m2m with 0 LNS iterations (A_initial alone; its own warm-up, so its state
// differs slightly from m2m's); a label ending in kN (`m2m@k16`, `m2m@a_initial_k16`) adds the
// candidate bound `candidates: N` (alloc/candidate_bound.hpp), also with its own warm-up.
// Counters: mean_ms / min_ms per call (wall; the CPU column is the figure on a loaded machine),
// the state's free tasks and distinct start cells.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <memory>
#include <string>

#include "alloc/allocator.hpp"
#include "grid/map_io.hpp"
#include "mapf/planner.hpp"
#include "sim/simulation.hpp"
#include "sim/warehouse.hpp"
#include "util/data_dir.hpp"

namespace {

using namespace m2m;

constexpr std::int64_t kWarmupTicks = 50;
const std::string kWarehouseMap = data_dir() + "/maps/movingai/warehouse-20-40-10-2-1.map";

// Forwards to the method; at tick `at` it runs the benchmark loop on the call's own problem
// before answering as usual.
class TimedAtTick : public Allocator {
 public:
  TimedAtTick(Allocator& inner, std::int64_t at, benchmark::State& state)
      : inner_(inner), at_(at), state_(&state) {}
  Allocation allocate(const AllocationProblem& problem, const Budget& budget, Rng& rng) override {
    if (problem.now == at_ && state_ != nullptr) {
      time_calls(problem, budget, rng);
      state_ = nullptr;
    }
    return inner_.allocate(problem, budget, rng);
  }
  Budget budget() const override { return inner_.budget(); }
  nlohmann::json params() const override { return inner_.params(); }
  bool needs_sku_index() const override { return inner_.needs_sku_index(); }
  int beta() const override { return inner_.beta(); }
  bool timed() const { return state_ == nullptr; }

 private:
  void time_calls(const AllocationProblem& problem, const Budget& budget, const Rng& rng) {
    double sum = 0, least = 1e300;
    int calls = 0;
    for (auto _ : *state_) {
      Rng copy = rng;
      const auto t0 = std::chrono::steady_clock::now();
      Allocation a = inner_.allocate(problem, budget, copy);
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      benchmark::DoNotOptimize(a);
      sum += s;
      least = std::min(least, s);
      ++calls;
    }
    std::set<Cell> starts;  // distinct start cells of the free tasks
    for (const FreeTaskView& t : problem.tasks) {
      const auto& cells = problem.cell_sets[static_cast<std::size_t>(t.start_set)];
      starts.insert(cells.begin(), cells.end());
    }
    state_->counters["mean_ms"] = 1e3 * sum / calls;
    state_->counters["min_ms"] = 1e3 * least;
    state_->counters["free_tasks"] = static_cast<double>(problem.tasks.size());
    state_->counters["start_cells"] = static_cast<double>(starts.size());
  }

  Allocator& inner_;
  std::int64_t at_;
  benchmark::State* state_;
};

void live_allocate(benchmark::State& state, const std::string& method, int robots) {
  if (!std::filesystem::exists(kWarehouseMap)) {
    state.SkipWithError(("missing " + kWarehouseMap +
                         " (the MovingAI maps under the data root M2M_DATA_DIR; README.md, "
                         "section Data)")
                            .c_str());
    return;
  }
  static std::unique_ptr<Warehouse> warehouse;
  if (!warehouse) warehouse = std::make_unique<Warehouse>(load_map_file(kWarehouseMap).grid);
  AllocatorRegistry allocators("method");
  PlannerRegistry planners("planner");
  register_builtin_allocators(allocators);
  register_builtin_planners(planners);
  // The sweep's budget, for the methods that take one. Labels: "a_initial" for 0 LNS iterations
  // (A_initial alone, so that the two halves of a call can be told apart) and a trailing "kN" for
  // `candidates: N`, e.g. "m2m@a_initial_k16".
  const std::size_t at = method.find('@');
  const std::string base = method.substr(0, at);
  const std::string label = at == std::string::npos ? "" : method.substr(at + 1);
  const std::size_t k = label.rfind('k');
  YAML::Node params;
  if (base != "central" && base != "nearest")
    params["budget"]["iterations"] = label.starts_with("a_initial") ? 0 : 100;
  if (k != std::string::npos && k + 1 < label.size() &&
      label.find_first_not_of("0123456789", k + 1) == std::string::npos)
    params["candidates"] = std::stoi(label.substr(k + 1));
  const std::unique_ptr<Allocator> inner = allocators.make(base, params, "bench", "methods." + base);
  const std::unique_ptr<Planner> planner =
      planners.make("pibt", YAML::Node(), "bench", "planner");
  TimedAtTick timed(*inner, kWarmupTicks, state);
  SimParams p;
  p.ticks = kWarmupTicks + 1;
  p.agents = robots;
  p.density = 0.3;
  p.tasks.release_per_tick = robots * 10 / 100;
  p.tasks.max_active = robots * 120 / 100;
  p.seed = 1;
  p.allocator_name = method;
  Simulation sim(*warehouse, timed, *planner, p);
  while (!timed.timed() && sim.tick() <= kWarmupTicks) sim.step();
  if (!timed.timed()) state.SkipWithError("the method was not called at the timed tick");
}

void register_all() {
  for (const int robots : {1000})
    for (const std::string method :
         {"m2m", "m2m@a_initial", "m2m@k4", "m2m@k16", "m2m@a_initial_k16", "m2m-wsku",
          "m2m-wsku@k16", "m2m-wsku@a_initial_k16", "lns-pbs", "central", "nearest"})
      benchmark::RegisterBenchmark(
          ("Allocate/" + method + "/warehouse-20-40-10-2-1/" + std::to_string(robots) + "/live")
              .c_str(),
          [method, robots](benchmark::State& s) { live_allocate(s, method, robots); })
          ->Unit(benchmark::kMillisecond)
          ->Iterations(5)
          ->UseRealTime();
}

const bool registered = (register_all(), true);

}  // namespace
