// Linear assignment and the LNS-PBS baseline.
//
// LAP/<n>: lib/alloc/linear_assignment on dense uniform random n x n, n = 100, 300, 1000.
// The matrices come from splitmix64 with seed n, entry (i, j) = the (i * n + j)-th draw mapped to
// [0, 1) as (x >> 11) * 2^-53; scripts/scipy_lap.py builds the same matrices and times SciPy's
// linear_sum_assignment on them, so the two are compared on identical input (the reported
// `cost` counter must match the script's).
//
// LNSPBS/restricted-27x50/M40_N120: 40 idle robots, 120 free tasks on the 27x50 restricted map at
// 30% fill (make_allocation_instance, seed 1). `convert` times the one-to-one conversion plus the
// Hungarian rounds; the main entry runs 10,000 LNS iterations from that initial solution and
// reports iterations per second; `allocate` is one whole call with the paper's budget
// {iterations: 100, time_limit_s: 1.0}.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <limits>

#include "alloc/linear_assignment.hpp"
#include "alloc/lns_pbs.hpp"
#include "sim/allocation_instance.hpp"

namespace {

Eigen::MatrixXd splitmix_matrix(int n) {
  std::uint64_t state = static_cast<std::uint64_t>(n);
  Eigen::MatrixXd m(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      z ^= z >> 31;
      m(i, j) = static_cast<double>(z >> 11) * 0x1.0p-53;
    }
  return m;
}

void LAP(benchmark::State& state) {
  const Eigen::MatrixXd cost = splitmix_matrix(static_cast<int>(state.range(0)));
  double total = 0.0;
  for (auto _ : state) {
    const auto result = m2m::solve_linear_assignment(cost);
    total = result ? result->cost : -1.0;
    benchmark::DoNotOptimize(total);
  }
  state.counters["cost"] = total;
}

BENCHMARK(LAP)->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond);

const m2m::AllocationInstance& restricted_instance() {
  static const m2m::AllocationInstance instance =
      m2m::make_allocation_instance("restricted", 40, 120, 0.3, 1);
  return instance;
}

void LnsPbsConvert(benchmark::State& state) {
  const m2m::AllocationProblem& problem = restricted_instance().problem;
  for (auto _ : state) {
    const m2m::OneToOneProblem one = m2m::convert_one_to_one(problem);
    benchmark::DoNotOptimize(m2m::hungarian_rounds(one));
    state.counters["tasks"] = static_cast<double>(one.tasks.size());
  }
}

void LnsPbsIterations(benchmark::State& state) {
  const m2m::OneToOneProblem one = m2m::convert_one_to_one(restricted_instance().problem);
  const m2m::Sequences initial = m2m::hungarian_rounds(one);
  std::int64_t iterations = 0;
  double seconds = 0.0, gain = 0.0;
  m2m::Rng rng(1);
  for (auto _ : state) {
    const m2m::LnsResult r = m2m::improve_lns_pbs(
        one, initial, 2, {10000, std::numeric_limits<double>::infinity()}, rng);
    iterations += r.iterations;
    seconds += r.seconds;
    gain = static_cast<double>(m2m::flowtime(one, initial) - r.flowtime);
  }
  state.counters["lns_iter_per_s"] = static_cast<double>(iterations) / seconds;
  state.counters["flowtime_gain"] = gain;
}

void LnsPbsAllocate(benchmark::State& state) {
  const m2m::AllocationProblem& problem = restricted_instance().problem;
  m2m::Rng rng(1);
  for (auto _ : state)
    benchmark::DoNotOptimize(m2m::allocate_lns_pbs(problem, {}, {100, 1.0}, rng));
}

BENCHMARK(LnsPbsConvert)
    ->Name("LNSPBS/restricted-27x50/M40_N120/convert")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(LnsPbsIterations)
    ->Name("LNSPBS/restricted-27x50/M40_N120")
    ->Unit(benchmark::kMillisecond);
BENCHMARK(LnsPbsAllocate)
    ->Name("LNSPBS/restricted-27x50/M40_N120/allocate")
    ->Unit(benchmark::kMillisecond);

}  // namespace
