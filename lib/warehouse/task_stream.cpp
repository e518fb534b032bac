#include "warehouse/task_stream.hpp"

#include <algorithm>
#include <cmath>

namespace m2m {

void fill_initial_inventory(Inventory& inventory, double density, Rng& rng) {
  std::vector<Cell> cells = inventory.grid().storage;
  const auto count = static_cast<std::size_t>(
      std::min<double>(static_cast<double>(cells.size()),
                       std::ceil(density * static_cast<double>(cells.size()) - 1e-9)));
  // Partial Fisher-Yates: the first `count` cells are a uniform sample.
  for (std::size_t i = 0; i < count; ++i) {
    const auto j = static_cast<std::size_t>(uniform_int(
        rng, static_cast<std::int64_t>(i), static_cast<std::int64_t>(cells.size()) - 1));
    std::swap(cells[i], cells[j]);
    inventory.place(cells[i], static_cast<int>(uniform_int(rng, 0, inventory.num_skus() - 1)));
  }
}

TaskStream::TaskStream(const TaskStreamParams& params, double initial_fill_pct)
    : params_(params), pct0_(initial_fill_pct) {}

double TaskStream::inbound_probability(double fill_pct) const {
  const double k = pct0_ <= 50.0 ? 1.0 : 0.05;
  return std::clamp(0.5 + k * (pct0_ - fill_pct), 0.15, 0.85);
}

std::vector<Task> TaskStream::release(std::int64_t tick, Inventory& inventory, OpenTasks& open,
                                      Rng& rng) {
  std::vector<Task> released;
  const int skus = inventory.num_skus();
  for (int i = 0; i < params_.release_per_tick && open.total < params_.max_active; ++i) {
    // Stations an inbound item could be put on, and SKUs an outbound task could serve.
    std::vector<Cell> stations;
    for (const Cell c : inventory.empty_stations())
      if (!inventory.reserved(c)) stations.push_back(c);
    std::sort(stations.begin(), stations.end());  // the lists are unordered; draws must not be
    const int unstorable =
        open.inbound_waiting + 1 - static_cast<int>(inventory.empty_storage().size());
    const bool inbound_ok = !stations.empty() && unstorable < params_.max_active;
    std::vector<int> outbound_skus;
    for (int k = 0; k < skus; ++k)
      if (inventory.stored(k) > open.outbound_waiting[static_cast<std::size_t>(k)])
        outbound_skus.push_back(k);
    const bool outbound_ok = !outbound_skus.empty();
    if (!inbound_ok && !outbound_ok) break;

    bool inbound = uniform_real(rng) < inbound_probability(inventory.fill_pct());
    if (inbound && !inbound_ok) inbound = false;
    if (!inbound && !outbound_ok) inbound = true;

    Task task;
    task.id = next_id_++;
    task.release_tick = tick;
    if (inbound) {
      task.type = TaskType::Inbound;
      task.sku = static_cast<int>(uniform_int(rng, 0, skus - 1));
      task.origin = stations[static_cast<std::size_t>(
          uniform_int(rng, 0, static_cast<std::int64_t>(stations.size()) - 1))];
      inventory.place(task.origin, task.sku);
      inventory.reserve(task.origin, task.id);
      ++open.inbound_waiting;
    } else {
      task.type = TaskType::Outbound;
      task.sku = outbound_skus[static_cast<std::size_t>(
          uniform_int(rng, 0, static_cast<std::int64_t>(outbound_skus.size()) - 1))];
      ++open.outbound_waiting[static_cast<std::size_t>(task.sku)];
    }
    ++open.total;
    released.push_back(task);
  }
  return released;
}

}  // namespace m2m
