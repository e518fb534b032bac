#pragma once
// The pairwise-dependency heuristics of CBS's high level (Li, Felner, Boyarski, Sharon & Koenig,
// "Improved heuristics for multi-agent path finding with conflict-based search", IJCAI 2019), as
// EECBS (Li, Ruml & Koenig, AAAI 2021, §4) adds them to a bounded-suboptimal search whose robot
// bounds lb_v are lower bounds, not optimal costs:
//  - for each pair of robots that conflict in the node, a two-robot CBS under the node's
//    constraints of the two (mapf/pair_cbs.hpp; the other robots ignored) gives each robot's
//    optimum alone, c_v >= lb_v, and the pair's optimum c_ij >= c_i + c_j;
//  - DG (§4.2): an edge (i, j) when c_ij > c_i + c_j (the pair is dependent), h = the minimum
//    vertex cover; WDG (§4.3): the edge weight c_ij - c_i - c_j, h = the minimum weighted vertex
//    cover (mapf/vertex_cover.hpp);
//  - h adds, over the robots of those pairs, c_v - lb_v (EECBS's delta_g).
// Admissible: in any plan of the node's subtree robot v costs c_v + x_v with x_v >= 0, and a pair
// costs at least c_ij, so x_i + x_j >= c_ij - c_i - c_j: the x_v are a weighted cover. A pair
// search that runs out of nodes reports a lower bound on c_ij, and a cover search that runs out
// of nodes reports a lower bound on the cover, so h never exceeds the truth. A pair without any
// joint plan proves that the node has none.
//
// Results are cached by the pair and the two robots' constraint lists (in a canonical order), so
// a child that changed neither robot's constraints reuses its parent's result (EECBS's lookup
// table); the cache is emptied when it holds `cache_limit` entries.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "grid/distance_table.hpp"
#include "grid/grid.hpp"
#include "mapf/focal_space_time_search.hpp"
#include "mapf/pair_cbs.hpp"
#include "util/budget.hpp"

namespace m2m {

enum class HighLevelHeuristic { kNone, kDg, kWdg };

// "none", "dg", "wdg", in the enum's order.
const std::vector<std::string>& high_level_heuristic_names();
std::optional<HighLevelHeuristic> high_level_heuristic_from_name(const std::string& name);
const std::string& high_level_heuristic_name(HighLevelHeuristic h);

// One robot of a conflicting pair, as the high-level node has it.
struct HeuristicAgent {
  int agent = -1;
  Cell start = -1, goal = -1;
  int lb = 0;  // the robot's lower bound in the node
  AgentConstraints constraints;
};

struct DependencyGraphOptions {
  HighLevelHeuristic kind = HighLevelHeuristic::kWdg;
  // Expansions per two-robot CBS. EECBS stops its sub-CBS after 4 (CBSHeuristic::node_limit);
  // this one has no conflict prioritisation or CG heuristic of its own, so it gets a few more.
  std::int64_t pair_nodes = 16;
  std::int64_t cover_nodes = 100000;  // branch-and-bound nodes per component of the cover
  std::size_t cache_limit = 200000;
};

class DependencyGraph {
 public:
  DependencyGraph(const Grid& grid, const DistanceTable& dist, DependencyGraphOptions options);

  // h of a node whose conflicting robot pairs are `pairs` (indices into `agents`); empty when a
  // pair has no joint plan under the node's constraints (the node can be dropped).
  std::optional<long long> evaluate(const std::vector<HeuristicAgent>& agents,
                                    const std::vector<std::pair<int, int>>& pairs,
                                    const Stopwatch* clock = nullptr,
                                    double time_limit_s = std::numeric_limits<double>::infinity());

  std::int64_t pair_searches() const { return pair_searches_; }
  std::int64_t cache_hits() const { return cache_hits_; }
  std::int64_t low_level_calls() const { return pair_.low_level_calls(); }

 private:
  struct Key {
    int i = -1, j = -1;
    std::vector<int> ci, cj;  // canonical constraint lists
    bool operator==(const Key& o) const { return i == o.i && j == o.j && ci == o.ci && cj == o.cj; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };

  DependencyGraphOptions options_;
  PairCbs pair_;
  std::unordered_map<Key, PairCost, KeyHash> cache_;
  std::int64_t pair_searches_ = 0, cache_hits_ = 0;
};

}  // namespace m2m
