#include "mapf/corridor_reasoning.hpp"

#include <algorithm>
#include <array>

#include "mapf/plan_validation.hpp"

namespace m2m {

namespace {

Cell at_time(const Path& p, int t) {
  return p[static_cast<std::size_t>(std::clamp<int>(t, 0, static_cast<int>(p.size()) - 1))];
}

}  // namespace

CorridorReasoning::CorridorReasoning(const Grid& grid, const DistanceTable& dist)
    : grid_(grid),
      dist_(dist),
      chain_(static_cast<std::size_t>(grid.size()), 0),
      seen_(static_cast<std::size_t>(grid.size()), 0) {}

bool CorridorReasoning::interior(Cell c) const {
  std::array<Cell, 4> nb;
  return grid_.neighbors(c, nb) == 2;
}

int CorridorReasoning::bypass(Cell from, Cell to) {
  ++bfs_stamp_;
  queue_.clear();
  queue_.push_back(from);
  seen_[static_cast<std::size_t>(from)] = bfs_stamp_;
  std::array<Cell, 4> nb;
  // Breadth-first by layers: queue_[begin, end) is the layer at distance d.
  for (std::size_t begin = 0, d = 0; begin < queue_.size(); ++d) {
    const std::size_t end = queue_.size();
    for (std::size_t i = begin; i < end; ++i) {
      const Cell c = queue_[i];
      if (c == to) return static_cast<int>(d);
      const int k = grid_.neighbors(c, nb);
      for (int j = 0; j < k; ++j) {
        const auto n = static_cast<std::size_t>(nb[static_cast<std::size_t>(j)]);
        if (seen_[n] == bfs_stamp_ || chain_[n] == stamp_) continue;
        seen_[n] = bfs_stamp_;
        queue_.push_back(nb[static_cast<std::size_t>(j)]);
      }
    }
    begin = end;
  }
  return DistanceTable::kUnreachable;
}

std::optional<std::pair<RangeConstraint, RangeConstraint>> CorridorReasoning::split(
    int a, const Path& pa, int b, const Path& pb, Cell u, Cell v, int t) {
  // The chain cell both robots use, and when each is there.
  Cell x = u;
  int ta = t, tb = t;
  if (v >= 0) {  // a swap: a at u at t and at v at t + 1, b the other way
    if (interior(u)) {
      tb = t + 1;
    } else {
      x = v;
      ta = t + 1;
    }
  }
  if (!interior(x)) return std::nullopt;

  // Mark the chain through x and list it as a line, end to end: line_[0] and line_.back() are
  // its ends (the first cells on either side with other than two neighbours). A chain that
  // closes on itself has no ends.
  ++stamp_;
  chain_[static_cast<std::size_t>(x)] = stamp_;
  std::array<Cell, 4> nb;
  grid_.neighbors(x, nb);
  std::array<std::vector<Cell>, 2> sides;
  for (int s = 0; s < 2; ++s) {
    Cell prev = x, cur = nb[static_cast<std::size_t>(s)];
    while (interior(cur)) {
      if (chain_[static_cast<std::size_t>(cur)] == stamp_) return std::nullopt;  // a loop
      chain_[static_cast<std::size_t>(cur)] = stamp_;
      sides[static_cast<std::size_t>(s)].push_back(cur);
      std::array<Cell, 4> next;
      grid_.neighbors(cur, next);
      const Cell step = next[0] == prev ? next[1] : next[0];
      prev = cur;
      cur = step;
    }
    sides[static_cast<std::size_t>(s)].push_back(cur);  // the end
  }
  line_.assign(sides[0].rbegin(), sides[0].rend());
  line_.push_back(x);
  line_.insert(line_.end(), sides[1].begin(), sides[1].end());
  const int cells = static_cast<int>(line_.size()) - 2;
  if (line_.front() == line_.back()) return std::nullopt;  // both ends on one cell
  std::array<Cell, 4> scratch;
  const bool dead_front = grid_.neighbors(line_.front(), scratch) == 1;
  const bool dead_back = grid_.neighbors(line_.back(), scratch) == 1;
  if (dead_front || dead_back) {
    if (dead_front && !dead_back) std::reverse(line_.begin(), line_.end());
    return dead_end_split(a, pa, b, pb);
  }
  const int k = cells + 1;  // steps from one end to the other
  const auto in_chain = [&](Cell c) { return chain_[static_cast<std::size_t>(c)] == stamp_; };
  for (const Path* p : {&pa, &pb})
    if (in_chain(p->front()) || in_chain(p->back())) return std::nullopt;

  // Where each robot entered the chain before the conflict and where it leaves it after.
  const auto ends = [&](const Path& p, int at) {
    int before = at, after = at;
    while (in_chain(at_time(p, before))) --before;  // the start is outside: ends by t = 0
    while (in_chain(at_time(p, after))) ++after;    // the goal is outside: ends at the path's end
    return std::pair{at_time(p, before), at_time(p, after)};
  };
  const auto [u0, u1] = ends(pa, ta);
  const auto [b_in, b_out] = ends(pb, tb);
  if (u0 == u1 || b_in != u1 || b_out != u0) return std::nullopt;  // not opposite crossings

  const int la = dist_(pa.front(), u1), ra = bypass(pa.front(), u1);
  const int lb = dist_(pb.front(), u0), rb = bypass(pb.front(), u0);
  const RangeConstraint for_a{a, u1, 0, std::min(ra - 1, lb + k)};
  const RangeConstraint for_b{b, u0, 0, std::min(rb - 1, la + k)};
  if (!visits(pa, u1, for_a.lo, for_a.hi) || !visits(pb, u0, for_b.lo, for_b.hi))
    return std::nullopt;
  return std::pair{for_a, for_b};
}

std::optional<std::pair<RangeConstraint, RangeConstraint>> CorridorReasoning::dead_end_split(
    int a, const Path& pa, int b, const Path& pb) const {
  // line_[0] is the aisle's entrance (a junction, or a dead end when the line is all there is),
  // line_.back() its dead end: every cell of line_ after the first is reached through the ones
  // before it. Positions: the index on the line; -1 off it (reached only through line_[0]).
  const auto pos = [&](Cell c) {
    const auto it = std::find(line_.begin(), line_.end(), c);
    return it == line_.end() ? -1 : static_cast<int>(it - line_.begin());
  };
  const int sa = pos(pa.front()), ga = pos(pa.back()), sb = pos(pb.front()), gb = pos(pb.back());
  // `out` must come from depth >= q to depth <= p, `in` from <= p to >= q: both cross the
  // stretch between line_[p] and line_[q], in opposite directions, with no way round.
  const auto cut = [&](int out, const Path& po, int s_out, int g_out, int in, const Path& pi,
                       int s_in, int g_in)
      -> std::optional<std::pair<RangeConstraint, RangeConstraint>> {
    const int p = std::max({s_in, g_out, 0}), q = std::min(g_in, s_out);
    if (p >= q) return std::nullopt;
    const Cell u0 = line_[static_cast<std::size_t>(p)], u1 = line_[static_cast<std::size_t>(q)];
    const int k = q - p;
    // `in` crosses first: `out` reaches u0 no earlier than in's earliest time at u1 plus k + 1;
    // `out` crosses first: `in` reaches u1 no earlier than out's earliest time at u0 plus k + 1.
    const RangeConstraint for_out{out, u0, 0, dist_(pi.front(), u1) + k};
    const RangeConstraint for_in{in, u1, 0, dist_(po.front(), u0) + k};
    if (!visits(po, u0, for_out.lo, for_out.hi) || !visits(pi, u1, for_in.lo, for_in.hi))
      return std::nullopt;
    return std::pair{for_out, for_in};
  };
  if (auto r = cut(a, pa, sa, ga, b, pb, sb, gb)) return r;
  return cut(b, pb, sb, gb, a, pa, sa, ga);
}

}  // namespace m2m
