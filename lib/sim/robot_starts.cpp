#include "sim/robot_starts.hpp"

#include <stdexcept>
#include <string>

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
  if (count > robot_capacity(grid))
    throw std::invalid_argument(std::to_string(count) + " robots do not fit the " +
                                std::to_string(homes) + " home cells and " +
                                std::to_string(robot_capacity(grid) - homes) +
                                " free travel cells of map '" + grid.name + "'");
  std::vector<Cell> out;
  out.reserve(static_cast<std::size_t>(count));
  draw(grid.homes, std::min(count, homes), rng, out);
  if (count > homes) draw(free_cells(grid), count - homes, rng, out);
  return out;
}

}  // namespace m2m
