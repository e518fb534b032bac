#include "grid/multi_source_bfs.hpp"

namespace m2m {

void MultiSourceBfs::start(const std::vector<Cell>& sources) {
  ++stamp_;
  queue_.clear();
  for (const Cell s : sources) visit(s, 0);
}

std::vector<int> MultiSourceBfs::all_distances(const std::vector<Cell>& sources) {
  run(sources, [](Cell, int) { return false; });
  std::vector<int> out(static_cast<std::size_t>(grid_.size()), kUnreached);
  for (const Cell c : queue_) out[static_cast<std::size_t>(c)] = dist_[static_cast<std::size_t>(c)];
  return out;
}

}  // namespace m2m
