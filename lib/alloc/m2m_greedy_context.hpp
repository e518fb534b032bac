#pragma once
// The internals of GreedyContext (alloc/m2m_greedy.hpp), shared by the two halves of the greedy:
// the robot-independent context built once per allocation call (m2m_greedy_context.cpp: slot
// destination orders, start slots, the robots' distances) and the greedy runs that read it
// (m2m_greedy.cpp: A_initial and every LNS repair). Private to lib/alloc.
#include <cstdint>
#include <vector>

#include "alloc/m2m_greedy.hpp"

namespace m2m {

// One destination q of a slot, with its service cost from the slot's start p.
struct Candidate {
  double cost;
  Cell q;
  int d;  // d(p, q), whose w_b multiple `cost` is in exact mode
};

// d(from, to) for one `to` and many `from`: one pinned row read at the cells' dense indices
// (DistanceTable::pinned_row), or the table's lookup when the row is not pinned.
class RowReader {
 public:
  RowReader(const DistanceTable& dist, Cell to) : dist_(dist), to_(to), row_(dist.pinned_row(to)) {}
  int operator()(Cell from, std::int32_t dense_from) const {
    return row_ ? row_[static_cast<std::size_t>(dense_from)] : dist_(from, to_);
  }

 private:
  const DistanceTable& dist_;
  Cell to_;
  const std::uint16_t* row_;
};

struct GreedyContext::Impl {
  struct DestClass {
    const std::vector<Cell>* cells = nullptr;
    std::vector<int> term;            // destination_term per cell of `cells`
    std::vector<std::int32_t> dense;  // DistanceTable::dense_index per cell of `cells`
  };
  struct Slot {
    int dclass = 0;
    Cell p = kNoCell;
    int pidx = 0;
    int start_term = 0;
  };
  // The open tasks of one slot at one start cell, ascending: the first one not done is the
  // slot's task there (all of them pay the same service cost). `id` numbers these lists.
  struct SlotTasks {
    int slot;
    int id;
    std::vector<int> tasks;
  };
  // A slot's destinations (q != p) by (service cost, q), computed on first use and sorted only as
  // far as read. Shared by A_initial and every LNS repair of one allocation call, so a repair
  // walks a sorted list instead of rescanning the destination set (the rescans were ~70% of an
  // m2m run's greedy time, perf on restricted 60%).
  struct SlotOrder {
    bool built = false;
    std::size_t sorted = 0;
    std::vector<Candidate> order;
  };
  // The k-th destination of `slot` in order, or nullptr past the end.
  const Candidate* destination(int slot, std::size_t k, const CostModel& model) const;
  // Builds a slot's order completely by a counting sort on the distance d(q, p) (see
  // bucket_orders).
  void bucket_order(int slot, const CostModel& model) const;
  // Plain M2M with w_b > 0: the service cost is w_b * d(p, q), strictly increasing in the small
  // integer d, so (cost, q) order is (d, q) order and a counting sort over d (cells visited in
  // increasing order) builds it in two passes instead of a comparison sort (the sort was 38% of
  // A_initial at M = N = 150 on 27x50, callgrind). With SKU terms, or w_b = 0, the comparison
  // sort stays.
  bool bucket_orders = false;
  // Exact mode, bucket_orders with w_b = an integer times a power of two, at most 36 bits wide:
  // then every cost is w_b times an integer distance sum below 2^17, exact in double, and the
  // greedy compares those sums as integers (true for the paper's w_b = 1).
  bool exact = false;
  int grid_size = 0;
  std::vector<DestClass> classes;
  std::vector<Slot> slots;
  std::vector<Cell> starts;                      // distinct start cells, ascending (pidx order)
  std::vector<std::int32_t> start_dense;         // per pidx, DistanceTable::dense_index
  std::vector<std::vector<SlotTasks>> slots_at;  // per pidx
  int slot_task_lists = 0;                       // SlotTasks::id < this
  std::vector<std::vector<int>> set_starts;      // per cell set (of start cells), its pidx
  std::vector<int> allocatable;                  // tasks with both sets non-empty
  // Lazily filled caches: a context serves one allocation call on one thread.
  mutable std::vector<SlotOrder> orders;  // per slot
  // Outside exact mode: d(sequence_end of robot m, start pidx) at [m * starts.size() + pidx],
  // built on first use: a robot whose plan is empty approaches from there in A_initial and in
  // every repair of the LNS.
  // 16-bit distances, not costs: a repair scans them for every robot, and at 1,000 robots and
  // 3,300 start cells doubles were 26 MB read per repair (memory-bound); the cost is formed from
  // the distance by the same expression as everywhere else.
  const std::uint16_t* distances_from_sequence_end(const CostModel& model) const;
  mutable std::vector<std::uint16_t> dist0;
  mutable bool dist0_built = false;
  // Exact mode, instead of dist0: per start pidx, the kNearRobots robots nearest to it from
  // their RobotView::sequence_end, by (d, m), at [pidx * near_size, (pidx + 1) * near_size),
  // built when a run first needs that start (one distance row per start, as dist0; only the
  // starts that stay in some run's scans: at tick 0 of warehouse-20-40-10-2-1, 242 of 7,000+).
  // A robot still at its sequence end approaches p from there; the nearest of them not yet full
  // is the first eligible entry.
  struct NearRobot {
    std::int32_t d;
    int m;
  };
  static constexpr std::size_t kNearRobots = 16;
  const NearRobot* nearest_robots(std::size_t pidx, const CostModel& model) const;
  mutable std::vector<NearRobot> near;
  mutable std::vector<char> near_built;            // per pidx
  mutable std::vector<int> robots_by_cell;         // robots by sequence end, for row-order reads
  mutable std::vector<std::int32_t> robots_dense;  // DistanceTable::dense_index of those ends
  std::size_t near_size = 0;

  ~Impl();  // returns the slot orders' buffers to the thread's pool
};

}  // namespace m2m
