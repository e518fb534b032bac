#pragma once
// Minimum weighted vertex cover, the last step of the WDG heuristic of CBS (Li, Felner,
// Boyarski, Sharon & Koenig, "Improved heuristics for multi-agent path finding with conflict-based
// search", IJCAI 2019, §4.3): every vertex v gets an integer value x_v >= 0 such that
// x_u + x_v >= w_uv on every edge, and the sum of the values is minimised. With all weights 1 it
// is the minimum vertex cover of the DG heuristic (§4.2).
//
// The graph splits into connected components, each solved exactly by depth-first branch and
// bound: vertices in order of decreasing degree, each tried at the values from the least its
// assigned neighbours still need up to the largest weight towards an unassigned one (a larger
// value covers nothing more), pruned by a lower bound on the rest (below). Components are small
// in CBS nodes (the robots of conflicting pairs), but their count of assignments is exponential,
// so each gets `node_budget` branch-and-bound nodes; a component that exceeds it contributes its
// lower bound instead (a greedy set of vertex-disjoint edges: any cover pays at least each one's
// weight), so the value stays a lower bound on the optimum and the result says it is not exact.
#include <cstdint>
#include <vector>

namespace m2m {

struct WeightedEdge {
  int u = -1, v = -1;
  int weight = 0;  // <= 0: no constraint
};

struct VertexCover {
  long long value = 0;  // the minimum, or a lower bound on it when !exact
  bool exact = true;
};

// Vertices are 0 .. n-1; parallel edges count with their largest weight.
VertexCover min_weighted_vertex_cover(int n, const std::vector<WeightedEdge>& edges,
                                      std::int64_t node_budget = 100000);

}  // namespace m2m
