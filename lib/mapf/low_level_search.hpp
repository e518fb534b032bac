#pragma once
// The low level of PBS as one interface (issue 11): a shortest path for one robot from its start
// (t = 0) to its goal that avoids the paths of the higher-priority robots (`hard`: vertex and swap
// conflicts; a hard robot resting at its path end blocks that cell forever), finishing only at a
// time after which no hard robot enters the goal (goal holding), with ties broken by fewer
// conflicts with `soft` (robots of no priority relation). Constraints and soft conflicts count
// only up to `window`. Two implementations, equal in cost: space-time A* (space_time_astar.hpp)
// and SIPP (sipp.hpp).
#include <cstdint>
#include <limits>
#include <memory>

#include "grid/distance_table.hpp"
#include "grid/grid.hpp"
#include "mapf/planner.hpp"
#include "mapf/reservation_table.hpp"
#include "util/budget.hpp"
#include "util/param_reader.hpp"

namespace m2m {

class LowLevelSearch {
 public:
  static constexpr int kNoWindow = std::numeric_limits<int>::max();

  virtual ~LowLevelSearch() = default;

  // A shortest path under the constraints, ending at `goal`; empty when there is none or when
  // `clock` passes `time_limit_s`.
  Path find_path(Cell start, Cell goal, const ReservationTable& hard, const ReservationTable& soft,
                 int window = kNoWindow, const Stopwatch* clock = nullptr,
                 double time_limit_s = std::numeric_limits<double>::infinity()) {
    return search(start, goal, hard, soft, window, clock, time_limit_s);
  }

  // Conflicts of the last path found with `soft` (within the window).
  int last_conflicts() const { return last_conflicts_; }
  // States expanded by all searches so far.
  std::int64_t expansions() const { return expansions_; }

 protected:
  virtual Path search(Cell start, Cell goal, const ReservationTable& hard,
                      const ReservationTable& soft, int window, const Stopwatch* clock,
                      double time_limit_s) = 0;

  int last_conflicts_ = 0;
  std::int64_t expansions_ = 0;
};

// The two implementations by name (planner parameter `low_level: sipp | astar`).
enum class LowLevelKind { kSipp, kAStar };

std::unique_ptr<LowLevelSearch> make_low_level_search(LowLevelKind kind, const Grid& grid,
                                                      const DistanceTable& dist);

// Reads the planner parameter `low_level` ("sipp", the default, or "astar").
LowLevelKind read_low_level(ParamReader& reader);

}  // namespace m2m
