// Replay size and speed at fleet scale (issue 13: "1,000 robots x 2,000 ticks <= 30 MB"). A
// lifelong run of 1,000 robots is beyond what PBS does in minutes, so this synthesizes one with the
// encoder: on the 61x100 open warehouse, 1,000 robots walk (each tick a robot moves with
// probability 0.8 to a random neighbour cell that was empty at the tick's start and that no other
// robot takes; so no vertex or swap conflict) and cycle through idle -> to pickup -> carrying with
// phases of 20 to 80 ticks, writing at each change the events the run recorder writes (release,
// assign and commit; pick and commit; drop and commit; a task moves an item between storage cells)
// (storage half full, so that every robot can hold an item and an empty cell) plus a reassignment
// per robot per tick with probability 0.6 (as many as the 40-robot M2M demo run has;
// docs/VIEWER.md). Reports the file size (counter "bytes") and the time to encode and to decode
// (with every check) the file. M2M_REPLAY_SAMPLE=PATH also writes the replay there
// (docs/VIEWER.md's frame-time measurement).
#include <benchmark/benchmark.h>

#include <array>
#include <cstdlib>
#include <string>
#include <vector>

#include "grid/layouts.hpp"
#include "replay/replay_format.hpp"
#include "util/rng.hpp"

namespace {

using namespace m2m;

Replay synthetic_fleet(int robots, int ticks) {
  Replay r;
  r.info.grid = load_map_spec("open-61x100").grid;
  const Grid& g = r.info.grid;
  r.info.robots = robots;
  r.info.skus = 30;
  r.info.meta = {{"kind", "lifelong"},
                 {"map", "open-61x100 (synthetic)"},
                 {"method", "synthetic"},
                 {"planner", "random walk"},
                 {"seed", 1},
                 {"density", 0.5},
                 {"agents", robots}};
  Rng rng(1);
  std::vector<Cell> endpoints(g.storage);
  endpoints.insert(endpoints.end(), g.stations.begin(), g.stations.end());
  const auto pick = [&](const std::vector<Cell>& v) {
    return v[static_cast<std::size_t>(
        uniform_int(rng, 0, static_cast<std::int64_t>(v.size()) - 1))];
  };
  for (const Cell c : g.storage)
    if (uniform_real(rng) < 0.5)
      r.info.initial_items.emplace_back(c, static_cast<int>(uniform_int(rng, 0, 29)));
  std::vector<Cell> free_cells;
  for (Cell c = 0; c < g.size(); ++c)
    if (g.passable(c)) free_cells.push_back(c);
  std::vector<char> taken(static_cast<std::size_t>(g.size()), 0);
  std::vector<Cell> cells;
  while (static_cast<int>(cells.size()) < robots) {
    const Cell c = pick(free_cells);
    if (taken[static_cast<std::size_t>(c)]) continue;
    taken[static_cast<std::size_t>(c)] = 1;
    cells.push_back(c);
  }
  r.info.homes = cells;
  std::vector<RobotPhase> phases(static_cast<std::size_t>(robots), RobotPhase::Idle);
  std::vector<int> until(static_cast<std::size_t>(robots), 0), job(until), sku(until);
  std::vector<Cell> a(until.size()), b(until.size());
  std::vector<int> items(static_cast<std::size_t>(g.size()), -1);
  for (const auto& [c, k] : r.info.initial_items) items[static_cast<std::size_t>(c)] = k;
  int task = 0;
  for (int t = 0; t <= ticks; ++t) {
    ReplayFrame f;
    if (t > 0) {
      std::vector<char> claimed(taken);
      for (int i = 0; i < robots; ++i) {
        const auto u = static_cast<std::size_t>(i);
        if (uniform_real(rng) < 0.8) {
          std::array<Cell, 4> nb{};
          const int n = g.neighbors(cells[u], nb);
          const Cell next = nb[static_cast<std::size_t>(uniform_int(rng, 0, n - 1))];
          if (!claimed[static_cast<std::size_t>(next)]) {
            claimed[static_cast<std::size_t>(next)] = 1;
            cells[u] = next;
          }
        }
        if (t >= until[u]) {
          using T = ReplayEventType;
          const int phase = (static_cast<int>(phases[u]) + 1) % 3;
          phases[u] = static_cast<RobotPhase>(phase);
          until[u] = t + static_cast<int>(uniform_int(rng, 20, 80));
          // A task moves an item from a storage cell to an empty one, so the fill stays put.
          const auto at = [&](Cell c) -> int& { return items[static_cast<std::size_t>(c)]; };
          if (phase == 1) {
            do a[u] = pick(g.storage);
            while (at(a[u]) < 0);
            do b[u] = pick(g.storage);
            while (at(b[u]) != -1);
            sku[u] = at(a[u]);
            at(a[u]) = -2;  // reserved until the pick
            at(b[u]) = -2;  // reserved until the drop
            job[u] = ++task;
            f.events.push_back({T::Release, -1, job[u], kNoCell, kNoCell, sku[u], 1});
            f.events.push_back({T::Assign, i, job[u], a[u], b[u], -1, 0});
          } else if (phase == 2) {
            at(a[u]) = -1;
            f.events.push_back({T::Pick, i, job[u], a[u], kNoCell, sku[u], 0});
          } else {
            at(b[u]) = sku[u];
            f.events.push_back({T::Drop, i, job[u], b[u], kNoCell, sku[u], 0});
          }
          const Cell goal = phase == 1 ? a[u] : phase == 2 ? b[u] : kNoCell;
          f.events.push_back({T::Commit, i, phase ? job[u] : -1, goal, kNoCell, -1, 0});
        } else if (uniform_real(rng) < 0.6) {
          f.events.push_back(
              {ReplayEventType::Assign, i, job[u], pick(endpoints), pick(endpoints), -1, 0});
        }
      }
      std::fill(taken.begin(), taken.end(), 0);
      for (const Cell c : cells) taken[static_cast<std::size_t>(c)] = 1;
    }
    f.cells = cells;
    f.phases = phases;
    r.frames.push_back(std::move(f));
  }
  return r;
}

const Replay& fleet() {
  static const Replay r = [] {
    Replay s = synthetic_fleet(1000, 2000);
    if (const char* path = std::getenv("M2M_REPLAY_SAMPLE"))
      write_replay_file(path, encode_replay(s));
    return s;
  }();
  return r;
}

void BM_ReplayEncode_1000x2000(benchmark::State& state) {
  const Replay& r = fleet();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string out = encode_replay(r);
    bytes = out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_ReplayEncode_1000x2000)->Unit(benchmark::kMillisecond);

void BM_ReplayDecode_1000x2000(benchmark::State& state) {
  const std::string bytes = encode_replay(fleet());
  for (auto _ : state) {
    const Replay back = decode_replay(bytes, "synthetic");
    benchmark::DoNotOptimize(back.frames.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes.size());
}
BENCHMARK(BM_ReplayDecode_1000x2000)->Unit(benchmark::kMillisecond);

}  // namespace
