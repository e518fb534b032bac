// DistanceTable: time to build every endpoint row, and lookups per second.
#include <benchmark/benchmark.h>

#include "grid/distance_table.hpp"
#include "grid/layouts.hpp"
#include "util/rng.hpp"

namespace {

void BuildEndpointRows(benchmark::State& state, const char* spec) {
  const m2m::Grid grid = m2m::load_map_spec(spec).grid;
  for (auto _ : state) {
    m2m::DistanceTable table(grid);
    table.build_endpoint_rows();
    benchmark::DoNotOptimize(table.rows_built());
    state.counters["rows"] = static_cast<double>(table.rows_built());
    state.counters["MB"] = static_cast<double>(table.bytes()) / 1e6;
  }
}

void Lookup(benchmark::State& state, const char* spec) {
  const m2m::Grid grid = m2m::load_map_spec(spec).grid;
  m2m::DistanceTable table(grid);
  table.build_endpoint_rows();
  std::vector<m2m::Cell> from, to;
  m2m::Rng rng(1);
  std::vector<m2m::Cell> passable;
  for (m2m::Cell c = 0; c < grid.size(); ++c)
    if (grid.passable(c)) passable.push_back(c);
  std::vector<m2m::Cell> endpoints = grid.storage;
  endpoints.insert(endpoints.end(), grid.stations.begin(), grid.stations.end());
  for (int i = 0; i < 4096; ++i) {
    from.push_back(passable[static_cast<std::size_t>(
        m2m::uniform_int(rng, 0, static_cast<std::int64_t>(passable.size()) - 1))]);
    to.push_back(endpoints[static_cast<std::size_t>(
        m2m::uniform_int(rng, 0, static_cast<std::int64_t>(endpoints.size()) - 1))]);
  }
  std::size_t i = 0;
  long sum = 0;
  for (auto _ : state) {
    sum += table(from[i & 4095], to[i & 4095]);
    ++i;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK_CAPTURE(BuildEndpointRows, restricted_27x50, "restricted")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BuildEndpointRows, restricted_61x100, "restricted-61x100")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BuildEndpointRows, restricted_125x150, "restricted-125x150")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(Lookup, restricted_27x50, "restricted");
BENCHMARK_CAPTURE(Lookup, restricted_61x100, "restricted-61x100");

}  // namespace
