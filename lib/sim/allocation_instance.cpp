#include "sim/allocation_instance.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "grid/layouts.hpp"
#include "sim/robot_starts.hpp"
#include "warehouse/task_stream.hpp"

namespace m2m {

AllocationProblem build_allocation_problem(const Grid& grid, const DistanceTable& dist,
                                           const Inventory& inventory, const SkuIndex* skus,
                                           const std::vector<RobotView>& robots,
                                           const std::vector<const Task*>& free_tasks,
                                           std::int64_t now, int beta) {
  AllocationProblem p;
  p.grid = &grid;
  p.dist = &dist;
  p.inventory = &inventory;
  p.skus = skus;
  p.now = now;
  p.beta = beta;
  p.robots = robots;
  // Free tasks hold no reservation but an inbound task's own origin, which lies in no shared
  // set (it holds an item, so it is no empty station); shared sets are the unreserved cells.
  std::map<std::pair<int, int>, int> shared;  // (kind, sku) -> set index
  auto set_of = [&](int kind, int sku, auto&& cells_fn) {
    const auto [it, fresh] = shared.try_emplace({kind, sku}, static_cast<int>(p.cell_sets.size()));
    if (fresh) p.cell_sets.push_back(cells_fn());
    return it->second;
  };
  for (const Task* t : free_tasks) {
    FreeTaskView v{t->id, t->type, t->sku, t->release_tick, 0, 0};
    if (t->type == TaskType::Inbound) {
      v.start_set = static_cast<int>(p.cell_sets.size());
      p.cell_sets.push_back(start_cells(*t, inventory));
      v.destination_set =
          set_of(0, 0, [&] { return inventory.unreserved(inventory.empty_storage()); });
    } else {
      v.start_set =
          set_of(1, t->sku, [&] { return inventory.unreserved(inventory.storage_with(t->sku)); });
      v.destination_set =
          set_of(2, 0, [&] { return inventory.unreserved(inventory.empty_stations()); });
    }
    p.tasks.push_back(v);
  }
  return p;
}

AllocationInstance make_allocation_instance(const std::string& map_spec, int robots, int tasks,
                                            double density, std::uint64_t seed, int beta) {
  AllocationInstance in;
  in.grid = std::make_unique<Grid>(load_map_spec(map_spec).grid);
  in.dist = std::make_unique<DistanceTable>(*in.grid);
  const TaskStreamParams params{tasks, tasks, 30};
  in.inventory = std::make_unique<Inventory>(*in.grid, params.skus);
  Rng rng(seed);
  fill_initial_inventory(*in.inventory, density, rng);
  in.skus = std::make_unique<SkuIndex>(*in.grid, params.skus);
  in.skus->rebuild(*in.inventory);
  TaskStream stream(params, in.inventory->fill_pct());
  OpenTasks open(params.skus);
  for (std::int64_t tick = 0; open.total < tasks && tick < 1000; ++tick) {
    auto batch = stream.release(tick, *in.inventory, open, rng);
    if (batch.empty()) break;
    in.tasks.insert(in.tasks.end(), batch.begin(), batch.end());
  }
  std::vector<RobotView> views;
  for (const Cell c : draw_robot_starts(*in.grid, robots, rng)) views.push_back({c, kNoTask, c, 0});
  std::vector<const Task*> free_tasks;
  for (const Task& t : in.tasks) free_tasks.push_back(&t);
  in.problem = build_allocation_problem(*in.grid, *in.dist, *in.inventory, in.skus.get(), views,
                                        free_tasks, 0, beta);
  return in;
}

}  // namespace m2m
