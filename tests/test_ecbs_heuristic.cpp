// The parts of ECBS's high-level heuristics (mapf/dependency_graph.hpp): the exact minimum
// weighted vertex cover against brute force, the two-robot CBS's costs and bounds, DG's and WDG's
// h with their cache, and a pair without a joint plan. tests/test_ecbs.cpp runs the whole search
// with each heuristic.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <limits>
#include <utility>
#include <vector>

#include "grid/distance_table.hpp"
#include "grid_fixture.hpp"
#include "mapf/dependency_graph.hpp"
#include "mapf/pair_cbs.hpp"
#include "mapf/vertex_cover.hpp"
#include "tiny_mapf.hpp"
#include "util/rng.hpp"

using m2m::Cell;

TEST_CASE("Minimum weighted vertex cover: exact against brute force on random small graphs",
          "[ecbs][heuristic]") {
  m2m::Rng rng(7);
  for (int k = 0; k < 300; ++k) {
    const int n = static_cast<int>(m2m::uniform_int(rng, 1, 7));
    const int max_weight = k % 3 == 0 ? 1 : 3;  // every third graph a DG (weights 1)
    std::vector<m2m::WeightedEdge> edges;
    std::vector<std::vector<int>> w(static_cast<std::size_t>(n), std::vector<int>(n, 0));
    for (int u = 0; u < n; ++u)
      for (int v = u + 1; v < n; ++v)
        if (m2m::uniform_int(rng, 0, 2) == 0) {
          const int weight = static_cast<int>(m2m::uniform_int(rng, 1, max_weight));
          edges.push_back({u, v, weight});
          w[static_cast<std::size_t>(u)][static_cast<std::size_t>(v)] = weight;
        }
    // Brute force: every x in [0, max_weight]^n.
    long long best = std::numeric_limits<long long>::max();
    std::vector<int> x(static_cast<std::size_t>(n), 0);
    for (;;) {
      bool covers = true;
      long long sum = 0;
      for (int u = 0; u < n; ++u) {
        sum += x[static_cast<std::size_t>(u)];
        for (int v = u + 1; v < n; ++v)
          covers = covers && x[static_cast<std::size_t>(u)] + x[static_cast<std::size_t>(v)] >=
                                 w[static_cast<std::size_t>(u)][static_cast<std::size_t>(v)];
      }
      if (covers) best = std::min(best, sum);
      int u = 0;
      while (u < n && x[static_cast<std::size_t>(u)] == max_weight)
        x[static_cast<std::size_t>(u++)] = 0;
      if (u == n) break;
      ++x[static_cast<std::size_t>(u)];
    }
    INFO("graph " << k << ": " << n << " vertices, " << edges.size() << " edges");
    const m2m::VertexCover cover = m2m::min_weighted_vertex_cover(n, edges);
    CHECK(cover.exact);
    CHECK(cover.value == best);
    // Out of nodes: not exact, and still a lower bound.
    const m2m::VertexCover cut = m2m::min_weighted_vertex_cover(n, edges, 1);
    CHECK(cut.value <= best);
  }
  // A star of weight-2 edges: the centre pays 2 once (not 2 per edge).
  CHECK(m2m::min_weighted_vertex_cover(4, {{0, 1, 2}, {0, 2, 2}, {0, 3, 2}}).value == 2);
  // A triangle of weight 1 needs two vertices; of weight 2, x = (1, 1, 1).
  CHECK(m2m::min_weighted_vertex_cover(3, {{0, 1, 1}, {1, 2, 1}, {0, 2, 1}}).value == 2);
  CHECK(m2m::min_weighted_vertex_cover(3, {{0, 1, 2}, {1, 2, 2}, {0, 2, 2}}).value == 3);
}

