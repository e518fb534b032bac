#include "mapf/space_time_astar.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace m2m {

SpaceTimeAStar::SpaceTimeAStar(const Grid& grid, const DistanceTable& dist)
    : grid_(grid), dist_(dist) {}

void SpaceTimeAStar::compute_latest(Cell goal, const ReservationTable& hard) {
  constexpr int kInf = std::numeric_limits<int>::max();
  const auto n = static_cast<std::size_t>(grid_.size());
  latest_.assign(n, -1);
  blocked_from_.assign(n, kInf);
  for (const auto& [c, t0] : hard.resting())
    blocked_from_[static_cast<std::size_t>(c)] =
        std::min(blocked_from_[static_cast<std::size_t>(c)], t0);
  // Label setting in decreasing order of latest(): latest(c) = min(blocked_from(c) - 1,
  // max over neighbours n of latest(n) - 1), latest(goal) = infinity. The update only decreases
  // labels along a path, so the first label a cell receives from the max-heap is final.
  // Phase 1, a plain BFS: the cells connected to the goal around every block stay unbounded.
  std::array<Cell, 4> nb;
  latest_heap_.clear();
  std::vector<Cell>& queue = bfs_queue_;
  queue.assign(1, goal);
  latest_[static_cast<std::size_t>(goal)] = kInf;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int k = grid_.neighbors(queue[head], nb);
    for (int i = 0; i < k; ++i) {
      const Cell x = nb[static_cast<std::size_t>(i)];
      const auto xi = static_cast<std::size_t>(x);
      if (latest_[xi] != -1) continue;
      if (blocked_from_[xi] == kInf) {
        latest_[xi] = kInf;
        queue.push_back(x);
      } else if (blocked_from_[xi] - 1 > latest_[xi]) {
        latest_[xi] = blocked_from_[xi] - 1;  // a block on the border; final only via phase 2
      }
    }
  }
  // Phase 2, the label setting from the blocks on the border inwards.
  for (Cell c = 0; c < grid_.size(); ++c) {
    const auto ci = static_cast<std::size_t>(c);
    if (latest_[ci] >= 0 && latest_[ci] != kInf) latest_heap_.emplace_back(latest_[ci], c);
  }
  std::make_heap(latest_heap_.begin(), latest_heap_.end());
  while (!latest_heap_.empty()) {
    std::pop_heap(latest_heap_.begin(), latest_heap_.end());
    const auto [l, c] = latest_heap_.back();
    latest_heap_.pop_back();
    if (l != latest_[static_cast<std::size_t>(c)]) continue;
    const int k = grid_.neighbors(c, nb);
    for (int i = 0; i < k; ++i) {
      const auto x = static_cast<std::size_t>(nb[static_cast<std::size_t>(i)]);
      const int cand = std::min(blocked_from_[x] == kInf ? kInf : blocked_from_[x] - 1, l - 1);
      if (cand <= latest_[x]) continue;
      latest_[x] = cand;
      latest_heap_.emplace_back(cand, nb[static_cast<std::size_t>(i)]);
      std::push_heap(latest_heap_.begin(), latest_heap_.end());
    }
  }
}

Path SpaceTimeAStar::search(Cell start, Cell goal, const ReservationTable& hard,
                            const ReservationTable& soft, int window, const Stopwatch* clock,
                            double time_limit_s) {
  nodes_.clear();
  heap_.clear();
  closed_.clear();
  last_conflicts_ = 0;

  const int h0 = dist_(start, goal);
  if (h0 == DistanceTable::kUnreachable) return {};
  // Constraints hold at times t <= window. In a full search the world stops changing once every
  // robot of both tables has settled; in a windowed one, when the constraints vanish after w.
  int settle = std::max(hard.settle_time(), soft.settle_time());
  if (window != kNoWindow) settle = hard.empty() && soft.empty() ? 0 : window;
  const int merged = settle + 1;  // times > settle are merged into this one
  const std::uint64_t stride = static_cast<std::uint64_t>(merged) + 1;
  index_.reset(stride * static_cast<std::uint64_t>(grid_.size()));
  // The robot may finish at t only if no hard robot is at the goal at any time in [t, window].
  const int last_hard_at_goal = hard.last_occupied(goal, window);
  if (last_hard_at_goal == ReservationTable::kForever) return {};  // one rests there forever
  const int earliest_finish = last_hard_at_goal + 1;               // <= merged
  const bool prune = window == kNoWindow && !hard.resting().empty();
  if (prune) {
    compute_latest(goal, hard);
    if (latest_[static_cast<std::size_t>(start)] < 0) return {};
  }
  // A safety net only: merged states make the search finite on their own.
  const int max_t = merged + grid_.size() + 1;

  auto key = [&](Cell c, int t) {
    return static_cast<std::uint64_t>(c) * stride + static_cast<std::uint64_t>(std::min(t, merged));
  };
  nodes_.push_back({start, 0, h0, 0, -1});
  closed_.push_back(0);
  *index_.slot(key(start, 0)) = 0;
  heap_.push(h0, 0, 0, 0);
  std::array<Cell, 4> nb;
  std::int64_t local_expansions = 0;
  while (!heap_.empty()) {
    const int id = heap_.pop();
    const Node node = nodes_[static_cast<std::size_t>(id)];
    int* best = index_.slot(key(node.cell, node.t));
    if (*best != id || closed_[static_cast<std::size_t>(id)]) continue;  // stale heap entry
    closed_[static_cast<std::size_t>(id)] = 1;
    if (node.cell == goal && node.t >= earliest_finish) {
      Path path(static_cast<std::size_t>(node.t) + 1);
      for (int n = id; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent)
        path[static_cast<std::size_t>(nodes_[static_cast<std::size_t>(n)].t)] =
            nodes_[static_cast<std::size_t>(n)].cell;
      last_conflicts_ = node.conflicts;
      expansions_ += local_expansions;
      return path;
    }
    ++local_expansions;
    if ((local_expansions & 1023) == 0 && clock && clock->seconds() >= time_limit_s) break;
    const int nt = node.t + 1;
    if (nt > max_t) continue;
    const bool constrained = nt <= window;
    const int k = grid_.neighbors(node.cell, nb);
    for (int i = 0; i <= k; ++i) {
      const Cell c = i < k ? nb[static_cast<std::size_t>(i)] : node.cell;  // i == k: wait
      if (prune && nt > latest_[static_cast<std::size_t>(c)]) continue;
      int conflicts = node.conflicts;
      if (constrained) {
        if (hard.vertex_count(c, nt) > 0) continue;
        if (c != node.cell && hard.edge_count(node.cell, c, node.t) > 0) continue;
        if (!soft.empty()) {
          conflicts += soft.vertex_count(c, nt);
          if (c != node.cell) conflicts += soft.edge_count(node.cell, c, node.t);
        }
      }
      int* s = index_.slot(key(c, nt));
      if (*s >= 0) {
        const Node& old = nodes_[static_cast<std::size_t>(*s)];
        if (closed_[static_cast<std::size_t>(*s)] || old.t < nt ||
            (old.t == nt && old.conflicts <= conflicts))
          continue;
      }
      const int h = dist_(c, goal);
      const int nid = static_cast<int>(nodes_.size());
      *s = nid;  // before push_back: `s` points into values_, not nodes_
      nodes_.push_back({c, nt, nt + h, conflicts, id});
      closed_.push_back(0);
      heap_.push(nt + h, conflicts, nt, nid);
    }
  }
  expansions_ += local_expansions;
  return {};
}

}  // namespace m2m
