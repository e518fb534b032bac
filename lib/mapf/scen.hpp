#pragma once
// One-shot MAPF instances from the MovingAI benchmark (.scen files) and plans written for
// Kei18/mapf-visualizer, so the planner can be compared with the MAPF literature on its standard
// instances (issue 3, `m2m plan`). Coordinates are (x, y) = (column, row), (0, 0) top left, in both
// formats.
#include <iosfwd>
#include <string>
#include <vector>

#include "grid/grid.hpp"
#include "mapf/planner.hpp"
#include "util/rng.hpp"

namespace m2m {

struct Scenario {
  std::vector<Cell> starts, goals;
  std::vector<double> optimal_lengths;  // the file's `optlen` column (octile on 8-connected maps)
  std::string map_name;                 // the file's `map` column of the first row
};

// Reads `version 1`, then tab-separated rows `bucket map width height sx sy gx gy optlen`; keeps
// the first k rows (k <= 0: all). Every row read must fit `grid` (width, height, passable cells)
// and starts and goals must be distinct. InputError names `source`, the line and what was expected,
// also when the file has fewer than k rows.
Scenario parse_scen_text(const std::string& text, const std::string& source, const Grid& grid,
                         int k);
Scenario load_scen_file(const std::string& path, const Grid& grid, int k);

// Writes `version 1` and one row per robot, bucket 0, `map_name` in the map column, optlen the
// exact 4-connected distance (parse_scen_text reads it back).
void write_scen(std::ostream& out, const Grid& grid, const std::string& map_name,
                const std::vector<Cell>& starts, const std::vector<Cell>& goals);

// Robots from `n` distinct random home cells ('r') to `n` distinct random endpoint cells ('e' or
// 's'): the one-shot instances of issue 11. InputError naming `source` when the grid has fewer
// than n of either.
PlanningProblem random_home_to_endpoint(const Grid& grid, int n, Rng& rng,
                                        const std::string& source);

struct VisualizerLog {
  std::string map_file;  // as written in `map_file=`
  std::string solver = "pbs";
  bool solved = false;
  double comp_time_ms = 0.0;
};

// The mapf-visualizer / lacam3 log: agents=, map_file=, solver=, solved=, soc=, makespan=,
// comp_time= (ms), starts=, goals=, then `solution=` and one line per tick t = 0..makespan,
// `t:(x,y),(x,y),...,` (a comma after every tuple; robots rest at their last cell).
void write_visualizer_log(std::ostream& out, const Grid& grid, const std::vector<Cell>& starts,
                          const std::vector<Cell>& goals, const std::vector<Path>& paths,
                          const VisualizerLog& info);
// Writes the log to `path`; InputError if it cannot be written.
void save_visualizer_log(const std::string& path, const Grid& grid, const std::vector<Cell>& starts,
                         const std::vector<Cell>& goals, const std::vector<Path>& paths,
                         const VisualizerLog& info);

}  // namespace m2m
