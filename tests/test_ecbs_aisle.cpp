// Aisle reasoning of ECBS (EcbsOptions::aisle_reasoning, mapf/ecbs.hpp): the dead-end aisles of a
// grid (mapf/dead_end_aisles.hpp), the low level's visit requirement, the split's soundness
// against the joint-state oracle of tiny_mapf.hpp on random comb-shaped warehouses (w = 1: the
// optimum; w > 1: within w of the bound, the bound below the optimum). The plugin switch is
// tested beside rectangle_reasoning's, in test_ecbs_rectangle.cpp.
#include <algorithm>
#include <catch2/catch.hpp>
#include <limits>
#include <string>
#include <vector>

#include "ecbs_oracle.hpp"
#include "grid/distance_table.hpp"
#include "grid_fixture.hpp"
#include "mapf/dead_end_aisles.hpp"
#include "mapf/ecbs.hpp"
#include "mapf/focal_space_time_search.hpp"
#include "mapf/plan_validation.hpp"
#include "mapf/planner.hpp"
#include "mapf/reservation_table.hpp"
#include "tiny_mapf.hpp"
#include "util/rng.hpp"

namespace {

using m2m::Cell;

constexpr m2m::test::EcbsSwitch<&m2m::EcbsOptions::aisle_reasoning> solve;

// A comb: row 0 open, and below it every other column an aisle closed at the bottom, of a random
// depth in [1, h - 1] (the columns between are walls). Starts on row 0; goals anywhere, in most
// instances two of them in one aisle.
m2m::test::TinyInstance random_comb(m2m::Rng& rng, int agents, int h, int w) {
  std::vector<std::string> rows(static_cast<std::size_t>(h), std::string(w, '@'));
  rows[0] = std::string(w, '.');
  // Most instances put two goals in one aisle of full depth (where the split applies).
  const bool shared = m2m::uniform_real(rng) < 0.7;
  const int shared_col = 2 * static_cast<int>(m2m::uniform_int(rng, 0, (w - 1) / 2));
  for (int c = 0; c < w; c += 2) {
    const int depth =
        shared && c == shared_col ? h - 1 : static_cast<int>(m2m::uniform_int(rng, 1, h - 1));
    for (int r = 1; r <= depth; ++r)
      rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] = '.';
  }
  m2m::test::TinyInstance out{m2m::test::grid_from_rows(rows), {}, {}};
  const m2m::Grid& g = out.grid;
  std::vector<Cell> top, free;
  for (Cell c = 0; c < g.size(); ++c) {
    if (!g.passable(c)) continue;
    free.push_back(c);
    if (g.row(c) == 0) top.push_back(c);
  }
  const auto pick = [&](const std::vector<Cell>& from, std::vector<Cell>& into) {
    while (static_cast<int>(into.size()) < agents) {
      const Cell c = from[static_cast<std::size_t>(
          m2m::uniform_int(rng, 0, static_cast<std::int64_t>(from.size()) - 1))];
      if (std::find(into.begin(), into.end(), c) == into.end()) into.push_back(c);
    }
  };
  pick(top, out.starts);
  if (shared) {  // rows 1 and 2 of that aisle, in either order
    out.goals.push_back(g.at(1, shared_col));
    out.goals.push_back(g.at(2, shared_col));
    if (m2m::uniform_real(rng) < 0.5) std::swap(out.goals[0], out.goals[1]);
  }
  pick(free, out.goals);
  return out;
}

}  // namespace

TEST_CASE("Dead-end aisles: junction, entrance and depths; no aisle without a junction",
          "[ecbs][aisle]") {
  // Columns 0 (rows 2-4), 2 (rows 2-3) and 4 (rows 2-3) hang from the open rows 0-1; the pair on
  // row 5 is a path with two dead ends. A chain runs on through cells of two neighbours, so the
  // open rows must be two deep for row 1 to hold the junctions.
  const m2m::Grid g =
      m2m::test::grid_from_rows({".....", ".....", ".@.@.", ".@.@.", ".@@@@", "@..@@"});
  const m2m::DeadEndAisles aisles(g);
  REQUIRE(aisles.count() == 3);
  const int a = aisles.aisle_of(g.at(4, 0));
  REQUIRE(a >= 0);
  CHECK(aisles.aisle(a).junction == g.at(1, 0));
  CHECK(aisles.aisle(a).entrance == g.at(2, 0));
  CHECK(aisles.depth(g.at(2, 0)) == 1);
  CHECK(aisles.depth(g.at(4, 0)) == 3);
  CHECK(aisles.aisle_of(g.at(3, 0)) == a);
  const int b = aisles.aisle_of(g.at(3, 2));
  CHECK(b >= 0);
  CHECK(b != a);
  CHECK(aisles.aisle(b).junction == g.at(1, 2));
  CHECK(aisles.depth(g.at(3, 2)) == 2);
  REQUIRE(aisles.aisle_of(g.at(3, 4)) >= 0);
  CHECK(aisles.aisle(aisles.aisle_of(g.at(3, 4))).junction == g.at(1, 4));
  CHECK(aisles.aisle_of(g.at(1, 0)) == -1);  // the junction is not in the aisle
  CHECK(aisles.depth(g.at(1, 1)) == 0);
  CHECK(aisles.aisle_of(g.at(5, 1)) == -1);  // the isolated pair
  CHECK(aisles.aisle_of(g.at(5, 2)) == -1);
}

