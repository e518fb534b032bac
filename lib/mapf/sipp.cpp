#include "mapf/sipp.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace m2m {

Sipp::Sipp(const Grid& grid, const DistanceTable& dist)
    : grid_(grid),
      dist_(dist),
      cell_stamp_(static_cast<std::size_t>(grid.size()), 0),
      cell_first_(static_cast<std::size_t>(grid.size()), 0),
      cell_count_(static_cast<std::size_t>(grid.size()), 0) {}

std::pair<int, int> Sipp::intervals_of(Cell c, const ReservationTable& hard, int window) {
  const auto ci = static_cast<std::size_t>(c);
  if (cell_stamp_[ci] != stamp_) {
    cell_stamp_[ci] = stamp_;
    cell_first_[ci] = static_cast<int>(intervals_.size());
    hard.safe_intervals(c, window, intervals_);
    cell_count_[ci] = static_cast<int>(intervals_.size()) - cell_first_[ci];
    best_.resize(2 * intervals_.size(), -1);
  }
  return {cell_first_[ci], cell_count_[ci]};
}

namespace {
constexpr int kNever = std::numeric_limits<int>::max();
std::size_t slot_of(int interval, int visit) {
  return 2 * static_cast<std::size_t>(interval) + (visit == kNever ? 1 : 0);
}
// The heap's tie-break after f: the soft conflicts, then the first goal visit (clamped to share
// the heap's 21-bit field; beyond the clamp the ties are arbitrary, the cost is still optimal).
// Conflicts first, as the public PBS's focal order: with the visit first, PBS found no solution
// within 1,500 nodes on 3 of 10 restricted-61x100 / 150 instances, with conflicts first on 2
// (docs/PLANNERS.md); lifelong throughput is the same (CI sweep).
int rank(int visit, int conflicts) {
  return (std::min(conflicts, 2047) << 10) | std::min(visit, 1023);
}
}  // namespace

Path Sipp::search(Cell start, Cell goal, const ReservationTable& hard, const ReservationTable& soft,
                  int window, const Stopwatch* clock, double time_limit_s) {
  nodes_.clear();
  heap_.clear();
  closed_.clear();
  intervals_.clear();
  best_.clear();
  last_conflicts_ = 0;
  if (++stamp_ == 0) {  // wrapped: clear once
    std::fill(cell_stamp_.begin(), cell_stamp_.end(), 0);
    stamp_ = 1;
  }
  constexpr int kForever = ReservationTable::kForever;
  const int h0 = dist_(start, goal);
  if (h0 == DistanceTable::kUnreachable) return {};
  // Goal holding: the goal must have a last safe interval that lasts forever.
  const auto [goal_first, goal_count] = intervals_of(goal, hard, window);
  if (goal_count == 0 ||
      intervals_[static_cast<std::size_t>(goal_first + goal_count - 1)].hi != kForever)
    return {};
  const auto [start_first, start_count] = intervals_of(start, hard, window);
  if (start_count == 0 || intervals_[static_cast<std::size_t>(start_first)].lo != 0) return {};

  const int start_visit = start == goal ? 0 : kNever;
  nodes_.push_back({start, start_first, 0, 0, start_visit, -1});
  closed_.push_back(0);
  best_[slot_of(start_first, start_visit)] = 0;
  heap_.push(h0, rank(start_visit, 0), 0, 0);
  std::array<Cell, 4> nb;
  std::int64_t local_expansions = 0;
  while (!heap_.empty()) {
    const int id = heap_.pop();
    const Node node = nodes_[static_cast<std::size_t>(id)];
    if (closed_[static_cast<std::size_t>(id)] || best_[slot_of(node.interval, node.visit)] != id)
      continue;  // stale heap entry
    closed_[static_cast<std::size_t>(id)] = 1;
    const TimeInterval here = intervals_[static_cast<std::size_t>(node.interval)];
    if (node.cell == goal && here.hi == kForever) {
      Path path(static_cast<std::size_t>(node.t) + 1);
      for (int n = id; n >= 0;) {
        const Node& x = nodes_[static_cast<std::size_t>(n)];
        path[static_cast<std::size_t>(x.t)] = x.cell;
        if (x.parent < 0) break;
        const Node& p = nodes_[static_cast<std::size_t>(x.parent)];
        for (int t = p.t; t < x.t; ++t) path[static_cast<std::size_t>(t)] = p.cell;  // waits
        n = x.parent;
      }
      last_conflicts_ = node.conflicts;
      expansions_ += local_expansions;
      return path;
    }
    ++local_expansions;
    if ((local_expansions & 1023) == 0 && clock && clock->seconds() >= time_limit_s) break;
    // The latest arrival at a neighbour: one tick after the last safe time here.
    const std::int64_t latest_arrival = static_cast<std::int64_t>(here.hi) + 1;
    const int k = grid_.neighbors(node.cell, nb);
    for (int i = 0; i < k; ++i) {
      const Cell v = nb[static_cast<std::size_t>(i)];
      const int h = dist_(v, goal);
      if (h == DistanceTable::kUnreachable) continue;
      const auto [first, count] = intervals_of(v, hard, window);
      for (int j = first; j < first + count; ++j) {
        const TimeInterval next = intervals_[static_cast<std::size_t>(j)];
        if (next.lo > latest_arrival) break;
        if (next.hi <= node.t) continue;  // over before the robot can get there
        const int depart = std::max(node.t, next.lo - 1);
        const int arrive = depart + 1;
        // Leaving at the last safe tick: a hard robot may be coming the other way.
        if (depart == here.hi && arrive <= window && hard.edge_count(node.cell, v, depart) > 0)
          continue;
        const int visit = v == goal ? std::min(node.visit, arrive) : node.visit;
        // Dominance: an arrival no later, at a first goal visit no later (then fewer conflicts).
        // An unvisited state never dominates a visited one: two slots per interval.
        const int visited_old = best_[slot_of(j, 0)];
        if (visited_old >= 0) {
          const Node& o = nodes_[static_cast<std::size_t>(visited_old)];
          if (closed_[static_cast<std::size_t>(visited_old)] || o.t < arrive ||
              (o.t == arrive && o.visit < visit))
            continue;
        }
        const int old = best_[slot_of(j, visit)];
        if (old >= 0 && (closed_[static_cast<std::size_t>(old)] ||
                         nodes_[static_cast<std::size_t>(old)].t < arrive ||
                         (nodes_[static_cast<std::size_t>(old)].t == arrive &&
                          nodes_[static_cast<std::size_t>(old)].visit < visit)))
          continue;  // dominated, whatever its conflicts
        int conflicts = node.conflicts;
        if (!soft.empty()) {
          const int wait_end = std::min(depart, window);
          if (node.t + 1 <= wait_end)
            conflicts += soft.occupied_count(node.cell, node.t + 1, wait_end);
          if (arrive <= window)
            conflicts += soft.vertex_count(v, arrive) + soft.edge_count(node.cell, v, depart);
        }
        if (old >= 0 && nodes_[static_cast<std::size_t>(old)].t == arrive &&
            nodes_[static_cast<std::size_t>(old)].visit == visit &&
            nodes_[static_cast<std::size_t>(old)].conflicts <= conflicts)
          continue;
        const int nid = static_cast<int>(nodes_.size());
        best_[slot_of(j, visit)] = nid;
        nodes_.push_back({v, j, arrive, conflicts, visit, id});
        closed_.push_back(0);
        heap_.push(arrive + h, rank(visit, conflicts), arrive, nid);
      }
    }
  }
  expansions_ += local_expansions;
  return {};
}

}  // namespace m2m
