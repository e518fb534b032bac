// PBS per call (DESIGN.md §2, §5; issue 3 "Performance"): one-shot instances as the simulation
// poses them, robots from distinct random home cells to distinct random endpoints.
//  - Full PBS on the 27x50 restricted layout, 40 robots: time per call (median, p95) and success
//    rate over 50 instances. Reference (DESIGN.md §5): Jiaoyang-Li/PBS 36 ms median with SIPP,
//    224 ms with space-time A*.
//  - Windowed PBS (w = h = 5, RHCR) on RHCR's kiva map with 60, 100 and 140 robots, goals random
//    endpoints: time per call and success rate (RHCR's PBS: about 29 ms at 60 robots).
// Each benchmark iteration solves the next instance; run with --benchmark_repetitions=1.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "grid/distance_table.hpp"
#include "grid/layouts.hpp"
#include "mapf/pbs.hpp"
#include "mapf/pbs_planner.hpp"
#include "util/rng.hpp"

namespace {

std::vector<m2m::Cell> draw_distinct(m2m::Rng& rng, std::vector<m2m::Cell> pool, int n) {
  std::vector<m2m::Cell> out;
  for (int i = 0; i < n && !pool.empty(); ++i) {
    const auto j = static_cast<std::size_t>(
        m2m::uniform_int(rng, 0, static_cast<std::int64_t>(pool.size()) - 1));
    out.push_back(pool[j]);
    pool[j] = pool.back();
    pool.pop_back();
  }
  return out;
}

struct Instance {
  std::vector<m2m::Cell> starts, goals;
};

std::vector<Instance> make_instances(const m2m::Grid& grid, int robots, int count,
                                     std::uint64_t seed) {
  std::vector<m2m::Cell> endpoints = grid.storage;
  endpoints.insert(endpoints.end(), grid.stations.begin(), grid.stations.end());
  std::vector<Instance> out;
  m2m::Rng rng(seed);
  for (int i = 0; i < count; ++i)
    out.push_back({draw_distinct(rng, grid.homes, robots), draw_distinct(rng, endpoints, robots)});
  return out;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(k, v.size() - 1)];
}

void run(benchmark::State& state, const m2m::Grid& grid, int robots, int window, int count) {
  const m2m::DistanceTable dist(grid);
  dist.build_endpoint_rows();
  const std::vector<Instance> instances = make_instances(grid, robots, count, 2024);
  const m2m::Budget budget = m2m::PbsParams{}.budget;  // the plugin's default: 1 s, 100k nodes
  std::vector<double> ms, cpu_ms;
  int solved = 0;
  double nodes = 0;
  std::size_t next = 0;
  for (auto _ : state) {
    const Instance& ins = instances[next++ % instances.size()];
    const std::clock_t cpu0 = std::clock();
    const m2m::PlanResult r =
        m2m::solve_pbs({&grid, &dist, ins.starts, ins.goals}, budget, m2m::PbsOptions{window});
    cpu_ms.push_back(1000.0 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC);
    ms.push_back(r.seconds * 1000.0);
    solved += r.success;
    nodes += static_cast<double>(r.nodes);
  }
  const double n = static_cast<double>(ms.size());
  state.counters["median_ms"] = percentile(ms, 0.5);
  state.counters["p95_ms"] = percentile(ms, 0.95);
  // CPU time too: on a shared machine wall time includes waiting for a core.
  state.counters["cpu_median_ms"] = percentile(cpu_ms, 0.5);
  state.counters["cpu_p95_ms"] = percentile(cpu_ms, 0.95);
  state.counters["success"] = solved / n;
  state.counters["nodes"] = nodes / n;
}

void PbsRestricted(benchmark::State& state) {
  const m2m::Grid grid = m2m::load_map_spec("restricted").grid;
  run(state, grid, static_cast<int>(state.range(0)), 0, 50);
}

void WindowedPbsKiva(benchmark::State& state) {
  const std::string path = std::string(M2M_MAPS_DIR) + "/rhcr_kiva.map";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError(("map file absent: " + path).c_str());
    for (auto _ : state) {
    }
    return;
  }
  const m2m::Grid grid = m2m::load_map_spec(path).grid;
  run(state, grid, static_cast<int>(state.range(0)), 5, 20);
}

BENCHMARK(PbsRestricted)->Arg(40)->Iterations(50)->Unit(benchmark::kMillisecond);
BENCHMARK(WindowedPbsKiva)
    ->Arg(60)
    ->Arg(100)
    ->Arg(140)
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond);

}  // namespace
