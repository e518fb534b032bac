#pragma once
// A warehouse grid: 4-connected, row-major cells (DESIGN.md §1). Cell roles follow the paper's
// map characters: '@' obstacle (the only blocked cell), 'e' storage slot, 's' station / driveway
// cell of the loading dock, 'r' robot home, '.' free travel cell.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace m2m {

using Cell = std::int32_t;  // row * width + col
inline constexpr Cell kNoCell = -1;

enum class CellKind : char { Obstacle = '@', Storage = 'e', Station = 's', Home = 'r', Free = '.' };

struct Grid {
  std::string name;
  int height = 0;
  int width = 0;
  std::vector<CellKind> cells;  // height * width
  // Derived role lists in increasing cell order (filled by `finalize_grid`).
  std::vector<Cell> storage, stations, homes;

  int size() const { return height * width; }
  int row(Cell c) const { return c / width; }
  int col(Cell c) const { return c % width; }
  Cell at(int r, int c) const { return r * width + c; }
  CellKind kind(Cell c) const { return cells[static_cast<std::size_t>(c)]; }
  bool passable(Cell c) const { return kind(c) != CellKind::Obstacle; }
  bool is_endpoint(Cell c) const {
    const CellKind k = kind(c);
    return k == CellKind::Storage || k == CellKind::Station || k == CellKind::Home;
  }
  // L1 (Manhattan) distance, used by Shaw relatedness and the SKU term (DESIGN.md §2).
  int manhattan(Cell a, Cell b) const;
  // Passable 4-neighbours of c; returns how many were written.
  int neighbors(Cell c, std::array<Cell, 4>& out) const;
  bool adjacent(Cell a, Cell b) const { return manhattan(a, b) == 1; }
};

// "storage", "station", "home" or "cell", for messages.
const char* role_name(CellKind kind);

// Passable cells in BFS order from `from` (itself first), at most `limit` of them.
std::vector<Cell> cells_nearest_first(const Grid& grid, Cell from, std::size_t limit);

// Builds the role lists from `cells`.
void finalize_grid(Grid& grid);

// Rows of map characters, one string per row, exactly as in the paper's format.
std::vector<std::string> grid_rows(const Grid& grid);

}  // namespace m2m
