#pragma once
// Breadth-first search from a set of cells on the 4-neighbour grid (the metric of DistanceTable),
// reusable across searches: a stamp marks the cells of the current search, so a new search does
// not clear the grid-sized arrays.
#include <array>
#include <limits>
#include <vector>

#include "grid/grid.hpp"

namespace m2m {

class MultiSourceBfs {
 public:
  static constexpr int kUnreached = std::numeric_limits<int>::max();

  explicit MultiSourceBfs(const Grid& grid)
      : grid_(grid),
        seen_(static_cast<std::size_t>(grid.size()), 0),
        dist_(static_cast<std::size_t>(grid.size()), 0) {}

  // d(sources, c) for every cell c (kUnreached where no path exists).
  std::vector<int> all_distances(const std::vector<Cell>& sources);

  // Visits cells in order of distance from `sources`; `stop(c, d)` is asked at each visited
  // cell, and once it says true the search ends after the cells at that same distance.
  template <class Stop>
  void run(const std::vector<Cell>& sources, Stop stop) {
    start(sources);
    int cutoff = kUnreached;
    std::array<Cell, 4> nb;
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const Cell c = queue_[head];
      const int d = dist_[static_cast<std::size_t>(c)];
      if (d > cutoff) break;
      if (stop(c, d) && cutoff == kUnreached) cutoff = d;
      if (d >= cutoff) continue;
      const int n = grid_.neighbors(c, nb);
      for (int i = 0; i < n; ++i) visit(nb[static_cast<std::size_t>(i)], d + 1);
    }
  }

 private:
  void start(const std::vector<Cell>& sources);
  void visit(Cell c, int d) {
    const auto u = static_cast<std::size_t>(c);
    if (seen_[u] == stamp_) return;
    seen_[u] = stamp_;
    dist_[u] = d;
    queue_.push_back(c);
  }

  const Grid& grid_;
  std::vector<int> seen_;  // == stamp_: reached by the current search
  std::vector<int> dist_;
  std::vector<Cell> queue_;
  int stamp_ = 0;
};

}  // namespace m2m
