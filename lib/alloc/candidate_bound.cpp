#include "alloc/candidate_bound.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <utility>

#include "grid/multi_source_bfs.hpp"

namespace m2m {

namespace {

constexpr int kUnreached = MultiSourceBfs::kUnreached;

// The `need` cells of `cells` (increasing) with least (key[i], cells[i]), in increasing order.
std::vector<Cell> least(const std::vector<Cell>& cells, const std::vector<int>& key,
                        std::size_t need) {
  std::vector<std::pair<int, Cell>> ranked;
  ranked.reserve(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) ranked.emplace_back(key[i], cells[i]);
  std::nth_element(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(need),
                   ranked.end());
  std::vector<Cell> out;
  out.reserve(need);
  for (std::size_t i = 0; i < need; ++i) out.push_back(ranked[i].second);
  std::sort(out.begin(), out.end());
  return out;
}

// Per cell of `cells`, min over o in `others` of d(cell, o): one distance row per cell of `others`
// read at `cells` (station and storage rows are pinned; others go through the lookup).
std::vector<int> min_distances_by_rows(const DistanceTable& dist, const std::vector<Cell>& cells,
                                       const std::vector<Cell>& others) {
  std::vector<std::int32_t> dense;
  dense.reserve(cells.size());
  for (const Cell c : cells) dense.push_back(dist.dense_index(c));
  std::vector<int> key(cells.size(), kUnreached);
  for (const Cell o : others) {
    const std::uint16_t* row = dist.pinned_row(o);
    for (std::size_t i = 0; i < cells.size(); ++i)
      key[i] = std::min(key[i], row ? int{row[static_cast<std::size_t>(dense[i])]}
                                    : dist(cells[i], o));
  }
  return key;
}

// The `need` cells q of `targets` (increasing) with least (d(sources, q), q), in increasing order:
// a search from `sources` that stops at the distance where `need` of them have been reached.
std::vector<Cell> nearest_by_search(MultiSourceBfs& bfs, const std::vector<Cell>& sources,
                                    const std::vector<Cell>& targets,
                                    const std::vector<char>& is_target, std::size_t need) {
  std::vector<std::pair<int, Cell>> found;
  bfs.run(sources, [&](Cell c, int d) {
    if (!is_target[static_cast<std::size_t>(c)]) return false;
    found.emplace_back(d, c);
    return found.size() >= need;
  });
  std::vector<Cell> out;
  if (found.size() >= need) {
    std::sort(found.begin(), found.end());
    for (std::size_t i = 0; i < need; ++i) out.push_back(found[i].second);
  } else {
    // Fewer reachable than needed: the unreachable ones follow, by cell.
    for (const auto& f : found) out.push_back(f.second);
    std::vector<Cell> reached = out;
    std::sort(reached.begin(), reached.end());
    for (const Cell q : targets) {
      if (out.size() == need) break;
      if (!std::binary_search(reached.begin(), reached.end(), q)) out.push_back(q);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

AllocationProblem bound_candidates(const AllocationProblem& problem, int k) {
  AllocationProblem out = problem;
  out.cell_sets.clear();  // rebuilt below: the sets the tasks refer to, bounded or kept
  std::map<std::pair<int, int>, std::size_t> group_size;  // (S, D) -> free tasks with these sets
  for (const FreeTaskView& t : problem.tasks) ++group_size[{t.start_set, t.destination_set}];

  const Grid& grid = *problem.grid;
  std::optional<MultiSourceBfs> bfs;  // its grid-sized arrays only when a ranking searches
  const auto search = [&]() -> MultiSourceBfs& { return bfs ? *bfs : bfs.emplace(grid); };
  std::map<int, std::vector<int>> to_set;       // set -> d(set, c) for every cell c
  std::map<int, std::vector<char>> membership;  // set -> is c in it
  std::map<int, int> kept;                      // an unbounded set's index in out.cell_sets
  const DistanceTable& dist = *problem.dist;
  const auto grid_size = static_cast<std::size_t>(grid.size());
  std::map<std::pair<int, int>, std::pair<int, int>> bounded;  // (S, D) -> (S', D')
  const auto keep = [&](int set) {
    const auto [it, added] = kept.emplace(set, static_cast<int>(out.cell_sets.size()));
    if (added) out.cell_sets.push_back(problem.cell_sets[static_cast<std::size_t>(set)]);
    return it->second;
  };
  const auto add = [&](std::vector<Cell> cells) {
    out.cell_sets.push_back(std::move(cells));
    return static_cast<int>(out.cell_sets.size()) - 1;
  };

  for (const auto& [sets, g] : group_size) {
    const auto& [s, d] = sets;
    const std::vector<Cell>& starts = problem.cell_sets[static_cast<std::size_t>(s)];
    const std::vector<Cell>& dests = problem.cell_sets[static_cast<std::size_t>(d)];
    const std::size_t need = g + static_cast<std::size_t>(k) - 1;
    if (starts.empty() || dests.empty()) {  // not allocatable: nothing to rank against
      bounded[sets] = {keep(s), keep(d)};
      continue;
    }
    std::vector<Cell> kept_starts;
    int s_out;
    // Each ranking reads distance rows (|sets| rows at the other set's cells) or searches the
    // grid, whichever costs less: rows for outbound tasks (tens of free stations, a few hundred
    // slots), the search for the storage cells of inbound ones (one start, thousands of cells,
    // a search that stops after about need * |grid| / |D| cells).
    if (starts.size() > need) {
      std::vector<int> key;
      if (dests.size() * starts.size() < grid_size) {
        key = min_distances_by_rows(dist, starts, dests);
      } else {
        auto it = to_set.find(d);
        if (it == to_set.end()) it = to_set.emplace(d, search().all_distances(dests)).first;
        for (const Cell p : starts) key.push_back(it->second[static_cast<std::size_t>(p)]);
      }
      kept_starts = least(starts, key, need);
      s_out = add(kept_starts);
    } else {
      kept_starts = starts;
      s_out = keep(s);
    }
    int d_out;
    if (dests.size() <= need) {
      d_out = keep(d);
    } else if (dests.size() * kept_starts.size() * dests.size() < need * grid_size) {
      d_out = add(least(dests, min_distances_by_rows(dist, dests, kept_starts), need));
    } else {
      auto it = membership.find(d);
      if (it == membership.end()) {
        std::vector<char> in(grid_size, 0);
        for (const Cell q : dests) in[static_cast<std::size_t>(q)] = 1;
        it = membership.emplace(d, std::move(in)).first;
      }
      d_out = add(nearest_by_search(search(), kept_starts, dests, it->second, need));
    }
    bounded[sets] = {s_out, d_out};
  }
  for (FreeTaskView& t : out.tasks) {
    const auto& [s_out, d_out] = bounded.at({t.start_set, t.destination_set});
    t.start_set = s_out;
    t.destination_set = d_out;
  }
  return out;
}

}  // namespace m2m
