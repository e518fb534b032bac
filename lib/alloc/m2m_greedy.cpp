#include "alloc/m2m_greedy.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace m2m {

namespace {

// A slot's destination order is sorted lazily in chunks of at least this many (the head of the
// order is all that most repairs read).
constexpr std::size_t kFirstSortedChunk = 32;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Candidate {
  double cost;
  Cell q;
  int d;  // d(p, q), whose w_b multiple `cost` is in exact mode
};

bool lex_less(const Candidate& a, const Candidate& b) {
  return a.cost < b.cost || (a.cost == b.cost && a.q < b.q);
}

// Slot order buffers are recycled between the allocation calls of a thread: a fresh buffer per
// slot and call was page-faulted in anew each time (A_initial on 61x100 at M = N = 100: 17.9 ms a
// call, 28% of it in page faults, perf).
std::vector<std::vector<Candidate>>& order_buffers() {
  thread_local std::vector<std::vector<Candidate>> buffers;
  return buffers;
}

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

}  // namespace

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

  ~Impl() {
    auto& buffers = order_buffers();
    for (SlotOrder& o : orders)
      if (o.order.capacity() > 0) buffers.push_back(std::move(o.order));
  }
};

const Candidate* GreedyContext::Impl::destination(int slot, std::size_t k,
                                                  const CostModel& model) const {
  SlotOrder& o = orders[static_cast<std::size_t>(slot)];
  if (!o.built && bucket_orders) bucket_order(slot, model);
  if (!o.built) {
    const Slot& info = slots[static_cast<std::size_t>(slot)];
    const DestClass& dc = classes[static_cast<std::size_t>(info.dclass)];
    const std::vector<Cell>& cells = *dc.cells;
    auto& buffers = order_buffers();
    if (!buffers.empty()) {
      o.order = std::move(buffers.back());
      buffers.pop_back();
      o.order.clear();
    }
    o.order.reserve(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const Cell q = cells[i];
      if (q == info.p) continue;
      const int d = model.d(q, info.p);
      o.order.push_back({model.service_from(d, info.start_term + dc.term[i]), q, d});
    }
    o.built = true;
  }
  if (k >= o.order.size()) return nullptr;
  if (k >= o.sorted) {
    // The sorted prefix holds the least elements, so sorting the least of the rest extends it.
    const std::size_t upto =
        std::min(o.order.size(), std::max({2 * o.sorted, kFirstSortedChunk, k + 1}));
    const auto first = o.order.begin() + static_cast<std::ptrdiff_t>(o.sorted);
    std::partial_sort(first, o.order.begin() + static_cast<std::ptrdiff_t>(upto), o.order.end(),
                      lex_less);
    o.sorted = upto;
  }
  return &o.order[k];
}

void GreedyContext::Impl::bucket_order(int slot, const CostModel& model) const {
  SlotOrder& o = orders[static_cast<std::size_t>(slot)];
  const Slot& info = slots[static_cast<std::size_t>(slot)];
  const DestClass& dc = classes[static_cast<std::size_t>(info.dclass)];
  const std::vector<Cell>& cells = *dc.cells;
  thread_local std::vector<std::uint16_t> dist;
  thread_local std::vector<std::uint32_t> count;
  dist.resize(cells.size());
  const RowReader d_to_p(*model.problem().dist, info.p);
  // Keys: d for reachable cells, one past the largest reachable d for unreachable ones
  // (kUnreachable, the largest distance of all), none for q = p.
  int top = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const int d = d_to_p(cells[i], dc.dense[i]);
    dist[i] = static_cast<std::uint16_t>(d);
    if (d != DistanceTable::kUnreachable) top = std::max(top, d);
  }
  const auto key = [&](std::uint16_t d) {
    return d == DistanceTable::kUnreachable ? static_cast<std::size_t>(top) + 1 : std::size_t{d};
  };
  count.assign(static_cast<std::size_t>(top) + 3, 0);
  const auto self = std::lower_bound(cells.begin(), cells.end(), info.p);
  const std::size_t skip = self != cells.end() && *self == info.p
                               ? static_cast<std::size_t>(self - cells.begin())
                               : cells.size();
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (i != skip) ++count[key(dist[i]) + 1];
  for (std::size_t k = 1; k < count.size(); ++k) count[k] += count[k - 1];
  auto& buffers = order_buffers();
  if (!buffers.empty()) {
    o.order = std::move(buffers.back());
    buffers.pop_back();
  }
  o.order.resize(cells.size() - (skip < cells.size() ? 1 : 0));
  // Stable: within one distance, cells stay in increasing order.
  for (std::size_t i = 0; i < cells.size(); ++i)
    if (i != skip)
      o.order[count[key(dist[i])]++] = {model.service_from(dist[i], info.start_term), cells[i],
                                        dist[i]};
  o.sorted = o.order.size();
  o.built = true;
}

