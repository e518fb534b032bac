#pragma once
// Test-only: watches a lifelong Simulation tick by tick through its public accessors and checks
// the invariants of issue #7 ("Invariants over long runs") against the rules of DESIGN.md §1-§2:
//  - inventory: every storage/station cell holds at most one item; the per-SKU lists, the empty
//    lists and the per-cell contents agree; the stock of every SKU is conserved (initial + inbound
//    delivered - outbound picked); station items are exactly the unpicked inbound tasks' items;
//  - reservations: a cell claimed by a task (its chosen start before the pick, its chosen
//    destination, an inbound item's station) is claimed by that task alone, and the inventory's
//    reservation record is exactly the set of claimed cells;
//  - tasks: picked before delivered, by the robot carrying them; completed once; ids never
//  reappear;
//  - robots: distinct cells, sequences of at most beta open tasks, `carrying` iff the committed
//    task is picked;
//  - metrics: released/completed counts agree with what was observed, zero collisions.
// check() returns "" or a description of the first broken invariant, so a test asserts once per
// tick (thousands of REQUIREs per tick would cost more than the simulation).
#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sim/simulation.hpp"
#include "warehouse/task.hpp"

namespace m2m::test {

class SimObserver {
 public:
  SimObserver(const Simulation& sim, int beta, int max_active)
      : sim_(sim), beta_(beta), max_active_(max_active) {
    const Inventory& inv = sim.inventory();
    for (int k = 0; k < inv.num_skus(); ++k) initial_.push_back(inv.stored(k));
    stored_in_.assign(initial_.size(), 0);
    picked_out_.assign(initial_.size(), 0);
    robots_ = sim.robots();
    tasks_ = sim.open_tasks();
    for (const auto& [id, t] : tasks_) max_id_ = std::max(max_id_, id);
    initial_tasks_ = static_cast<std::int64_t>(tasks_.size());
  }

  // Call after every Simulation::step().
  std::string check() {
    std::ostringstream err;
    check_inventory(err);
    if (err.str().empty()) check_robots(err);
    if (err.str().empty()) check_tasks(err);
    if (err.str().empty()) check_transitions(err);
    if (err.str().empty()) check_counts(err);
    robots_ = sim_.robots();
    tasks_ = sim_.open_tasks();
    fill_.push_back(sim_.inventory().fill_pct());
    return err.str().empty() ? "" : "tick " + std::to_string(sim_.tick()) + ": " + err.str();
  }

  // Storage fill in percent after each checked tick.
  const std::vector<double>& fill_history() const { return fill_; }

 private:
  static std::size_t u(int i) { return static_cast<std::size_t>(i); }

  // Cells, per-SKU lists and empty lists agree; each cell holds one item at most by construction
  // (Inventory stores one SKU per cell), so "two items" could only show as a cell listed twice.
  void check_inventory(std::ostringstream& err) const {
    const Inventory& inv = sim_.inventory();
    const Grid& g = inv.grid();
    std::vector<char> listed(u(g.size()), 0);
    int in_lists = 0;
    for (int k = 0; k < inv.num_skus(); ++k) {
      for (const Cell c : inv.storage_with(k)) {
        if (g.kind(c) != CellKind::Storage || inv.item(c) != k || listed[u(c)]++) {
          err << "cell " << c << " in SKU " << k << "'s list holds " << inv.item(c)
              << " or is listed twice";
          return;
        }
        ++in_lists;
      }
    }
    int stored = 0, on_stations = 0;
    for (Cell c = 0; c < g.size(); ++c) {
      const CellKind kind = g.kind(c);
      if (inv.holds_item(c) && kind != CellKind::Storage && kind != CellKind::Station) {
        err << "item on non-storage, non-station cell " << c;
        return;
      }
      stored += kind == CellKind::Storage && inv.holds_item(c);
      on_stations += kind == CellKind::Station && inv.holds_item(c);
    }
    if (stored != in_lists || stored != inv.stored_total()) {
      err << stored << " storage cells hold items, the SKU lists hold " << in_lists
          << ", stored_total() = " << inv.stored_total();
      return;
    }
    const auto check_empty = [&](const std::vector<Cell>& list, CellKind kind, std::size_t want) {
      for (const Cell c : list)
        if (g.kind(c) != kind || inv.holds_item(c) || listed[u(c)]++) {
          err << "cell " << c << " in an empty list is not an empty " << role_name(kind)
              << " cell, or listed twice";
          return;
        }
      if (list.size() != want) err << "empty " << role_name(kind) << " list has " << list.size();
    };
    check_empty(inv.empty_storage(), CellKind::Storage, g.storage.size() - u(stored));
    if (!err.str().empty()) return;
    check_empty(inv.empty_stations(), CellKind::Station, g.stations.size() - u(on_stations));
    if (!err.str().empty()) return;
    int waiting_inbound = 0;
    for (const auto& [id, t] : sim_.open_tasks())
      waiting_inbound += t.task.type == TaskType::Inbound && !t.picked;
    // Every station item is an unpicked inbound task's (outbound items leave at the station);
    // check_tasks() shows each such task's origin holds its item, so this makes it a bijection.
    if (on_stations != waiting_inbound)
      err << on_stations << " station items, " << waiting_inbound << " unpicked inbound tasks";
    const double fill = g.storage.empty() ? 0.0 : 100.0 * stored / double(g.storage.size());
    if (inv.fill_pct() != fill) err << "fill_pct() " << inv.fill_pct() << " != " << fill;
  }

