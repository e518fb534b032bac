#pragma once
// The budget of an anytime algorithm: it stops at whichever ends first, the iteration count or
// the wall-clock limit (DESIGN.md §2). An iteration budget with an unlimited clock makes a run
// reproducible; the paper gives every allocator 1 s of wall time per call.
#include <chrono>
#include <cstdint>
#include <limits>

namespace m2m {

struct Budget {
  std::int64_t iterations = std::numeric_limits<std::int64_t>::max();
  double time_limit_s = std::numeric_limits<double>::infinity();
};

// Measures elapsed wall time from construction.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// Tracks one budget: call `spend()` once per iteration, ask `exhausted()` before the next.
class BudgetTracker {
 public:
  explicit BudgetTracker(const Budget& budget) : budget_(budget) {}
  bool exhausted() const {
    return used_ >= budget_.iterations || clock_.seconds() >= budget_.time_limit_s;
  }
  void spend() { ++used_; }
  std::int64_t used() const { return used_; }
  double seconds() const { return clock_.seconds(); }

 private:
  Budget budget_;
  Stopwatch clock_;
  std::int64_t used_ = 0;
};

}  // namespace m2m