const std::uint16_t* GreedyContext::Impl::distances_from_sequence_end(
    const CostModel& model) const {
  if (dist0_built) return dist0.data();
  const auto& robots = model.problem().robots;
  const std::size_t n_starts = starts.size();
  dist0.resize(robots.size() * n_starts);
  // One distance row per start cell, read at the robots' cells in increasing order: d(end, p) is
  // row p at end (= d(p, end), the grid is undirected), so the reads of a row walk forward
  // through it instead of missing the cache once per (robot, start) as robot-major reads do.
  std::vector<int> by_cell(robots.size());
  for (std::size_t m = 0; m < robots.size(); ++m) by_cell[m] = static_cast<int>(m);
  std::sort(by_cell.begin(), by_cell.end(), [&](int a, int b) {
    return robots[static_cast<std::size_t>(a)].sequence_end <
           robots[static_cast<std::size_t>(b)].sequence_end;
  });
  const DistanceTable& table = *model.problem().dist;
  std::vector<std::int32_t> dense(robots.size());
  for (std::size_t m = 0; m < robots.size(); ++m)
    dense[m] = table.dense_index(robots[m].sequence_end);
  for (std::size_t i = 0; i < n_starts; ++i) {
    const RowReader d_to_start(table, starts[i]);
    for (const int m : by_cell) {
      const auto mm = static_cast<std::size_t>(m);
      dist0[mm * n_starts + i] =
          static_cast<std::uint16_t>(d_to_start(robots[mm].sequence_end, dense[mm]));
    }
  }
  dist0_built = true;
  return dist0.data();
}

const GreedyContext::Impl::NearRobot* GreedyContext::Impl::nearest_robots(
    std::size_t pidx, const CostModel& model) const {
  NearRobot* top = near.data() + pidx * near_size;
  if (near_built[pidx]) return top;
  const auto& robots = model.problem().robots;
  const DistanceTable& table = *model.problem().dist;
  if (robots_by_cell.empty()) {
    // Rows read at the robots' cells in increasing order (see distances_from_sequence_end).
    robots_by_cell.resize(robots.size());
    for (std::size_t m = 0; m < robots.size(); ++m) robots_by_cell[m] = static_cast<int>(m);
    std::sort(robots_by_cell.begin(), robots_by_cell.end(), [&](int a, int b) {
      return robots[static_cast<std::size_t>(a)].sequence_end <
             robots[static_cast<std::size_t>(b)].sequence_end;
    });
    robots_dense.resize(robots.size());
    for (std::size_t m = 0; m < robots.size(); ++m)
      robots_dense[m] = table.dense_index(robots[m].sequence_end);
  }
  const auto less = [](const NearRobot& a, const NearRobot& b) {
    return a.d < b.d || (a.d == b.d && a.m < b.m);
  };
  const RowReader d_to_start(table, starts[pidx]);
  std::size_t size = 0;
  for (const int m : robots_by_cell) {
    const auto mm = static_cast<std::size_t>(m);
    const NearRobot e{d_to_start(robots[mm].sequence_end, robots_dense[mm]), m};
    if (size == near_size && !less(e, top[size - 1])) continue;
    std::size_t at = size < near_size ? size++ : size - 1;
    for (; at > 0 && less(e, top[at - 1]); --at) top[at] = top[at - 1];
    top[at] = e;
  }
  near_built[pidx] = 1;
  return top;
}