TEST_CASE("Pair costs and DG / WDG h: two robots swap through a corridor with one pocket",
          "[ecbs][heuristic]") {
  // Alone each robot needs 3 steps; together one steps into the pocket and back out: 5 + 3 = 8.
  // The pair's optimum is 2 above the sum of the single optima, so WDG's h at the root is 2
  // (the edge weight) and DG's is 1 (one edge, one vertex to cover); the root LB is 8 or 7
  // instead of 6.
  const m2m::Grid g = m2m::test::grid_from_rows({"@.@@", "...."});
  const m2m::DistanceTable dist(g);
  const std::vector<Cell> starts{g.at(1, 0), g.at(1, 3)}, goals{g.at(1, 3), g.at(1, 0)};
  REQUIRE(m2m::test::optimal_soc(g, starts, goals) == 8);

  m2m::PairCbs pair(g, dist);
  const m2m::PairCost exact = pair.solve({starts[0], starts[1]}, {goals[0], goals[1]}, {}, 100);
  CHECK(exact.single == std::array<int, 2>{3, 3});
  CHECK(exact.cost == 8);
  CHECK(exact.exact);
  const m2m::PairCost dependent =
      pair.solve({starts[0], starts[1]}, {goals[0], goals[1]}, {}, 100, true);
  CHECK(dependent.cost > 6);  // stopped once the pair is shown dependent
  CHECK(dependent.cost <= 8);
  const m2m::PairCost cut = pair.solve({starts[0], starts[1]}, {goals[0], goals[1]}, {}, 0);
  CHECK_FALSE(cut.exact);
  CHECK(cut.cost == 6);  // out of nodes at the root: its cost, a lower bound

  for (const auto& [kind, h] :
       {std::pair{m2m::HighLevelHeuristic::kWdg, 2}, std::pair{m2m::HighLevelHeuristic::kDg, 1}}) {
    INFO(m2m::high_level_heuristic_name(kind));
    m2m::DependencyGraph graph(g, dist, m2m::DependencyGraphOptions{kind});
    std::vector<m2m::HeuristicAgent> agents{{0, starts[0], goals[0], 3, {}},
                                            {1, starts[1], goals[1], 3, {}}};
    CHECK(graph.evaluate(agents, {{0, 1}}) == h);
    CHECK(graph.pair_searches() == 1);
    CHECK(graph.evaluate(agents, {{1, 0}}) == h);  // the same pair: from the cache
    CHECK(graph.pair_searches() == 1);
    CHECK(graph.cache_hits() == 1);
    // Bounds below the single optima (a focal low level's f_min with w > 1) add the gap.
    agents[0].lb = agents[1].lb = 2;
    CHECK(graph.evaluate(agents, {{0, 1}}) == h + 2);
    // A constraint on robot 0 is another key: searched again.
    agents[0].constraints.vertex.emplace_back(g.at(1, 1), 1);
    CHECK(graph.evaluate(agents, {{0, 1}}).has_value());
    CHECK(graph.pair_searches() == 2);
  }
}

TEST_CASE("ECBS heuristics: a pair without a joint plan proves the node has none",
          "[ecbs][heuristic]") {
  // Robot 0's goal is forbidden from t = 0 on (a "finishes by" constraint of another robot), so
  // the pair has no plan: the two-robot search says so, and the heuristic returns no value (the
  // high level drops such a node).
  const m2m::Grid g = m2m::test::grid_from_rows({"....."});
  const m2m::DistanceTable dist(g);
  std::array<m2m::AgentConstraints, 2> constraints;
  constraints[0].from_time.emplace_back(g.at(0, 4), 0);
  m2m::PairCbs pair(g, dist);
  const m2m::PairCost none =
      pair.solve({g.at(0, 0), g.at(0, 1)}, {g.at(0, 4), g.at(0, 2)}, constraints, 100);
  CHECK(none.infeasible);
  m2m::DependencyGraph graph(g, dist, m2m::DependencyGraphOptions{m2m::HighLevelHeuristic::kWdg});
  const std::vector<m2m::HeuristicAgent> agents{{0, g.at(0, 0), g.at(0, 4), 4, constraints[0]},
                                                {1, g.at(0, 1), g.at(0, 2), 1, {}}};
  CHECK_FALSE(graph.evaluate(agents, {{0, 1}}).has_value());
}
