#pragma once
// The open list shared by the low-level searches (space_time_astar.hpp, sipp.hpp): a binary
// min-heap of node ids ordered by f, then fewer soft conflicts, then larger g (deeper first),
// the three packed into one 64-bit key so that a comparison is one integer compare.
#include <algorithm>
#include <cstdint>
#include <vector>

namespace m2m {

class SearchHeap {
 public:
  void clear() { items_.clear(); }
  bool empty() const { return items_.empty(); }
  void push(int f, int conflicts, int g, int node) {
    constexpr std::uint64_t kField = (std::uint64_t{1} << 21) - 1;
    const std::uint64_t order =
        (static_cast<std::uint64_t>(f) << 42) |
        (std::min<std::uint64_t>(static_cast<std::uint64_t>(conflicts), kField) << 21) |
        (kField - std::min<std::uint64_t>(static_cast<std::uint64_t>(g), kField));
    items_.push_back({order, node});
    std::push_heap(items_.begin(), items_.end(), greater);
  }
  int pop() {
    std::pop_heap(items_.begin(), items_.end(), greater);
    const int n = items_.back().node;
    items_.pop_back();
    return n;
  }

 private:
  struct Item {
    std::uint64_t order;
    int node;
  };
  static bool greater(const Item& a, const Item& b) { return a.order > b.order; }
  std::vector<Item> items_;
};

}  // namespace m2m