GreedyContext::GreedyContext(const CostModel& model)
    : model_(&model), impl_(std::make_unique<Impl>()) {
  const AllocationProblem& problem = model.problem();
  Impl& c = *impl_;
  Cell max_cell = 0;
  for (const auto& set : problem.cell_sets)
    if (!set.empty()) max_cell = std::max(max_cell, set.back());
  for (const auto& r : problem.robots) max_cell = std::max({max_cell, r.cell, r.sequence_end});
  c.grid_size = problem.grid ? std::max(problem.grid->size(), max_cell + 1) : max_cell + 1;

  const std::size_t n_tasks = problem.tasks.size();
  std::vector<int> pidx_of(static_cast<std::size_t>(c.grid_size), -1);
  for (std::size_t n = 0; n < n_tasks; ++n) {
    const FreeTaskView& t = problem.tasks[n];
    if (problem.cell_sets[static_cast<std::size_t>(t.destination_set)].empty()) continue;
    for (const Cell p : problem.cell_sets[static_cast<std::size_t>(t.start_set)])
      pidx_of[static_cast<std::size_t>(p)] = 0;
  }
  for (Cell p = 0; p < c.grid_size; ++p)
    if (pidx_of[static_cast<std::size_t>(p)] == 0) {
      pidx_of[static_cast<std::size_t>(p)] = static_cast<int>(c.starts.size());
      c.starts.push_back(p);
    }
  c.slots_at.resize(c.starts.size());
  c.set_starts.resize(problem.cell_sets.size());
  for (const Cell p : c.starts) c.start_dense.push_back(problem.dist->dense_index(p));
  const CostWeights& w = model.weights();
  c.bucket_orders = !w.use_sku && w.w_b > 0 && std::isnormal(w.w_b) &&
                    std::isfinite(w.w_b * DistanceTable::kUnreachable) && std::isfinite(w.w_s);
  int exponent = 0;
  const double mantissa = std::frexp(w.w_b, &exponent);
  c.exact = c.bucket_orders && std::ldexp(mantissa, 36) == std::floor(std::ldexp(mantissa, 36)) &&
            std::isfinite(w.w_b * (1 << 18));

  const bool sku = model.weights().use_sku;
  std::unordered_map<std::int64_t, int> class_of, slot_of;
  for (std::size_t n = 0; n < n_tasks; ++n) {
    const FreeTaskView& t = problem.tasks[n];
    const auto& starts = problem.cell_sets[static_cast<std::size_t>(t.start_set)];
    const auto& dests = problem.cell_sets[static_cast<std::size_t>(t.destination_set)];
    if (starts.empty() || dests.empty()) continue;
    // The SKU terms depend on the task's type and SKU; plain costs only on the set.
    const std::int64_t key =
        sku ? (std::int64_t{t.destination_set} * 2 + (t.type == TaskType::Inbound)) * 1000003 +
                  t.sku + 1
            : std::int64_t{t.destination_set};
    const auto [it, fresh] = class_of.try_emplace(key, static_cast<int>(c.classes.size()));
    if (fresh) {
      Impl::DestClass dc;
      dc.cells = &dests;
      dc.term.resize(dests.size(), 0);
      for (const Cell q : dests) dc.dense.push_back(problem.dist->dense_index(q));
      if (sku)
        for (std::size_t i = 0; i < dests.size(); ++i)
          dc.term[i] = model.destination_term(static_cast<int>(n), dests[i]);
      c.classes.push_back(std::move(dc));
    }
    const int dclass = it->second;
    c.allocatable.push_back(static_cast<int>(n));
    auto& set_starts = c.set_starts[static_cast<std::size_t>(t.start_set)];
    const bool first_of_set = set_starts.empty();
    for (const Cell p : starts) {
      const int pidx = pidx_of[static_cast<std::size_t>(p)];
      const std::int64_t skey = std::int64_t{dclass} * (c.grid_size + 1) + p;
      const auto [sit, sfresh] = slot_of.try_emplace(skey, static_cast<int>(c.slots.size()));
      if (sfresh) c.slots.push_back({dclass, p, pidx, model.start_term(static_cast<int>(n), p)});
      auto& at = c.slots_at[static_cast<std::size_t>(pidx)];
      auto st = std::find_if(at.begin(), at.end(),
                             [&](const Impl::SlotTasks& x) { return x.slot == sit->second; });
      if (st == at.end()) {
        at.push_back({sit->second, c.slot_task_lists++, {}});
        st = at.end() - 1;
      }
      st->tasks.push_back(static_cast<int>(n));
      if (first_of_set) set_starts.push_back(pidx);
    }
  }
  c.orders.resize(c.slots.size());
  if (c.exact) {
    c.near_size = std::min(Impl::kNearRobots, problem.robots.size());
    c.near.resize(c.starts.size() * c.near_size);
    c.near_built.assign(c.starts.size(), 0);
  }
}