  void check_robots(std::ostringstream& err) const {
    const auto& robots = sim_.robots();
    const auto& tasks = sim_.open_tasks();
    std::set<Cell> cells;
    for (std::size_t i = 0; i < robots.size(); ++i) {
      const RobotState& r = robots[i];
      if (!cells.insert(r.cell).second) {
        err << "two robots on cell " << r.cell;
        return;
      }
      if (r.home != robots_[i].home) err << "robot " << i << "'s home changed";
      if (static_cast<int>(r.sequence.size()) > beta_)
        err << "robot " << i << " holds " << r.sequence.size() << " tasks, beta " << beta_;
      for (std::size_t k = 0; k < r.sequence.size() && err.str().empty(); ++k) {
        const auto it = tasks.find(r.sequence[k]);
        if (it == tasks.end() || it->second.robot != static_cast<int>(i))
          err << "robot " << i << " holds task " << r.sequence[k] << " not open or not its";
        else if (k > 0 && it->second.picked)
          err << "robot " << i << " picked task " << r.sequence[k] << " behind its committed one";
      }
      if (!err.str().empty()) return;
      const bool front_picked = !r.sequence.empty() && tasks.at(r.sequence.front()).picked;
      if (r.carrying != front_picked)
        err << "robot " << i << " carrying=" << r.carrying
            << " but committed task picked=" << front_picked;
      if (!err.str().empty()) return;
    }
  }

  // Reservations, and every allocated task's cells still valid for it (DESIGN.md §1).
  void check_tasks(std::ostringstream& err) const {
    const Inventory& inv = sim_.inventory();
    const Grid& g = inv.grid();
    const auto& tasks = sim_.open_tasks();
    if (static_cast<int>(tasks.size()) > max_active_)
      err << tasks.size() << " open tasks, max_active " << max_active_;
    std::map<Cell, int> claimed;  // cell -> the one task that claims it
    const auto claim = [&](Cell c, int id, const char* what) {
      const auto [it, fresh] = claimed.emplace(c, id);
      if (!fresh)
        err << what << " cell " << c << " of task " << id << " also claimed by task " << it->second;
      else if (inv.reserved_by(c) != id)
        err << what << " cell " << c << " of task " << id << " is reserved by "
            << inv.reserved_by(c);
    };
    for (const auto& [id, t] : tasks) {
      if (!err.str().empty()) return;
      if (t.task.id != id) err << "task " << id << " records id " << t.task.id;
      const bool inbound = t.task.type == TaskType::Inbound;
      if (inbound && !t.picked) {
        if (g.kind(t.task.origin) != CellKind::Station || inv.item(t.task.origin) != t.task.sku)
          err << "inbound task " << id << "'s station " << t.task.origin << " lost its item";
        claim(t.task.origin, id, "inbound station");
      }
      if (t.robot < 0) {
        if (t.picked || t.start != kNoCell || t.destination != kNoCell)
          err << "unallocated task " << id << " is picked or has cells";
        continue;
      }
      if (t.robot >= static_cast<int>(sim_.robots().size())) err << "task " << id << " bad robot";
      if (!t.picked) {
        if (!is_valid_start(t.task, inv, t.start))
          err << "task " << id << "'s start " << t.start << " is not a valid start";
        if (!inbound)
          claim(t.start, id, "start");
        else if (t.start != t.task.origin)
          err << "inbound task " << id << " starts at " << t.start << ", not its station";
      }
      if (!is_valid_destination(t.task, inv, t.destination))
        err << "task " << id << "'s destination " << t.destination << " is not valid";
      claim(t.destination, id, "destination");
    }
    if (!err.str().empty()) return;
    for (Cell c = 0; c < g.size(); ++c)
      if (inv.reserved(c) && !claimed.count(c)) {
        err << "cell " << c << " reserved by task " << inv.reserved_by(c) << " which has no use "
            << "for it";
        return;
      }
  }

