#pragma once
// Loading warehouse maps from files, in three formats (detected from the first line):
//  - the paper's format: `height, width, n_storage, n_station, max_robots`, a blank line, then rows
//    of `@ e s r .`. The header counts can be stale (two of the authors' files are): the grid is
//    trusted and a warning is returned where they disagree.
//  - RHCR's "kiva" format (LNS-PBS code): `rows,cols`, then #endpoints, #agents and a max time, one
//    per line, then rows of `@ e r .`. Its `e` endpoints carry no storage/station distinction; the
//    role rule in MapOptions decides (default: endpoints below the home band are stations, which is
//    the rule for the authors' file).
//  - MovingAI `.map`: `type octile`, `height H`, `width W`, `map`, rows (`.` `G` `S` passable,
//    `@` `O` `T` `W` blocked). Roles are assigned by MapOptions::movingai (see below).
// Every error is an InputError naming the file, the line and what was expected.
#include <string>
#include <vector>

#include "grid/grid.hpp"

namespace m2m {

struct MapOptions {
  // kiva: an `e` endpoint in a row below the lowest row containing a home cell becomes a station;
  // every other `e` is storage.
  bool kiva_stations_below_homes = true;
  // MovingAI: a passable cell in the first or last `movingai_station_columns` columns is a
  // station; else a passable cell with an obstacle 4-neighbour is storage; else a home cell.
  int movingai_station_columns = 2;
};

struct LoadedMap {
  Grid grid;
  std::vector<std::string> warnings;  // e.g. stale header counts
};

// Reads and parses a map file; `grid.name` is the file's base name.
LoadedMap load_map_file(const std::string& path, const MapOptions& options = {});
// Parses map text; `source` names the input in messages.
LoadedMap parse_map_text(const std::string& text, const std::string& source,
                         const MapOptions& options = {});

// Checks what every simulation needs: at least one storage, station and home cell, and every
// endpoint reachable from every other. Throws InputError naming `source` otherwise.
void validate_warehouse(const Grid& grid, const std::string& source);

}  // namespace m2m