GreedyContext::~GreedyContext() = default;

namespace {

// Exact mode's approach rows (moved robots x start cells) are recycled between the greedy runs
// of a thread: a fresh buffer per repair was page-faulted in anew each time.
std::vector<std::uint16_t>& approach_buffer() {
  thread_local std::vector<std::uint16_t> buffer;
  return buffer;
}

// One greedy run over a partial plan.
class GreedyRun {
 public:
  GreedyRun(const GreedyContext& context, Plan& plan)
      : model_(context.model()),
        problem_(model_.problem()),
        c_(context.impl()),
        plan_(plan),
        used_(static_cast<std::size_t>(c_.grid_size), 0),
        done_(problem_.tasks.size(), 0),
        robots_(problem_.robots.size()),
        exact_(c_.exact) {
    plan_.steps.resize(problem_.robots.size());
    for (std::size_t m = 0; m < robots_.size(); ++m) {
      robots_[m].end = plan_end(problem_, plan_, m);
      robots_[m].count = static_cast<int>(plan_.steps[m].size()) +
                         (problem_.robots[m].committed_task != kNoTask ? 1 : 0);
      for (const Step& s : plan_.steps[m]) {
        done_[static_cast<std::size_t>(s.task)] = 1;
        used_[static_cast<std::size_t>(s.start)] = 1;
        used_[static_cast<std::size_t>(s.destination)] = 1;
      }
    }
  }

  void run() {
    bool any = false;
    for (const int n : c_.allocatable) any = any || !done_[static_cast<std::size_t>(n)];
    if (!any) return;
    // Only the start cells and slots of open tasks take part (a repair has few open tasks).
    // Local start indices follow increasing cells, as the tie-breaking needs.
    // Tasks of one start set share its cells (outbound tasks of one SKU): one visit per set.
    local_.assign(c_.starts.size(), -1);
    std::vector<char> slot_on(c_.slots.size(), 0), set_on(problem_.cell_sets.size(), 0);
    for (const int n : c_.allocatable) {
      if (done_[static_cast<std::size_t>(n)]) continue;
      const auto set =
          static_cast<std::size_t>(problem_.tasks[static_cast<std::size_t>(n)].start_set);
      if (set_on[set]) continue;
      set_on[set] = 1;
      for (const int pidx : c_.set_starts[set])
        if (local_[static_cast<std::size_t>(pidx)] < 0) {
          local_[static_cast<std::size_t>(pidx)] = 0;
          active_.push_back(pidx);
        }
    }
    std::sort(active_.begin(), active_.end());
    cursor_.assign(static_cast<std::size_t>(c_.slot_task_lists), 0);
    for (std::size_t i = 0; i < active_.size(); ++i) {
      local_[static_cast<std::size_t>(active_[i])] = static_cast<int>(i);
      for (const auto& st : c_.slots_at[static_cast<std::size_t>(active_[i])])
        if (open_task(st) >= 0 && !slot_on[static_cast<std::size_t>(st.slot)]) {
          slot_on[static_cast<std::size_t>(st.slot)] = 1;
          active_slots_.push_back(st.slot);
        }
    }
    slots_.resize(c_.slots.size());
    for (const int k : active_slots_) refresh_slot(k);
    best_cost_.resize(static_cast<Eigen::Index>(active_.size()));
    best_task_.resize(active_.size());
    best_slot_.resize(active_.size());
    best_distance_.resize(active_.size());
    for (std::size_t i = 0; i < active_.size(); ++i) refresh_start(static_cast<int>(i));
    compact_starts();
    if (exact_) {
      run_by_start();
      return;
    }
    // Robots still at their sequence end read d from the context; the others get a C_AS
    // column of their own, filled from the distance table.
    dist0_ = c_.distances_from_sequence_end(model_);
    column_of_.assign(robots_.size(), -1);
    columns_used_ = 0;
    for (std::size_t m = 0; m < robots_.size(); ++m) {
      if (robots_[m].count >= problem_.beta) continue;
      if (robots_[m].end != problem_.robots[m].sequence_end) fill_column(static_cast<int>(m));
      queue(static_cast<int>(m));
    }
    std::make_heap(global_.begin(), global_.end(), after);
    while (!global_.empty()) {
      std::pop_heap(global_.begin(), global_.end(), after);
      const Key k = global_.back();
      global_.pop_back();
      Robot& r = robots_[static_cast<std::size_t>(k.m)];
      if (k.stamp != r.stamp) continue;
      if (done_[static_cast<std::size_t>(k.n)] || used_[static_cast<std::size_t>(k.p)] ||
          used_[static_cast<std::size_t>(k.q)]) {
        requeue(k.m);  // a stale lower bound: recompute
        continue;
      }
      commit(k);
    }
  }

