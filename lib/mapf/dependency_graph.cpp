#include "mapf/dependency_graph.hpp"

#include <algorithm>
#include <tuple>

#include "mapf/vertex_cover.hpp"

namespace m2m {

namespace {

// The robot's constraints as one list of integers, each kind sorted and closed by a separator,
// so that the same constraints collected in another order give the same key.
std::vector<int> canonical(const AgentConstraints& c) {
  std::vector<int> out;
  constexpr int kEnd = -7;
  auto vertex = c.vertex;
  std::sort(vertex.begin(), vertex.end());
  for (const auto& [cell, t] : vertex) out.insert(out.end(), {cell, t});
  out.push_back(kEnd);
  auto range = c.range;
  std::sort(range.begin(), range.end());
  for (const auto& [cell, lo, hi] : range) out.insert(out.end(), {cell, lo, hi});
  out.push_back(kEnd);
  auto edge = c.edge;
  std::sort(edge.begin(), edge.end());
  for (const auto& [from, to, t] : edge) out.insert(out.end(), {from, to, t});
  out.push_back(kEnd);
  auto from_time = c.from_time;
  std::sort(from_time.begin(), from_time.end());
  for (const auto& [cell, t] : from_time) out.insert(out.end(), {cell, t});
  out.push_back(kEnd);
  out.insert(out.end(), {c.finish_after, c.finish_by, c.visit_cell, c.visit_after});
  return out;
}

}  // namespace

const std::vector<std::string>& high_level_heuristic_names() {
  static const std::vector<std::string> names{"none", "dg", "wdg"};
  return names;
}

std::optional<HighLevelHeuristic> high_level_heuristic_from_name(const std::string& name) {
  const auto& names = high_level_heuristic_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) return std::nullopt;
  return static_cast<HighLevelHeuristic>(it - names.begin());
}

const std::string& high_level_heuristic_name(HighLevelHeuristic h) {
  return high_level_heuristic_names()[static_cast<std::size_t>(h)];
}

std::size_t DependencyGraph::KeyHash::operator()(const Key& k) const {
  // FNV-1a over the two robots and their lists.
  std::uint64_t h = 1469598103934665603ull;
  const auto mix = [&](int x) {
    h ^= static_cast<std::uint32_t>(x);
    h *= 1099511628211ull;
  };
  mix(k.i);
  mix(k.j);
  for (const int x : k.ci) mix(x);
  mix(-11);
  for (const int x : k.cj) mix(x);
  return static_cast<std::size_t>(h);
}

DependencyGraph::DependencyGraph(const Grid& grid, const DistanceTable& dist,
                                 DependencyGraphOptions options)
    : options_(options), pair_(grid, dist) {}

std::optional<long long> DependencyGraph::evaluate(const std::vector<HeuristicAgent>& agents,
                                                   const std::vector<std::pair<int, int>>& pairs,
                                                   const Stopwatch* clock, double time_limit_s) {
  if (options_.kind == HighLevelHeuristic::kNone || pairs.empty()) return 0;
  std::vector<std::vector<int>> lists;
  lists.reserve(agents.size());
  for (const HeuristicAgent& a : agents) lists.push_back(canonical(a.constraints));
  const bool dg = options_.kind == HighLevelHeuristic::kDg;
  std::vector<WeightedEdge> edges;
  // Per robot of the graph: its optimum alone minus its bound in the node (-1: not seen yet).
  std::vector<long long> delta(agents.size(), -1);
  for (auto [x, y] : pairs) {
    if (agents[static_cast<std::size_t>(x)].agent > agents[static_cast<std::size_t>(y)].agent)
      std::swap(x, y);
    const HeuristicAgent& a = agents[static_cast<std::size_t>(x)];
    const HeuristicAgent& b = agents[static_cast<std::size_t>(y)];
    Key key{a.agent, b.agent, lists[static_cast<std::size_t>(x)],
            lists[static_cast<std::size_t>(y)]};
    PairCost pc;
    if (const auto it = cache_.find(key); it != cache_.end()) {
      ++cache_hits_;
      pc = it->second;
    } else {
      ++pair_searches_;
      pc = pair_.solve({a.start, b.start}, {a.goal, b.goal}, {a.constraints, b.constraints},
                       options_.pair_nodes, dg, clock, time_limit_s);
      if (pc.timed_out) return 0;  // the clock ends the whole search; 0 is admissible
      if (cache_.size() >= options_.cache_limit) cache_.clear();
      cache_.emplace(std::move(key), pc);
    }
    if (pc.infeasible) return std::nullopt;
    const long long independent = static_cast<long long>(pc.single[0]) + pc.single[1];
    const long long weight = dg ? (pc.cost > independent ? 1 : 0) : pc.cost - independent;
    if (weight > 0) edges.push_back({x, y, static_cast<int>(weight)});
    for (const auto& [v, single] : {std::pair{x, pc.single[0]}, std::pair{y, pc.single[1]}}) {
      auto& d = delta[static_cast<std::size_t>(v)];
      if (d < 0) d = std::max(0, single - agents[static_cast<std::size_t>(v)].lb);
    }
  }
  long long h = 0;
  for (const long long d : delta) h += std::max<long long>(d, 0);
  h +=
      min_weighted_vertex_cover(static_cast<int>(agents.size()), edges, options_.cover_nodes).value;
  return h;
}

}  // namespace m2m
