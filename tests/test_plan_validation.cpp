// The independent plan validator (mapf/plan_validation.hpp) on hand-made plans, one violation
// each, and the two objectives on a plan with trailing waits.
#include <catch2/catch.hpp>

#include "grid_fixture.hpp"
#include "mapf/plan_validation.hpp"

namespace {

using m2m::Cell;
using m2m::Path;

m2m::Grid make_grid(const std::vector<std::string>& rows) {
  return m2m::test::grid_from_rows(rows);
}

// 2 x 4:   . . . .
//          . @ . .
const m2m::Grid kGrid = make_grid({"....", ".@.."});
Cell at(int r, int c) { return kGrid.at(r, c); }

}  // namespace

TEST_CASE("validate_plan accepts a valid plan with waits and different lengths", "[pbs]") {
  // Robot 0 goes (0,0)->(0,3) straight; robot 1 waits at (1,3) and then steps to (1,2).
  const std::vector<Path> paths = {{at(0, 0), at(0, 1), at(0, 2), at(0, 3)},
                                   {at(1, 3), at(1, 3), at(1, 2)}};
  CHECK(m2m::validate_plan(kGrid, {at(0, 0), at(1, 3)}, {at(0, 3), at(1, 2)}, paths, 10) == "");
  CHECK(m2m::sum_of_costs(paths) == 3 + 2);
  CHECK(m2m::makespan(paths) == 3);
}

TEST_CASE("validate_plan catches a vertex conflict", "[pbs]") {
  // Both at (0,1) at t=1.
  const std::vector<Path> paths = {{at(0, 0), at(0, 1)}, {at(0, 2), at(0, 1)}};
  CHECK(m2m::validate_plan(kGrid, {at(0, 0), at(0, 2)}, {at(0, 1), at(0, 1)}, paths, 0) ==
        "robot 0 and robot 1 both at (0,1) at t=1");
}

TEST_CASE("validate_plan catches a vertex conflict with a robot resting after its path", "[pbs]") {
  // Robot 0 ends at (0,1) at t=1 and rests there; robot 1 passes (0,1) at t=2.
  const std::vector<Path> paths = {{at(0, 0), at(0, 1)}, {at(0, 3), at(0, 2), at(0, 1), at(0, 0)}};
  CHECK(m2m::validate_plan(kGrid, {at(0, 0), at(0, 3)}, {at(0, 1), at(0, 0)}, paths, 0) ==
        "robot 0 and robot 1 both at (0,1) at t=2");
}

TEST_CASE("validate_plan catches a swap", "[pbs]") {
  const std::vector<Path> paths = {{at(0, 0), at(0, 1)}, {at(0, 1), at(0, 0)}};
  CHECK(m2m::validate_plan(kGrid, {at(0, 0), at(0, 1)}, {at(0, 1), at(0, 0)}, paths, 0) ==
        "robot 0 and robot 1 swap (0,0) and (0,1) at t=0..1");
}

TEST_CASE("validate_plan catches a teleport", "[pbs]") {
  const std::vector<Path> paths = {{at(0, 0), at(0, 2)}};
  CHECK(m2m::validate_plan(kGrid, {at(0, 0)}, {at(0, 2)}, paths, 0) ==
        "robot 0 jumps from (0,0) to (0,2) at t=1");
  // A diagonal step is not a 4-connected move either.
  const std::vector<Path> diagonal = {{at(0, 0), at(1, 0), at(0, 1)}};
  CHECK(m2m::validate_plan(kGrid, {at(0, 0)}, {at(0, 1)}, diagonal, 0) ==
        "robot 0 jumps from (1,0) to (0,1) at t=2");
}

TEST_CASE("validate_plan catches a move onto an obstacle", "[pbs]") {
  const std::vector<Path> paths = {{at(1, 0), at(1, 1), at(1, 2)}};
  CHECK(m2m::validate_plan(kGrid, {at(1, 0)}, {at(1, 2)}, paths, 0) ==
        "robot 0 at t=1 is on a blocked or invalid cell 5");
}

TEST_CASE("validate_plan checks starts, goals and path counts", "[pbs]") {
  const std::vector<Path> paths = {{at(0, 0), at(0, 1)}};
  CHECK(m2m::validate_plan(kGrid, {at(0, 1)}, {at(0, 1)}, paths, 0) ==
        "robot 0 starts at (0,0), not at its start (0,1)");
  CHECK(m2m::validate_plan(kGrid, {at(0, 0)}, {at(0, 2)}, paths, 0) ==
        "robot 0 ends at (0,1), not at its goal (0,2)");
  CHECK(m2m::validate_plan(kGrid, {at(0, 0)}, {at(0, 1)}, {{}}, 0) == "robot 0 has an empty path");
  CHECK(m2m::validate_plan(kGrid, {at(0, 0), at(0, 2)}, {at(0, 1), at(0, 3)}, paths, 0) ==
        "2 starts, 2 goals and 1 paths");
}

TEST_CASE("path_cost ignores trailing waits at the goal, not waits before it", "[pbs]") {
  CHECK(m2m::path_cost({at(0, 0)}) == 0);
  CHECK(m2m::path_cost({at(0, 0), at(0, 0), at(0, 0)}) == 0);
  CHECK(m2m::path_cost({at(0, 0), at(0, 0), at(0, 1), at(0, 1)}) == 2);
  // Leaves the goal and returns: the cost is the last arrival.
  CHECK(m2m::path_cost({at(0, 1), at(0, 2), at(0, 1)}) == 2);
  CHECK(m2m::makespan({}) == 0);
  CHECK(m2m::sum_of_costs({}) == 0);
}