 private:
  struct Key {
    double cost;
    int m, n;
    Cell p, q;
    std::uint32_t stamp;
  };
  struct Robot {
    Cell end = kNoCell;
    int count = 0;
    std::uint32_t stamp = 0;
    int row = -1;  // exact mode: its approach row (approach_row), or -1
  };
  struct SlotState {
    std::uint32_t head = 0;  // position in the slot's destination order
    bool valid = false;      // the destination at head is unused
    Candidate best{};        // the destination at head, when valid
  };

  // "a after b" in (cost, m, n, p, q) order: the heap's comparator, so the top is the minimum.
  static bool after(const Key& a, const Key& b) {
    if (a.cost != b.cost) return a.cost > b.cost;
    if (a.m != b.m) return a.m > b.m;
    if (a.n != b.n) return a.n > b.n;
    if (a.p != b.p) return a.p > b.p;
    return a.q > b.q;
  }

  bool used(Cell c) const { return used_[static_cast<std::size_t>(c)]; }

  // Drops the start cells without any (task, destination) left, and slots that cannot give
  // one: cells are only ever masked during a run, so they never get one back, and every robot's
  // scan skips them. (A repair keeps every unallocated task open; on warehouse-20-40-10-2-1
  // most are outbound tasks without a free station, thousands of start cells.) Order is kept,
  // so local indices still follow increasing cells.
  void compact_starts() {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < active_.size(); ++i) {
      const auto pidx = static_cast<std::size_t>(active_[i]);
      if (best_cost_[static_cast<Eigen::Index>(i)] == kInf) {
        local_[pidx] = -1;
        continue;
      }
      active_[kept] = active_[i];
      best_cost_[static_cast<Eigen::Index>(kept)] = best_cost_[static_cast<Eigen::Index>(i)];
      best_task_[kept] = best_task_[i];
      best_slot_[kept] = best_slot_[i];
      best_distance_[kept] = best_distance_[i];
      local_[pidx] = static_cast<int>(kept);
      ++kept;
    }
    active_.resize(kept);
    best_cost_.conservativeResize(static_cast<Eigen::Index>(kept));
    best_task_.resize(kept);
    best_slot_.resize(kept);
    best_distance_.resize(kept);
    std::erase_if(active_slots_, [&](int slot) {
      return !slots_[static_cast<std::size_t>(slot)].valid ||
             local_[static_cast<std::size_t>(c_.slots[static_cast<std::size_t>(slot)].pidx)] < 0;
    });
  }

  // Moves a slot's head to its cheapest unused destination by (service cost, q).
  void refresh_slot(int slot) {
    SlotState& s = slots_[static_cast<std::size_t>(slot)];
    for (;; ++s.head) {
      const Candidate* c = c_.destination(slot, s.head, model_);
      if (c == nullptr) {
        s.valid = false;
        return;
      }
      if (!used(c->q)) {
        s.valid = true;
        s.best = *c;
        return;
      }
    }
  }

  // Start cell i: the least (service cost, task) over the open tasks that may start there.
  void refresh_start(int i) {
    const auto ii = static_cast<std::size_t>(i);
    best_cost_[i] = kInf;
    best_task_[ii] = -1;
    best_distance_[ii] = kNoDistance;
    const auto pidx = static_cast<std::size_t>(active_[ii]);
    if (used(c_.starts[pidx])) return;
    for (const auto& st : c_.slots_at[pidx]) {
      const SlotState& s = slots_[static_cast<std::size_t>(st.slot)];
      if (!s.valid) continue;
      const int n = open_task(st);
      if (n < 0) continue;
      if (s.best.cost < best_cost_[i] || (s.best.cost == best_cost_[i] && n < best_task_[ii])) {
        best_cost_[i] = s.best.cost;
        best_task_[ii] = n;
        best_slot_[ii] = st.slot;
        best_distance_[ii] = s.best.d;
      }
    }
  }

