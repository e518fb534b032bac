// The world model: inventory, live task sets, task stream (issue 2).
#include <algorithm>
#include <catch2/catch.hpp>
#include <deque>

#include "grid/layouts.hpp"
#include "grid_fixture.hpp"
#include "warehouse/inventory.hpp"
#include "warehouse/task.hpp"
#include "warehouse/task_stream.hpp"

using namespace m2m;

namespace {

// Storage e at row 0 (cells 0, 2, 4), stations s at row 2 (cells 10, 12), homes at row 1.
const std::vector<std::string> kSmall = {
    "e.e.e",
    "r.r.r",
    "s.s..",
};

}  // namespace

TEST_CASE("Live start and destination sets follow picks, drops and reservations", "[world]") {
  const Grid g = test::grid_from_rows(kSmall);
  REQUIRE(g.storage == std::vector<Cell>{0, 2, 4});
  REQUIRE(g.stations == std::vector<Cell>{10, 12});
  Inventory inv(g, 3);
  inv.place(0, 1);
  inv.place(4, 1);
  inv.place(2, 2);

  Task out1{1, TaskType::Outbound, 1, 0, kNoCell};
  Task out2{2, TaskType::Outbound, 1, 0, kNoCell};
  CHECK(start_cells(out1, inv) == std::vector<Cell>{0, 4});
  CHECK(destination_cells(out1, inv) == std::vector<Cell>{10, 12});

  // An inbound item arrives on station 12: it is the task's only start, and no longer an
  // outbound destination.
  inv.place(12, 0);
  inv.reserve(12, 3);
  Task in3{3, TaskType::Inbound, 0, 0, 12};
  CHECK(start_cells(in3, inv) == std::vector<Cell>{12});
  CHECK(destination_cells(in3, inv).empty());  // storage is full
  CHECK(destination_cells(out1, inv) == std::vector<Cell>{10});

  // Task 1 reserves cell 4 and station 10: task 2 sees neither; task 1 still sees both.
  inv.reserve(4, 1);
  inv.reserve(10, 1);
  CHECK(start_cells(out2, inv) == std::vector<Cell>{0});
  CHECK(destination_cells(out2, inv).empty());
  CHECK(start_cells(out1, inv) == std::vector<Cell>{0, 4});
  CHECK(is_valid_start(out1, inv, 4));
  CHECK_FALSE(is_valid_start(out2, inv, 4));
  CHECK_THROWS_AS(inv.reserve(4, 2), std::logic_error);

  // Task 1 picks at 4 and drops at 10 (the item leaves): cell 4 empties and frees up.
  CHECK(inv.take(4) == 1);
  inv.unreserve(4, 1);
  inv.unreserve(10, 1);
  CHECK(start_cells(out2, inv) == std::vector<Cell>{0});
  CHECK(destination_cells(in3, inv) == std::vector<Cell>{4});
  CHECK(destination_cells(out2, inv) == std::vector<Cell>{10});
  CHECK(inv.stored(1) == 1);
  CHECK(inv.stored_total() == 2);

  // Task 3 picks its item from station 12 and stores it at 4.
  CHECK(inv.take(12) == 0);
  inv.unreserve(12, 3);
  inv.place(4, 0);
  CHECK(inv.stored(0) == 1);
  CHECK(inv.fill_pct() == Approx(100.0));
  CHECK(destination_cells(out2, inv) == std::vector<Cell>{10, 12});
  CHECK_THROWS_AS(inv.place(4, 1), std::logic_error);
  CHECK_THROWS_AS(inv.take(10), std::logic_error);
}

TEST_CASE("Initial inventory fills ceil(rho * storage) cells", "[world]") {
  const Grid g = load_map_spec("restricted").grid;
  for (const double rho : {0.3, 0.6, 0.9}) {
    Inventory inv(g, 30);
    Rng rng(7);
    fill_initial_inventory(inv, rho, rng);
    CHECK(inv.stored_total() == static_cast<int>(std::ceil(rho * 350 - 1e-9)));
    CHECK(inv.empty_stations().size() == 150);
  }
}

TEST_CASE("Feedback rule of the task stream", "[world]") {
  TaskStream low({4, 120, 30}, 30.0), high({4, 120, 30}, 90.0);
  CHECK(low.inbound_probability(30.0) == Approx(0.5));
  CHECK(low.inbound_probability(29.9) == Approx(0.6));
  CHECK(low.inbound_probability(20.0) == Approx(0.85));
  CHECK(low.inbound_probability(40.0) == Approx(0.15));
  CHECK(high.inbound_probability(90.0) == Approx(0.5));
  CHECK(high.inbound_probability(86.0) == Approx(0.7));
  CHECK(high.inbound_probability(99.0) == Approx(0.15));
}

namespace {

struct Service {
  std::vector<int> released_in, released_out;
  double max_dev = 0;
};

// Releases tasks for `ticks` ticks and serves them in release order, up to `rate` per tick: an
// outbound task takes the lowest stored cell of its SKU to the lowest empty station (where the
// item leaves); an inbound task takes its item from its station to the lowest empty storage cell.
Service synthetic_service(double rho, int ticks, std::uint64_t seed,
                          std::vector<Task>* log = nullptr) {
  const Grid g = load_map_spec("restricted").grid;
  Inventory inv(g, 30);
  Rng rng(seed);
  fill_initial_inventory(inv, rho, rng);
  const double target = inv.fill_pct();
  TaskStream stream({4, 120, 30}, target);
  OpenTasks open(30);
  std::deque<Task> queue;
  Service s;
  for (int t = 0; t < ticks; ++t) {
    for (const Task& task : stream.release(t, inv, open, rng)) {
      queue.push_back(task);
      if (log) log->push_back(task);
    }
    for (int k = 0; k < 4 && !queue.empty(); ++k) {
      const Task task = queue.front();
      queue.pop_front();
      if (task.type == TaskType::Outbound) {
        const auto cells = start_cells(task, inv);
        REQUIRE_FALSE(cells.empty());
        inv.take(cells.front());
        --open.outbound_waiting[static_cast<std::size_t>(task.sku)];
      } else {
        inv.take(task.origin);
        inv.unreserve(task.origin, task.id);
        const auto dest = destination_cells(task, inv);
        REQUIRE_FALSE(dest.empty());
        inv.place(dest.front(), task.sku);
        --open.inbound_waiting;
      }
      --open.total;
    }
    if (t >= 100) s.max_dev = std::max(s.max_dev, std::abs(inv.fill_pct() - target));
  }
  return s;
}

}  // namespace

TEST_CASE("Storage fill stays within 5 points of its target over 20,000 ticks", "[world]") {
  for (const double rho : {0.3, 0.6, 0.9}) {
    INFO("density " << rho);
    const Service s = synthetic_service(rho, 20000, 11);
    CHECK(s.max_dev <= 5.0);
  }
}

TEST_CASE("The same seed gives the same task stream", "[world]") {
  std::vector<Task> a, b, c;
  synthetic_service(0.3, 500, 5, &a);
  synthetic_service(0.3, 500, 5, &b);
  synthetic_service(0.3, 500, 6, &c);
  REQUIRE(a.size() == b.size());
  bool same_as_other_seed = a.size() == c.size();
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].id == b[i].id);
    CHECK(a[i].type == b[i].type);
    CHECK(a[i].sku == b[i].sku);
    CHECK(a[i].release_tick == b[i].release_tick);
    CHECK(a[i].origin == b[i].origin);
    if (i < c.size()) same_as_other_seed &= a[i].sku == c[i].sku && a[i].type == c[i].type;
  }
  CHECK_FALSE(same_as_other_seed);
}
