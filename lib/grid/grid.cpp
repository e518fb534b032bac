#include "grid/grid.hpp"

#include <cstdlib>

namespace m2m {

int Grid::manhattan(Cell a, Cell b) const {
  return std::abs(row(a) - row(b)) + std::abs(col(a) - col(b));
}

int Grid::neighbors(Cell c, std::array<Cell, 4>& out) const {
  int n = 0;
  const int r = row(c), k = col(c);
  if (r > 0 && passable(c - width)) out[n++] = c - width;
  if (k > 0 && passable(c - 1)) out[n++] = c - 1;
  if (k + 1 < width && passable(c + 1)) out[n++] = c + 1;
  if (r + 1 < height && passable(c + width)) out[n++] = c + width;
  return n;
}

const char* role_name(CellKind kind) {
  switch (kind) {
    case CellKind::Storage:
      return "storage";
    case CellKind::Station:
      return "station";
    case CellKind::Home:
      return "home";
    default:
      return "cell";
  }
}

void finalize_grid(Grid& grid) {
  grid.storage.clear();
  grid.stations.clear();
  grid.homes.clear();
  for (Cell c = 0; c < grid.size(); ++c) {
    switch (grid.kind(c)) {
      case CellKind::Storage:
        grid.storage.push_back(c);
        break;
      case CellKind::Station:
        grid.stations.push_back(c);
        break;
      case CellKind::Home:
        grid.homes.push_back(c);
        break;
      default:
        break;
    }
  }
}

std::vector<Cell> cells_nearest_first(const Grid& grid, Cell from, std::size_t limit) {
  std::vector<Cell> out{from};
  std::vector<char> seen(static_cast<std::size_t>(grid.size()), 0);
  seen[static_cast<std::size_t>(from)] = 1;
  std::array<Cell, 4> nb;
  for (std::size_t head = 0; head < out.size() && out.size() < limit; ++head) {
    const int k = grid.neighbors(out[head], nb);
    for (int i = 0; i < k && out.size() < limit; ++i) {
      const auto u = static_cast<std::size_t>(nb[static_cast<std::size_t>(i)]);
      if (seen[u]) continue;
      seen[u] = 1;
      out.push_back(nb[static_cast<std::size_t>(i)]);
    }
  }
  return out;
}

std::vector<std::string> grid_rows(const Grid& grid) {
  std::vector<std::string> rows(static_cast<std::size_t>(grid.height));
  for (int r = 0; r < grid.height; ++r)
    for (int k = 0; k < grid.width; ++k) rows[r] += static_cast<char>(grid.kind(grid.at(r, k)));
  return rows;
}

}  // namespace m2m
