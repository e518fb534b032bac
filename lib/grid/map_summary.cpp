#include "grid/map_summary.hpp"

#include <algorithm>

#include "grid/map_io.hpp"

namespace m2m {
namespace {

std::string where(const Grid& g, Cell c) {
  return std::string(role_name(g.kind(c))) + " cell at row " + std::to_string(g.row(c)) + ", col " +
         std::to_string(g.col(c));
}

}  // namespace

std::string describe_map(const Grid& grid) {
  const auto count = [&](CellKind k) {
    return std::to_string(std::count(grid.cells.begin(), grid.cells.end(), k));
  };
  std::string out = "map: " + grid.name + "\n";
  out += "size: " + std::to_string(grid.height) + " x " + std::to_string(grid.width) + " (" +
         std::to_string(grid.size()) + " cells)\n";
  out += "cells: storage 'e' " + count(CellKind::Storage) + ", station 's' " +
         count(CellKind::Station) + ", home 'r' " + count(CellKind::Home) + ", free '.' " +
         count(CellKind::Free) + ", obstacle '@' " + count(CellKind::Obstacle) + "\n";
  out += "endpoints reachable from each other: ";
  const Cell bad = first_unreachable_endpoint(grid);
  if (bad == kNoCell) {
    out += "yes\n";
  } else {
    Cell first = 0;
    while (!grid.is_endpoint(first)) ++first;
    out += "no (" + where(grid, bad) + " cannot be reached from the " + where(grid, first) + ")\n";
  }
  return out + grid_text(grid);
}

std::string grid_text(const Grid& grid) {
  std::string out;
  out.reserve(static_cast<std::size_t>(grid.size() + grid.height));
  for (const auto& row : grid_rows(grid)) out.append(row).append("\n");
  return out;
}

}  // namespace m2m
