#include "mapf/pair_cbs.hpp"

#include <algorithm>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

namespace m2m {

namespace {

Cell at(const Path& p, int t) {
  return p[static_cast<std::size_t>(std::min<int>(t, static_cast<int>(p.size()) - 1))];
}

// The conflict to split: the earliest target conflict (robot a rests at its goal u, robot b is
// there), else the earliest vertex conflict (at u) or swap (a moves u -> v during t -> t+1).
struct PairConflict {
  enum class Kind { kNone, kVertex, kEdge, kTarget };
  Kind kind = Kind::kNone;
  int a = 0;
  Cell u = -1, v = -1;
  int t = 0;
};

struct PairNode {
  std::array<AgentConstraints, 2> constraints;
  std::array<Path, 2> paths;
  std::array<int, 2> lb{0, 0};
  PairConflict conflict;  // the one to split (kind kNone: the paths are conflict-free)
};

PairConflict first_conflict(const std::array<Path, 2>& p) {
  const int rest0 = static_cast<int>(p[0].size()) - 1, rest1 = static_cast<int>(p[1].size()) - 1;
  PairConflict first;
  for (int t = 0; t <= std::max(rest0, rest1); ++t) {
    const Cell c0 = at(p[0], t), c1 = at(p[1], t);
    if (c0 == c1) {
      if (t >= rest0 || t >= rest1)
        return {PairConflict::Kind::kTarget, t >= rest0 ? 0 : 1, c0, -1, t};
      if (first.kind == PairConflict::Kind::kNone)
        first = {PairConflict::Kind::kVertex, 0, c0, -1, t};
      continue;
    }
    if (t > 0 && first.kind == PairConflict::Kind::kNone && at(p[0], t - 1) == c1 &&
        at(p[1], t - 1) == c0)
      first = {PairConflict::Kind::kEdge, 0, c1, c0, t - 1};
  }
  return first;
}

}  // namespace

PairCbs::PairCbs(const Grid& grid, const DistanceTable& dist)
    : low_(grid, dist), soft_(grid.size()) {}

PairCost PairCbs::solve(const std::array<Cell, 2>& starts, const std::array<Cell, 2>& goals,
                        const std::array<AgentConstraints, 2>& constraints,
                        std::int64_t node_budget, bool dependence_only, const Stopwatch* clock,
                        double time_limit_s) {
  PairCost out;
  std::vector<PairNode> nodes;
  // (cost, conflicting, node): conflict-free nodes first among equal costs.
  std::set<std::tuple<long long, bool, int>> open;
  const auto out_of_time = [&] { return clock && clock->seconds() >= time_limit_s; };
  // Replans robot k of `node` against the other's path; false when it has no path.
  const auto replan = [&](PairNode& node, int k) {
    const auto uk = static_cast<std::size_t>(k);
    soft_.clear();
    if (!node.paths[1 - uk].empty()) soft_.add(1 - k, &node.paths[1 - uk]);
    ++low_level_calls_;
    FocalPath p = low_.find_path(starts[uk], goals[uk], node.constraints[uk], soft_, 1.0, clock,
                                 time_limit_s);
    if (p.path.empty()) return false;
    node.lb[uk] = std::max(node.lb[uk], p.lower_bound);  // more constraints: no lower optimum
    node.paths[uk] = std::move(p.path);
    return true;
  };
  const auto push = [&](PairNode node) {
    node.conflict = first_conflict(node.paths);
    open.emplace(static_cast<long long>(node.lb[0]) + node.lb[1],
                 node.conflict.kind != PairConflict::Kind::kNone, static_cast<int>(nodes.size()));
    nodes.push_back(std::move(node));
  };

  PairNode root;
  root.constraints = constraints;
  for (int k = 0; k < 2; ++k)
    if (!replan(root, k)) {
      out.timed_out = out_of_time();
      out.infeasible = !out.timed_out;
      return out;
    }
  out.single = root.lb;
  out.cost = static_cast<long long>(root.lb[0]) + root.lb[1];
  const long long independent = out.cost;
  push(std::move(root));

  std::int64_t expanded = 0;
  while (!open.empty()) {
    const auto [cost, conflicting, id] = *open.begin();
    out.cost = std::max(out.cost, cost);  // best first: no plan below the top of OPEN
    if (!conflicting) {
      out.exact = true;
      return out;
    }
    if ((dependence_only && cost > independent) || expanded >= node_budget) return out;
    open.erase(open.begin());
    ++expanded;
    const PairConflict c = nodes[static_cast<std::size_t>(id)].conflict;
    for (int side = 0; side < 2; ++side) {
      PairNode child = nodes[static_cast<std::size_t>(id)];
      int replanned = side;
      switch (c.kind) {
        case PairConflict::Kind::kVertex:
          child.constraints[static_cast<std::size_t>(side)].vertex.emplace_back(c.u, c.t);
          break;
        case PairConflict::Kind::kEdge:
          child.constraints[static_cast<std::size_t>(side)].edge.emplace_back(
              side == 0 ? c.u : c.v, side == 0 ? c.v : c.u, c.t);
          break;
        case PairConflict::Kind::kTarget: {
          // Robot a finishes after t | robot a finishes by t and the other robot is not at a's
          // goal from t on (mapf/ecbs.hpp): disjoint children that cover the node.
          auto& mine = child.constraints[static_cast<std::size_t>(c.a)];
          if (side == 0) {
            mine.finish_after = std::max(mine.finish_after, c.t);
            replanned = c.a;
          } else {
            mine.finish_by = std::min(mine.finish_by, c.t);
            child.constraints[static_cast<std::size_t>(1 - c.a)].from_time.emplace_back(c.u, c.t);
            replanned = 1 - c.a;
          }
          break;
        }
        case PairConflict::Kind::kNone:
          break;
      }
      if (replan(child, replanned)) {
        push(std::move(child));
      } else if (out_of_time()) {
        out.timed_out = true;
        return out;  // out.cost: this node's cost, the least in OPEN when it was popped
      }
    }
  }
  out.infeasible = true;  // OPEN emptied: no joint plan under the constraints
  return out;
}

}  // namespace m2m
