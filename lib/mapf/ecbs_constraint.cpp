#include "mapf/ecbs_constraint.hpp"

#include <algorithm>

#include "mapf/plan_validation.hpp"
#include "mapf/rectangle_reasoning.hpp"

namespace m2m {

std::vector<int> ecbs_violators(const EcbsConstraint& c, const std::vector<const Path*>& paths,
                                int window) {
  using K = EcbsConstraint::Kind;
  if (c.kind == K::kEnterBy) {
    std::vector<int> out;
    constexpr int kAlways = std::numeric_limits<int>::max();
    if (visits(*paths[static_cast<std::size_t>(c.agent)], c.to, c.t, kAlways))
      out.push_back(c.agent);
    if (visits(*paths[static_cast<std::size_t>(c.other)], c.to, c.t - 1, kAlways))
      out.push_back(c.other);
    return out;
  }
  if (c.kind != K::kFinishBy) return {c.agent};
  std::vector<int> out;
  for (int j = 0; j < static_cast<int>(paths.size()); ++j)
    if (j != c.agent && visits(*paths[static_cast<std::size_t>(j)], c.to, c.t, window))
      out.push_back(j);
  return out;
}

void add_ecbs_constraint(AgentConstraints& out, int a, const EcbsConstraint& c, const Grid& grid,
                         int window) {
  using K = EcbsConstraint::Kind;
  if (c.kind == K::kFinishBy && c.agent != a) {
    if (window == std::numeric_limits<int>::max()) {
      out.from_time.emplace_back(c.to, c.t);
    } else {
      for (int t = c.t; t <= window; ++t) out.vertex.emplace_back(c.to, t);
    }
    return;
  }
  if (c.kind == K::kEnterBy) {
    if (a == c.agent) out.from_time.emplace_back(c.to, c.t);
    if (a == c.other) out.from_time.emplace_back(c.to, c.t - 1);
    return;
  }
  if (c.agent != a) return;
  switch (c.kind) {
    case K::kVertex:
      out.vertex.emplace_back(c.to, c.t);
      break;
    case K::kEdge:
      out.edge.emplace_back(c.from, c.to, c.t);
      break;
    case K::kFinishAfter:
      out.finish_after = std::max(out.finish_after, c.t);
      break;
    case K::kFinishBy:
      out.finish_by = std::min(out.finish_by, c.t);
      break;
    case K::kRange:
      out.range.emplace_back(c.to, c.t, c.t_end);
      break;
    case K::kEnterAfter:
      out.visit_cell = c.to;
      out.visit_after = std::max(out.visit_after, c.t);
      break;
    case K::kBarrier:
      append_barrier_cells(grid, {a, c.from, c.to, c.t}, out.vertex);
      break;
    case K::kEnterBy:
    case K::kNone:
      break;
  }
}

}  // namespace m2m