  // The first task of `st` not done, or -1. Tasks are only ever done during a run, so the
  // list's cursor only moves forward.
  int open_task(const GreedyContext::Impl::SlotTasks& st) {
    int& k = cursor_[static_cast<std::size_t>(st.id)];
    const auto size = static_cast<int>(st.tasks.size());
    while (k < size && done_[static_cast<std::size_t>(st.tasks[static_cast<std::size_t>(k)])]) ++k;
    return k < size ? st.tasks[static_cast<std::size_t>(k)] : -1;
  }

  // C_AS[:, m] from robot m's sequence end (which is not its RobotView::sequence_end).
  void fill_column(int m) {
    const Cell end = robots_[static_cast<std::size_t>(m)].end;
    int& k = column_of_[static_cast<std::size_t>(m)];
    if (k < 0) {
      k = columns_used_++;
      if (columns_.size() < static_cast<std::size_t>(columns_used_)) columns_.emplace_back();
    }
    std::vector<double>& col = columns_[static_cast<std::size_t>(k)];
    col.resize(active_.size());
    const RowReader d_to_end(*problem_.dist, end);
    for (std::size_t i = 0; i < active_.size(); ++i) {
      const auto pidx = static_cast<std::size_t>(active_[i]);
      col[i] = model_.approach_from(d_to_end(c_.starts[pidx], c_.start_dense[pidx]));
    }
  }

  // ---- Exact mode: the greedy by start cell.
  // Per start cell i its owner, the robot not yet full that reaches it first, least (d, m): the
  // nearest eligible entry of the context's nearest_robots among robots still at their sequence
  // end, or a robot that moved, through its approach row. The cheapest (robot, start) pair of
  // start i is then (owner, i), since every robot pays the same service cost there, and the
  // greedy's choice is the least (d_owner + service distance, owner, task, i) over the start
  // cells: one pass. After a commit only the committing robot changes: starts it owned look for
  // a new owner, the others compare it once. A start that loses its task or cell needs no robot
  // work at all. The robot-major heap rescanned every start cell for each robot whose key went
  // stale: at 1,000 robots one commit to the only free station staled ~200 keys of ~500 starts.

  // Robot m's distances from its sequence end (after it moved) to the run's start cells.
  void fill_approach_row(int m) {
    Robot& r = robots_[static_cast<std::size_t>(m)];
    if (r.row < 0) {
      if (free_rows_.empty()) {
        r.row = rows_used_++;
        approach_rows_.resize(static_cast<std::size_t>(rows_used_) * active_.size());
      } else {
        r.row = free_rows_.back();
        free_rows_.pop_back();
      }
    }
    std::uint16_t* row = approach_rows_.data() + static_cast<std::size_t>(r.row) * active_.size();
    const RowReader d_to_end(*problem_.dist, r.end);
    for (std::size_t i = 0; i < active_.size(); ++i) {
      const auto pidx = static_cast<std::size_t>(active_[i]);
      row[i] = static_cast<std::uint16_t>(d_to_end(c_.starts[pidx], c_.start_dense[pidx]));
    }
  }
  const std::uint16_t* row_of(int m) const {
    return approach_rows_.data() +
           static_cast<std::size_t>(robots_[static_cast<std::size_t>(m)].row) * active_.size();
  }
  bool eligible(std::size_t m) const { return robots_[m].count < problem_.beta; }
  bool at_sequence_end(std::size_t m) const {
    return robots_[m].end == problem_.robots[m].sequence_end;
  }

  // The owner of start i from scratch.
  void find_owner(std::size_t i) {
    std::int32_t d = kNoDistance;
    int owner = -1;
    const auto pidx = static_cast<std::size_t>(active_[i]);
    // No robot left at its sequence end (typical of LNS repairs with few robots): only the
    // moved ones can own a start.
    bool found = idle_ == 0;
    const GreedyContext::Impl::NearRobot* near = found ? nullptr : c_.nearest_robots(pidx, model_);
    for (std::size_t j = 0; j < c_.near_size && !found; ++j) {
      const auto m = static_cast<std::size_t>(near[j].m);
      if (eligible(m) && at_sequence_end(m)) {
        d = near[j].d;
        owner = near[j].m;
        found = true;
      }
    }
    if (!found && c_.near_size < robots_.size()) {
      // Every listed robot moved or is full: the others, from the distance table.
      for (std::size_t m = 0; m < robots_.size(); ++m) {
        if (!eligible(m) || !at_sequence_end(m)) continue;
        const int dm = model_.d(problem_.robots[m].sequence_end, c_.starts[pidx]);
        if (dm < d) {
          d = dm;
          owner = static_cast<int>(m);
        }
      }
    }
    for (const int m : moved_) {
      const std::int32_t dm = row_of(m)[i];
      if (dm < d || (dm == d && m < owner)) {
        d = dm;
        owner = m;
      }
    }
    owner_[i] = owner;
    owner_d_[i] = d;
  }

