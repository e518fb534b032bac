#include "alloc/one_to_one.hpp"

#include <algorithm>
#include <numeric>

namespace m2m {

namespace {

bool contains(const std::vector<Cell>& sorted, Cell c) {
  return std::binary_search(sorted.begin(), sorted.end(), c);
}

}  // namespace

OneToOneProblem convert_one_to_one(const AllocationProblem& problem, ConversionRule rule,
                                   KeptPairs* kept) {
  OneToOneProblem out;
  out.dist = problem.dist;
  for (const RobotView& r : problem.robots) {
    const int committed = r.committed_task != kNoTask ? 1 : 0;
    out.robots.push_back(
        {r.sequence_end, problem.now + r.ready_in, std::max(0, problem.beta - committed)});
  }

  Cell cells = problem.grid ? problem.grid->size() : 0;
  for (const auto& set : problem.cell_sets)
    if (!set.empty()) cells = std::max(cells, set.back() + 1);
  std::vector<char> used(static_cast<std::size_t>(cells), 0);
  const auto is_used = [&](Cell c) { return used[static_cast<std::size_t>(c)] != 0; };

  std::vector<std::size_t> order(problem.tasks.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return problem.tasks[a].id < problem.tasks[b].id;
  });

  // Once: the kept pairs of tasks still free and still valid come first; the others are dropped.
  std::vector<char> placed(problem.tasks.size(), 0);
  std::vector<std::pair<Cell, Cell>> pair_of(problem.tasks.size());
  if (rule == ConversionRule::Once && kept != nullptr) {
    KeptPairs still;
    for (const std::size_t n : order) {
      const FreeTaskView& task = problem.tasks[n];
      const auto it = kept->find(task.id);
      if (it == kept->end()) continue;
      const auto [s, d] = it->second;
      if (is_used(s) || is_used(d) ||
          !contains(problem.cell_sets[static_cast<std::size_t>(task.start_set)], s) ||
          !contains(problem.cell_sets[static_cast<std::size_t>(task.destination_set)], d))
        continue;
      used[static_cast<std::size_t>(s)] = used[static_cast<std::size_t>(d)] = 1;
      placed[n] = 1;
      pair_of[n] = it->second;
      still.emplace(task.id, it->second);
    }
    kept->swap(still);
  }

  const DistanceTable& dist = *problem.dist;
  const bool exclusive_search = rule != ConversionRule::Shared;
  std::vector<Cell> starts, destinations;
  for (const std::size_t n : order) {
    if (placed[n]) continue;
    const FreeTaskView& task = problem.tasks[n];
    starts.clear();
    destinations.clear();
    for (const Cell s : problem.cell_sets[static_cast<std::size_t>(task.start_set)])
      if (!exclusive_search || !is_used(s)) starts.push_back(s);
    for (const Cell d : problem.cell_sets[static_cast<std::size_t>(task.destination_set)])
      if (!exclusive_search || !is_used(d)) destinations.push_back(d);
    // The smaller set outside, so the inner loop reads one distance row per cell of it
    // (d(s, d) = d(d, s) on the undirected grid; an inbound task has one start and thousands of
    // empty storage cells, which read destination-outside was one cache miss per pair); ties
    // are broken explicitly to the lowest start, then the lowest destination, so the order of
    // the loops does not matter. Unreachable pairs never win.
    int best = DistanceTable::kUnreachable;
    Cell best_s = kNoCell, best_d = kNoCell;
    const auto consider = [&](Cell s, Cell d, int cost) {
      if (cost < best ||
          (cost == best && best_s != kNoCell && (s < best_s || (s == best_s && d < best_d)))) {
        best = cost;
        best_s = s;
        best_d = d;
      }
    };
    if (starts.size() < destinations.size()) {
      for (const Cell s : starts)
        for (const Cell d : destinations)
          if (s != d) consider(s, d, dist(d, s));
    } else {
      for (const Cell d : destinations)
        for (const Cell s : starts)
          if (s != d) consider(s, d, dist(s, d));
    }
    if (best_s == kNoCell) continue;                   // no valid pair: the task waits
    if (is_used(best_s) || is_used(best_d)) continue;  // Shared: an earlier task holds a cell
    used[static_cast<std::size_t>(best_s)] = 1;
    used[static_cast<std::size_t>(best_d)] = 1;
    placed[n] = 1;
    pair_of[n] = {best_s, best_d};
    if (rule == ConversionRule::Once && kept != nullptr) kept->emplace(task.id, pair_of[n]);
  }
  for (const std::size_t n : order)  // in id order, whatever the order of conversion
    if (placed[n])
      out.tasks.push_back({problem.tasks[n].id, pair_of[n].first, pair_of[n].second,
                           problem.tasks[n].release_tick});
  return out;
}

Allocation to_allocation(const OneToOneProblem& problem, const Sequences& sequences) {
  Allocation out;
  out.sequences.resize(sequences.size());
  for (std::size_t r = 0; r < sequences.size(); ++r)
    for (const int k : sequences[r]) {
      const OneToOneTask& t = problem.tasks[static_cast<std::size_t>(k)];
      out.sequences[r].push_back({t.id, t.start, t.destination});
    }
  return out;
}

}  // namespace m2m