TEST_CASE("ECBS low level: a visit requirement sends the robot back to a cell late enough",
          "[ecbs][aisle]") {
  // From (0,0) to the bottom of the aisle (2,2): 4 steps. Having to be at the junction (0,2) at
  // a time >= 6 makes it wait there (or come back): at (0,2) at 6, then 2 more steps.
  const m2m::Grid g = m2m::test::grid_from_rows({"....", "@@.@", "@@.@"});
  const m2m::DistanceTable dist(g);
  const m2m::ReservationTable soft(g.size());
  m2m::FocalSpaceTimeSearch low(g, dist);
  m2m::AgentConstraints c;
  c.visit_cell = g.at(0, 2);
  c.visit_after = 6;
  const m2m::FocalPath p = low.find_path(g.at(0, 0), g.at(2, 2), c, soft, 1.0);
  REQUIRE(p.path.size() == 9);
  CHECK(p.lower_bound == 8);
  bool late = false;
  for (std::size_t t = 6; t < p.path.size(); ++t) late |= p.path[t] == g.at(0, 2);
  CHECK(late);
  // A visit already met at the start; a visit the bans make impossible leaves no path.
  m2m::AgentConstraints at_start;
  at_start.visit_cell = g.at(0, 0);
  at_start.visit_after = 0;
  CHECK(low.find_path(g.at(0, 0), g.at(2, 2), at_start, soft, 1.0).path.size() == 5);
  m2m::AgentConstraints banned = c;
  banned.from_time.emplace_back(g.at(0, 2), 5);
  CHECK(low.find_path(g.at(0, 0), g.at(2, 2), banned, soft, 1.0).path.empty());
}

TEST_CASE("ECBS aisle reasoning: the deeper goal's robot enters first", "[ecbs][aisle]") {
  // Robot 1 starts next to the aisle (column 2) with the shallower goal; robot 0 has the deepest
  // cell. Robot 1 steps aside, robot 0 enters, robot 1 follows: 5 + 5.
  const m2m::Grid g = m2m::test::grid_from_rows({".....", "@@.@@", "@@.@@", "@@.@@"});
  const std::vector<Cell> starts{g.at(0, 0), g.at(0, 1)}, goals{g.at(3, 2), g.at(2, 2)};
  REQUIRE(m2m::test::optimal_soc(g, starts, goals) == 10);
  for (const bool target : {false, true})
    for (const double w : {1.0, 1.2}) {
      const m2m::PlanResult r = solve(g, starts, goals, w, true, target);
      REQUIRE(r.success);
      REQUIRE(m2m::validate_plan(g, starts, goals, r.paths, 0).empty());
      const long long cost = m2m::sum_of_costs(r.paths);
      CHECK(r.lower_bound <= 10);
      CHECK(static_cast<double>(cost) <= w * static_cast<double>(r.lower_bound) + 1e-9);
      if (w == 1.0) CHECK(cost == 10);
    }
}

TEST_CASE(
    "ECBS aisle reasoning on random comb warehouses: optimal with w = 1, within w of the bound",
    "[ecbs][aisle]") {
  m2m::Rng rng(31);
  m2m::test::SwitchTally tally;
  int shared_aisle = 0;
  for (int k = 0; k < 120; ++k) {
    const int agents = k % 3 == 0 ? 3 : 2;
    const int h = static_cast<int>(m2m::uniform_int(rng, 3, agents == 3 ? 3 : 4));
    const int w = static_cast<int>(m2m::uniform_int(rng, 3, 5));
    const m2m::test::TinyInstance instance = random_comb(rng, agents, h, w);
    const m2m::Grid& g = instance.grid;
    const std::vector<Cell>&starts = instance.starts, &goals = instance.goals;
    const long long optimum = m2m::test::optimal_soc(g, starts, goals);
    if (optimum < 0) continue;
    const m2m::DeadEndAisles aisles(g);
    bool shared = false;
    for (std::size_t i = 0; i < goals.size(); ++i)
      for (std::size_t j = i + 1; j < goals.size(); ++j)
        shared |= aisles.aisle_of(goals[i]) >= 0 &&
                  aisles.aisle_of(goals[i]) == aisles.aisle_of(goals[j]);
    shared_aisle += shared ? 1 : 0;
    INFO("instance " << k << ": " << agents << " robots, optimum " << optimum);
    m2m::test::check_switch<&m2m::EcbsOptions::aisle_reasoning>(g, starts, goals, optimum, tally);
  }
  // Seed 31 gives 749 solved runs of 960, 66 instances with two goals in one aisle, and 30 runs
  // whose search the split changed.
  CHECK(tally.solved >= 700);  // of the runs (8 per instance)
  CHECK(shared_aisle >= 60);   // instances with two goals in one aisle
  CHECK(tally.changed >= 25);  // runs where the split changed the search
}