  void run_by_start() {
    rows_used_ = 0;
    free_rows_.clear();
    moved_.clear();
    idle_ = 0;
    for (std::size_t m = 0; m < robots_.size(); ++m) {
      if (!eligible(m)) continue;
      if (at_sequence_end(m)) {
        ++idle_;
      } else {
        fill_approach_row(static_cast<int>(m));
        moved_.push_back(static_cast<int>(m));
      }
    }
    const std::size_t n = active_.size();
    owner_.resize(n);
    owner_d_.resize(n);
    for (std::size_t i = 0; i < n; ++i) find_owner(i);
    for (;;) {
      std::int32_t least = kNoDistance;
      for (std::size_t i = 0; i < n; ++i) least = std::min(least, owner_d_[i] + best_distance_[i]);
      if (least >= kNoDistance) return;
      std::size_t bi = n;
      for (std::size_t i = 0; i < n; ++i) {
        if (owner_d_[i] + best_distance_[i] != least) continue;
        if (bi == n || owner_[i] < owner_[bi] ||
            (owner_[i] == owner_[bi] && best_task_[i] < best_task_[bi]))
          bi = i;
      }
      const int m = owner_[bi];
      mask({0.0, m, best_task_[bi], c_.starts[static_cast<std::size_t>(active_[bi])],
            slots_[static_cast<std::size_t>(best_slot_[bi])].best.q, 0});
      // The robot moved to q, or is full: its row, then every start's owner.
      Robot& r = robots_[static_cast<std::size_t>(m)];
      const auto mm = static_cast<std::size_t>(m);
      idle_ -= eligible(mm) && at_sequence_end(mm);
      r.end = plan_.steps[mm].back().destination;
      ++r.count;
      idle_ += eligible(mm) && at_sequence_end(mm);
      const bool was_moved = r.row >= 0;
      const bool in = eligible(static_cast<std::size_t>(m));
      if (in) fill_approach_row(m);
      if (in && !was_moved) moved_.push_back(m);
      if (!in && was_moved) {
        std::erase(moved_, m);
        free_rows_.push_back(r.row);
        r.row = -1;
      }
      for (std::size_t i = 0; i < n; ++i) {
        if (owner_[i] == m) {
          find_owner(i);
        } else if (in) {
          const std::int32_t dm = row_of(m)[i];
          if (dm < owner_d_[i] || (dm == owner_d_[i] && m < owner_[i])) {
            owner_[i] = m;
            owner_d_[i] = dm;
          }
        }
      }
    }
  }

  // Pushes robot m's best quadruple, the lexicographically least (cost, n, p) over start
  // cells, unheaped; false if it has none. One pass over the start cells (ties: lower n, then
  // lower p, i.e. the first).
  bool queue(int m) {
    Robot& r = robots_[static_cast<std::size_t>(m)];
    ++r.stamp;
    const std::size_t n = active_.size();
    if (n == 0) return false;
    double best = kInf;
    std::size_t bi = 0;
    const double* best_cost = best_cost_.data();
    auto consider = [&](std::size_t i, double total) {
      if (total < best || (total == best && best_task_[i] < best_task_[bi])) {
        best = total;
        bi = i;
      }
    };
    const int k = column_of_[static_cast<std::size_t>(m)];
    if (k >= 0) {
      const double* col = columns_[static_cast<std::size_t>(k)].data();
      for (std::size_t i = 0; i < n; ++i) consider(i, col[i] + best_cost[i]);
    } else {
      const std::uint16_t* d0 = dist0_ + static_cast<std::size_t>(m) * c_.starts.size();
      for (std::size_t i = 0; i < n; ++i)
        consider(i, model_.approach_from(d0[static_cast<std::size_t>(active_[i])]) + best_cost[i]);
    }
    if (best == kInf) return false;
    const SlotState& s = slots_[static_cast<std::size_t>(best_slot_[bi])];
    global_.push_back({best, m, best_task_[bi], c_.starts[static_cast<std::size_t>(active_[bi])],
                       s.best.q, r.stamp});
    return true;
  }

