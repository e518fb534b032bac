#include "sim/robot_starts.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace m2m {

namespace {

std::vector<Cell> free_cells(const Grid& grid) {
  std::vector<Cell> out;
  for (Cell c = 0; c < grid.size(); ++c)
    if (grid.kind(c) == CellKind::Free) out.push_back(c);
  return out;
}

// Appends `count` distinct cells of `pool` drawn uniformly (partial Fisher-Yates).
void draw(std::vector<Cell> pool, int count, Rng& rng, std::vector<Cell>& out) {
  for (int i = 0; i < count; ++i) {
    const auto j =
        static_cast<std::size_t>(uniform_int(rng, i, static_cast<std::int64_t>(pool.size()) - 1));
    std::swap(pool[static_cast<std::size_t>(i)], pool[j]);
    out.push_back(pool[static_cast<std::size_t>(i)]);
  }
}

}  // namespace

int robot_capacity(const Grid& grid) {
  return static_cast<int>(grid.homes.size() + free_cells(grid).size());
}

std::vector<Cell> draw_robot_starts(const Grid& grid, int count, Rng& rng) {
  const int homes = static_cast<int>(grid.homes.size());
  std::vector<Cell> out;
  out.reserve(static_cast<std::size_t>(count));
  draw(grid.homes, std::min(count, homes), rng, out);
  if (count <= homes) return out;
  std::vector<Cell> free = free_cells(grid);
  if (count - homes > static_cast<int>(free.size()))
    throw std::invalid_argument(std::to_string(count) + " robots do not fit the " +
                                std::to_string(homes) + " home cells and " +
                                std::to_string(free.size()) + " free travel cells of map '" +
                                grid.name + "'");
  draw(std::move(free), count - homes, rng, out);
  return out;
}

}  // namespace m2m
