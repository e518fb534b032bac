#include "alloc/m2m_greedy.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <limits>

#include "alloc/m2m_greedy_context.hpp"

namespace m2m {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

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