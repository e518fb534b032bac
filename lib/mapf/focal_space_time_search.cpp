#include "mapf/focal_space_time_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace m2m {

namespace {

constexpr int kNever = std::numeric_limits<int>::max();

// Smaller pops first: fewer conflicts, then smaller f, then larger t (deeper), then older (newer
// with FocalOrder::kOriginal).
bool focal_after(bool newest, int ca, int fa, int ta, int na, int cb, int fb, int tb, int nb) {
  if (newest) return std::tie(ca, fa, tb, nb) > std::tie(cb, fb, ta, na);
  return std::tie(ca, fa, tb, na) > std::tie(cb, fb, ta, nb);
}

}  // namespace

FocalSpaceTimeSearch::FocalSpaceTimeSearch(const Grid& grid, const DistanceTable& dist,
                                           FocalOrder order)
    : grid_(grid),
      dist_(dist),
      order_(order),
      banned_from_(static_cast<std::size_t>(grid.size()), kNever),
      vertex_times_(static_cast<std::size_t>(grid.size())),
      edges_from_(static_cast<std::size_t>(grid.size())) {}

void FocalSpaceTimeSearch::push_focal(int id) {
  const Node& x = nodes_[static_cast<std::size_t>(id)];
  focal_.push_back({x.conflicts, x.f, x.t, id});
  const bool newest = order_ == FocalOrder::kOriginal;
  std::push_heap(focal_.begin(), focal_.end(), [newest](const FocalItem& a, const FocalItem& b) {
    return focal_after(newest, a.conflicts, a.f, a.t, a.node, b.conflicts, b.f, b.t, b.node);
  });
}

void FocalSpaceTimeSearch::open_node(int id) {
  const int f = nodes_[static_cast<std::size_t>(id)].f;
  if (static_cast<std::size_t>(f) >= buckets_.size()) {
    buckets_.resize(static_cast<std::size_t>(f) + 1);
    open_count_.resize(static_cast<std::size_t>(f) + 1, 0);
  }
  buckets_[static_cast<std::size_t>(f)].push_back(id);
  ++open_count_[static_cast<std::size_t>(f)];
  if (f <= bound_) push_focal(id);
}

int FocalSpaceTimeSearch::successors(Cell cell, std::array<Cell, 4>& nb,
                                     std::array<Cell, 5>& out) const {
  const int k = grid_.neighbors(cell, nb);  // north, west, east, south
  if (order_ == FocalOrder::kTight) {
    std::copy(nb.begin(), nb.begin() + k, out.begin());
    out[static_cast<std::size_t>(k)] = cell;
    return k + 1;
  }
  int n = 0;
  out[static_cast<std::size_t>(n++)] = cell;
  for (const Cell c : {cell - grid_.width, cell + 1, cell + grid_.width, cell - 1})
    if (std::find(nb.begin(), nb.begin() + k, c) != nb.begin() + k)
      out[static_cast<std::size_t>(n++)] = c;
  return n;
}

