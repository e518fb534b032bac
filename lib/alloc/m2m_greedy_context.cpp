#include "alloc/m2m_greedy_context.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace m2m {

namespace {

// A slot's destination order is sorted lazily in chunks of at least this many (the head of the
// order is all that most repairs read).
constexpr std::size_t kFirstSortedChunk = 32;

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

}  // namespace

GreedyContext::Impl::~Impl() {
  auto& buffers = order_buffers();
  for (SlotOrder& o : orders)
    if (o.order.capacity() > 0) buffers.push_back(std::move(o.order));
}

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

}  // namespace m2m