  // Picks and completions since the previous tick.
  void check_transitions(std::ostringstream& err) {
    const Inventory& inv = sim_.inventory();
    const auto& robots = sim_.robots();
    const auto& tasks = sim_.open_tasks();
    for (const auto& [id, t] : tasks) {
      const auto prev = tasks_.find(id);
      if (prev == tasks_.end()) {
        // Released this tick: ids come from one increasing counter, so never a completed one.
        if (id <= max_id_) err << "task id " << id << " reappeared";
        max_id_ = std::max(max_id_, id);
        ++released_;
      } else if (prev->second.picked && (!t.picked || t.robot != prev->second.robot)) {
        err << "picked task " << id << " was unpicked or changed robot";
      }
      if (t.picked && (prev == tasks_.end() || !prev->second.picked)) {
        ++picks_;
        if (t.task.type == TaskType::Outbound) ++picked_out_[u(t.task.sku)];
        const RobotState& r = robots[u(t.robot)];
        if (r.cell != t.start || inv.holds_item(t.start))
          err << "task " << id << " picked at " << t.start << " by robot " << t.robot
              << " standing on " << r.cell << ", or the item is still there";
      }
      if (!err.str().empty()) return;
    }
    for (const auto& [id, before] : tasks_) {
      if (tasks.count(id)) continue;
      ++completed_;
      if (!before.picked || before.robot < 0) {
        err << "task " << id << " completed without being picked";
        return;
      }
      const RobotState& was = robots_[u(before.robot)];
      const RobotState& now = robots[u(before.robot)];
      if (!was.carrying || was.sequence.empty() || was.sequence.front() != id || now.carrying) {
        err << "task " << id << " completed by robot " << before.robot
            << " which was not carrying it";
        return;
      }
      for (const int other : now.sequence)
        if (other == id) err << "completed task " << id << " still in robot's sequence";
      // The drop cell: the destination may have been exchanged this tick (deadlock breaking), so
      // it is the robot's cell, of the right kind, holding the item (inbound) or empty (outbound).
      if (before.task.type == TaskType::Inbound) {
        ++stored_in_[u(before.task.sku)];
        if (g_kind(now.cell) != CellKind::Storage || inv.item(now.cell) != before.task.sku)
          err << "inbound task " << id << " completed on " << now.cell << " without storing";
      } else if (g_kind(now.cell) != CellKind::Station || inv.holds_item(now.cell)) {
        err << "outbound task " << id << " completed on " << now.cell << ", not an empty station";
      }
      if (!err.str().empty()) return;
    }
  }

  void check_counts(std::ostringstream& err) const {
    const Inventory& inv = sim_.inventory();
    for (int k = 0; k < inv.num_skus(); ++k) {
      const int want = initial_[u(k)] + stored_in_[u(k)] - picked_out_[u(k)];
      if (inv.stored(k) != want) {
        err << "SKU " << k << ": " << inv.stored(k) << " stored, expected " << initial_[u(k)]
            << " + " << stored_in_[u(k)] << " - " << picked_out_[u(k)];
        return;
      }
    }
    // Every pick is either completed or still carried.
    std::int64_t carried = 0;
    for (const auto& [id, t] : sim_.open_tasks()) carried += t.picked;
    if (picks_ - completed_ != carried) {
      err << picks_ << " picks, " << completed_ << " completions, " << carried << " carried";
      return;
    }
    const RunMetrics& m = sim_.metrics();
    if (m.tasks_completed != completed_ || m.tasks_released != released_ + initial_tasks_ ||
        m.collisions != 0 || m.ticks != sim_.tick())
      err << "metrics: completed " << m.tasks_completed << " (seen " << completed_ << "), released "
          << m.tasks_released << " (seen " << released_ << "), collisions " << m.collisions
          << ", ticks " << m.ticks;
  }

  CellKind g_kind(Cell c) const { return sim_.inventory().grid().kind(c); }

  const Simulation& sim_;
  int beta_, max_active_;
  std::vector<int> initial_, stored_in_, picked_out_;
  std::vector<RobotState> robots_;   // at the previous check
  std::map<int, TaskRecord> tasks_;  // open tasks at the previous check
  int max_id_ = -1;
  std::int64_t initial_tasks_ = 0;  // open when the observer started (none at tick 0)
  std::int64_t released_ = 0, picks_ = 0, completed_ = 0;
  std::vector<double> fill_;
};

}  // namespace m2m::test