FocalPath FocalSpaceTimeSearch::find_path(Cell start, Cell goal,
                                          const AgentConstraints& constraints,
                                          const ReservationTable& soft, double w,
                                          const Stopwatch* clock, double time_limit_s,
                                          int min_bound, int conflict_horizon) {
  nodes_.clear();
  focal_.clear();
  for (auto& b : buckets_) b.clear();
  std::fill(open_count_.begin(), open_count_.end(), 0);
  if (dist_(start, goal) == DistanceTable::kUnreachable) return {};

  // The constraints, and the time T after which nothing changes.
  int last = std::max(soft.settle_time(), constraints.finish_after + 1);
  int earliest_finish = constraints.finish_after + 1;
  const auto cells = static_cast<std::uint64_t>(grid_.size());
  for (const Cell c : constrained_cells_) {
    vertex_times_[static_cast<std::size_t>(c)].clear();
    edges_from_[static_cast<std::size_t>(c)].clear();
  }
  constrained_cells_.clear();
  bool start_banned = false;  // a vertex or range constraint on the start at t = 0
  const auto add_times = [&](Cell c, int lo, int hi) {
    if (lo > hi) return;
    vertex_times_[static_cast<std::size_t>(c)].emplace_back(lo, hi);
    constrained_cells_.push_back(c);
    last = std::max(last, hi);
    if (c == goal) earliest_finish = std::max(earliest_finish, hi + 1);
    start_banned |= c == start && lo <= 0;
  };
  for (const auto& [c, t] : constraints.vertex) add_times(c, t, t);
  for (const auto& [c, lo, hi] : constraints.range) add_times(c, std::max(lo, 0), hi);
  for (const auto& [from, to, t] : constraints.edge) {
    edges_from_[static_cast<std::size_t>(from)].emplace_back(to, t);
    constrained_cells_.push_back(from);
    last = std::max(last, t + 1);
  }
  std::vector<Cell> banned_cells;
  bool goal_banned = false;
  for (const auto& [c, t] : constraints.from_time) {
    auto& b = banned_from_[static_cast<std::size_t>(c)];
    if (b == kNever) banned_cells.push_back(c);
    b = std::min(b, t);
    last = std::max(last, t);
    goal_banned |= c == goal;
  }
  struct Unban {  // banned_from_ is a member: restore it on every exit
    std::vector<int>& banned;
    std::vector<Cell>& cells;
    ~Unban() {
      for (const Cell c : cells) banned[static_cast<std::size_t>(c)] = kNever;
    }
  } unban{banned_from_, banned_cells};
  const ReservationTable* fixed =
      constraints.fixed && !constraints.fixed->empty() ? constraints.fixed : nullptr;
  if (fixed) {
    last = std::max(last, fixed->settle_time());
    const int busy = fixed->last_occupied(goal, ReservationTable::kForever - 1);
    goal_banned |= busy == ReservationTable::kForever - 1;  // a fixed robot rests there
    earliest_finish = std::max(earliest_finish, busy + 1);
  }
  const int finish_by = constraints.finish_by;
  const Cell visit = constraints.visit_cell;
  const int visit_after = constraints.visit_after;
  if (visit >= 0) {
    last = std::max(last, visit_after);
    // The visit is impossible when the cell is banned from a time <= visit_after on.
    if (dist_(start, visit) == DistanceTable::kUnreachable ||
        banned_from_[static_cast<std::size_t>(visit)] <= std::max(visit_after, 0))
      return {};
  }
  if (goal_banned || start_banned || banned_from_[static_cast<std::size_t>(start)] <= 0 ||
      earliest_finish > finish_by || dist_(start, goal) > finish_by)
    return {};
  const int merged = last + 1;
  // Keys: (cell, time layer, finish) and, with a visit requirement only, the visited bit.
  const int shift = visit >= 0 ? 2 : 1;
  index_.reset((static_cast<std::uint64_t>(merged + 1) * cells) << shift);
  const auto key = [&](Cell c, int t, bool finish, bool visited) {
    const std::uint64_t k =
        ((static_cast<std::uint64_t>(c) * static_cast<std::uint64_t>(merged + 1) +
          static_cast<std::uint64_t>(std::min(t, merged)))
         << 1) |
        static_cast<std::uint64_t>(finish);
    return shift == 1 ? k : k << 1 | static_cast<std::uint64_t>(visited);
  };
  const bool newest = order_ == FocalOrder::kOriginal;
  const auto h = [&](Cell c, int t, bool visited) {
    const int plain = newest ? dist_(c, goal) : std::max(dist_(c, goal), earliest_finish - t);
    if (visited) return plain;
    // Still to visit: there at a time >= visit_after, then on to the goal.
    return std::max(plain, std::max(visit_after - t, dist_(c, visit)) + dist_(visit, goal));
  };
  const auto meets_visit = [&](Cell c, int t) { return c == visit && t >= visit_after; };
  const auto allowed = [&](Cell from, Cell to, int t) {  // the step t -> t+1
    if (t + 1 >= banned_from_[static_cast<std::size_t>(to)]) return false;
    for (const auto& [lo, hi] : vertex_times_[static_cast<std::size_t>(to)])
      if (lo <= t + 1 && t + 1 <= hi) return false;
    for (const auto& [et, etime] : edges_from_[static_cast<std::size_t>(from)])
      if (et == to && etime == t && from != to) return false;
    return !fixed || (fixed->vertex_count(to, t + 1) == 0 &&
                      (from == to || fixed->edge_count(from, to, t) == 0));
  };
  // Conflicts of finishing at `goal` at t: another robot there later.
  const auto finish_conflicts = [&](int t) {
    return soft.empty() || t > conflict_horizon
               ? 0
               : (soft.last_occupied(goal, ReservationTable::kForever - 1) > t ? 1 : 0);
  };

  const bool start_visited = visit < 0 || meets_visit(start, 0);
  int f_min = h(start, 0, start_visited);
  bound_ = std::max(min_bound, static_cast<int>(std::floor(w * f_min + 1e-9)));
  int open_total = 0;
  const auto add = [&](Cell c, int t, int f, int conflicts, int parent, bool finish, bool visited) {
    const std::uint64_t k = key(c, t, finish, visited);
    int& index = *index_.slot(k);
    if (index >= 0) {
      Node& old = nodes_[static_cast<std::size_t>(index)];
      if (old.t < t || (old.t == t && (old.closed || old.conflicts <= conflicts))) return;
      if (old.t == t) {  // same state, fewer conflicts: update in place
        old.conflicts = conflicts;
        old.parent = parent;
        if (old.f <= bound_) push_focal(index);
        return;
      }
      // An earlier arrival at a merged state replaces the later one (reopened if expanded).
      if (!old.closed) {
        --open_count_[static_cast<std::size_t>(old.f)];
        --open_total;
      }
      old.closed = true;
    }
    index = static_cast<int>(nodes_.size());
    nodes_.push_back({c, t, f, conflicts, parent, finish, visited, false});
    ++open_total;
    open_node(static_cast<int>(nodes_.size()) - 1);
  };
  if (start == goal && earliest_finish <= 0 && start_visited)
    add(start, 0, 0, finish_conflicts(0), -1, true, true);
  else
    add(start, 0, f_min, 0, -1, false, start_visited);

  std::array<Cell, 4> nb;
  std::array<Cell, 5> next;
  std::int64_t local = 0;
  while (open_total > 0) {
    // Raise f_min to the cheapest open f, and FOCAL's bound with it.
    while (open_count_[static_cast<std::size_t>(f_min)] == 0) ++f_min;
    const int new_bound = std::max(min_bound, static_cast<int>(std::floor(w * f_min + 1e-9)));
    for (int f = bound_ + 1; f <= new_bound && static_cast<std::size_t>(f) < buckets_.size(); ++f)
      for (const int id : buckets_[static_cast<std::size_t>(f)])
        if (!nodes_[static_cast<std::size_t>(id)].closed) push_focal(id);
    bound_ = std::max(bound_, new_bound);
    // Pop the best current FOCAL entry (stale entries: closed, or conflicts since improved).
    int id = -1;
    while (id < 0) {
      std::pop_heap(focal_.begin(), focal_.end(), [newest](const FocalItem& a, const FocalItem& b) {
        return focal_after(newest, a.conflicts, a.f, a.t, a.node, b.conflicts, b.f, b.t, b.node);
      });
      const FocalItem item = focal_.back();
      focal_.pop_back();
      const Node& x = nodes_[static_cast<std::size_t>(item.node)];
      if (!x.closed && x.conflicts == item.conflicts) id = item.node;
    }
    Node& node = nodes_[static_cast<std::size_t>(id)];
    node.closed = true;
    --open_count_[static_cast<std::size_t>(node.f)];
    --open_total;
    if (node.finish) {
      FocalPath out;
      out.lower_bound = f_min;
      out.path.resize(static_cast<std::size_t>(node.t) + 1);
      for (int n = id; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent)
        out.path[static_cast<std::size_t>(nodes_[static_cast<std::size_t>(n)].t)] =
            nodes_[static_cast<std::size_t>(n)].cell;
      expansions_ += local;
      return out;
    }
    ++local;
    if ((local & 1023) == 0 && clock && clock->seconds() >= time_limit_s) break;
    const Cell cell = node.cell;
    const int t = node.t, conflicts = node.conflicts, nt = t + 1;
    const bool visited = node.visited;
    const int k = successors(cell, nb, next);
    for (int i = 0; i < k; ++i) {
      const Cell c = next[static_cast<std::size_t>(i)];
      if (!allowed(cell, c, t)) continue;
      const bool now_visited = visited || meets_visit(c, nt);
      const int hc = h(c, nt, now_visited);
      if (nt + hc > finish_by) continue;
      int nc = conflicts;
      if (!soft.empty() && nt <= conflict_horizon) {
        nc += soft.vertex_count(c, nt);
        if (c != cell) nc += soft.edge_count(cell, c, t);
      }
      add(c, nt, nt + hc, nc, id, false, now_visited);
      if (c == goal && c != cell && nt >= earliest_finish && now_visited)
        add(c, nt, nt, nc + finish_conflicts(nt), id, true, true);
    }
  }
  expansions_ += local;
  return {};
}

}  // namespace m2m
