#include "mapf/reservation_table.hpp"

#include <algorithm>

namespace m2m {

ReservationTable::ReservationTable(int num_cells) : cells_(static_cast<std::size_t>(num_cells)) {}

void ReservationTable::clear() {
  for (const Cell c : touched_) cells_[static_cast<std::size_t>(c)].clear();
  touched_.clear();
  std::fill(paths_.begin(), paths_.end(), nullptr);
  resting_.clear();
  settle_time_ = 0;
}

void ReservationTable::add(int agent, const Path* path) {
  if (static_cast<std::size_t>(agent) >= paths_.size())
    paths_.resize(static_cast<std::size_t>(agent) + 1, nullptr);
  paths_[static_cast<std::size_t>(agent)] = path;
  const int n = static_cast<int>(path->size());
  int t0 = 0;
  for (int t = 1; t <= n; ++t) {
    if (t < n && (*path)[static_cast<std::size_t>(t)] == (*path)[static_cast<std::size_t>(t0)])
      continue;
    const Cell c = (*path)[static_cast<std::size_t>(t0)];
    auto& list = cells_[static_cast<std::size_t>(c)];
    if (list.empty()) touched_.push_back(c);
    list.push_back({t0, t == n ? kForever : t - 1, agent});
    if (t == n) {
      settle_time_ = std::max(settle_time_, t0);
      resting_.emplace_back(c, t0);
    }
    t0 = t;
  }
}

Cell ReservationTable::position(int agent, int t) const {
  const Path& p = *paths_[static_cast<std::size_t>(agent)];
  return p[static_cast<std::size_t>(std::min<int>(t, static_cast<int>(p.size()) - 1))];
}

int ReservationTable::vertex_count(Cell c, int t) const {
  int n = 0;
  for (const Entry& e : cells_[static_cast<std::size_t>(c)]) n += (e.t0 <= t && t <= e.t1);
  return n;
}

int ReservationTable::edge_count(Cell from, Cell to, int t) const {
  int n = 0;
  for (const Entry& e : cells_[static_cast<std::size_t>(to)])
    if (e.t0 <= t && t <= e.t1 && e.t1 != kForever && position(e.agent, t + 1) == from) ++n;
  return n;
}

int ReservationTable::occupied_count(Cell c, int t0, int t1) const {
  int n = 0;
  for (const Entry& e : cells_[static_cast<std::size_t>(c)]) n += (e.t0 <= t1 && t0 <= e.t1);
  return n;
}

void ReservationTable::safe_intervals(Cell c, int limit, std::vector<TimeInterval>& out) const {
  const auto& list = cells_[static_cast<std::size_t>(c)];
  const std::size_t first = out.size();
  // The occupied intervals, clipped to the limit, sorted; then their complement. Robots of the
  // table need not be collision-free among themselves, so occupied intervals may overlap.
  for (const Entry& e : list)
    if (e.t0 <= limit) out.push_back({e.t0, std::min(e.t1, limit)});
  std::sort(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(),
            [](const TimeInterval& a, const TimeInterval& b) { return a.lo < b.lo; });
  const std::size_t end = out.size();
  int free_from = 0;  // every time before it is covered or already emitted
  for (std::size_t k = first; k < end; ++k) {
    const TimeInterval occ = out[k];
    if (occ.lo > free_from) out.push_back({free_from, occ.lo - 1});
    if (occ.hi == kForever) {
      free_from = kForever;
      break;
    }
    free_from = std::max(free_from, occ.hi + 1);
  }
  if (free_from != kForever) out.push_back({free_from, kForever});
  out.erase(out.begin() + static_cast<std::ptrdiff_t>(first),
            out.begin() + static_cast<std::ptrdiff_t>(end));
}

int ReservationTable::last_occupied(Cell c, int limit) const {
  int last = -1;
  for (const Entry& e : cells_[static_cast<std::size_t>(c)])
    if (e.t0 <= limit) last = std::max(last, std::min(e.t1, limit));
  return last;
}

}  // namespace m2m