  void requeue(int m) {
    if (queue(m)) std::push_heap(global_.begin(), global_.end(), after);
  }

  void commit(const Key& k) {
    mask(k);
    Robot& r = robots_[static_cast<std::size_t>(k.m)];
    r.end = k.q;
    ++r.count;
    if (r.count >= problem_.beta) {
      ++r.stamp;
      return;
    }
    fill_column(k.m);
    requeue(k.m);
  }

  // Appends (n, p, q) to robot m's sequence, masks n, p and q, and updates the start cells
  // and slots they touch.
  void mask(const Key& k) {
    plan_.steps[static_cast<std::size_t>(k.m)].push_back({k.n, k.p, k.q});
    done_[static_cast<std::size_t>(k.n)] = 1;
    used_[static_cast<std::size_t>(k.p)] = 1;
    used_[static_cast<std::size_t>(k.q)] = 1;
    // Only start cells that lost a task, a cell, or a slot destination change their best.
    dirty_.clear();
    for (const int pidx : c_.set_starts[static_cast<std::size_t>(
             problem_.tasks[static_cast<std::size_t>(k.n)].start_set)])
      dirty_.push_back(local_[static_cast<std::size_t>(pidx)]);
    for (const int slot : active_slots_) {
      SlotState& st = slots_[static_cast<std::size_t>(slot)];
      if (st.valid && used(st.best.q)) {
        refresh_slot(slot);
        dirty_.push_back(
            local_[static_cast<std::size_t>(c_.slots[static_cast<std::size_t>(slot)].pidx)]);
      }
    }
    // k.q may itself be a start cell of some open task.
    const auto q_at = std::lower_bound(c_.starts.begin(), c_.starts.end(), k.q);
    if (q_at != c_.starts.end() && *q_at == k.q) {
      const int i = local_[static_cast<std::size_t>(q_at - c_.starts.begin())];
      if (i >= 0) dirty_.push_back(i);
    }
    for (const int i : dirty_)
      if (i >= 0) refresh_start(i);
  }

  const CostModel& model_;
  const AllocationProblem& problem_;
  const GreedyContext::Impl& c_;
  Plan& plan_;
  std::vector<char> used_, done_;
  std::vector<SlotState> slots_;
  std::vector<Robot> robots_;
  Eigen::ArrayXd best_cost_;  // per start cell
  std::vector<int> best_task_, best_slot_;
  // Exact mode: the service distance of best_cost_ (kNoDistance for +inf), and per robot its
  // approach row (approach_row); best_cost_ stays the double the heap's keys are made from.
  static constexpr std::int32_t kNoDistance = std::int32_t{1} << 29;
  const bool exact_;
  std::vector<std::int32_t> best_distance_;
  std::vector<int> owner_;             // per start: its owner robot, or -1
  std::vector<std::int32_t> owner_d_;  // per start: the owner's distance, or kNoDistance
  std::vector<int> moved_;             // robots not full and away from their sequence end
  std::vector<int> free_rows_;         // approach rows of robots that became full
  int rows_used_ = 0;
  int idle_ = 0;  // robots not full and still at their sequence end
  std::vector<std::uint16_t>& approach_rows_ = approach_buffer();
  const std::uint16_t* dist0_ = nullptr;      // the context's d from sequence ends
  std::vector<int> column_of_;                // per robot: its C_AS column, or -1 (use dist0_)
  std::vector<std::vector<double>> columns_;  // C_AS columns of robots that moved, per start
  int columns_used_ = 0;
  std::vector<int> dirty_;
  std::vector<int> cursor_;        // per SlotTasks list: its first task that may be open
  std::vector<int> local_;         // start index -> local index among active_, or -1
  std::vector<int> active_;        // start indices of open tasks, ascending
  std::vector<int> active_slots_;  // slots of open tasks
  std::vector<Key> global_;
};

}  // namespace

void greedy_fill(const GreedyContext& context, Plan& plan) { GreedyRun(context, plan).run(); }

Plan initial_plan(const GreedyContext& context) {
  Plan plan;
  greedy_fill(context, plan);
  return plan;
}

Allocation initial_allocation(const AllocationProblem& problem, const CostWeights& weights) {
  const CostModel model(problem, weights);
  const GreedyContext context(model);
  return to_allocation(problem, initial_plan(context));
}

}  // namespace m2m
