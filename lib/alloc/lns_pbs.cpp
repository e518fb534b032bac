#include "alloc/lns_pbs.hpp"

#include <algorithm>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <utility>

#include "alloc/linear_assignment.hpp"

namespace m2m {

namespace {

constexpr std::int64_t kNoCost = std::numeric_limits<std::int64_t>::max();

// Flowtime of robot `robot`'s sequence with task `extra` inserted before position `at` (no
// insertion when extra < 0).
std::int64_t flowtime_with(const OneToOneProblem& problem, int robot,
                           const std::vector<int>& sequence, int extra, std::size_t at) {
  const DistanceTable& dist = *problem.dist;
  const OneToOneRobot& r = problem.robots[static_cast<std::size_t>(robot)];
  std::int64_t t = r.ready_tick, sum = 0;
  Cell cell = r.cell;
  auto serve = [&](int k) {
    const OneToOneTask& task = problem.tasks[static_cast<std::size_t>(k)];
    t += dist(cell, task.start) + dist(task.start, task.destination);
    sum += t - task.release_tick;
    cell = task.destination;
  };
  for (std::size_t i = 0; i < sequence.size(); ++i) {
    if (extra >= 0 && i == at) serve(extra);
    serve(sequence[i]);
  }
  if (extra >= 0 && at == sequence.size()) serve(extra);
  return sum;
}

struct Insertion {
  int task = -1;
  int robot = -1;
};

// Regret-2 insertion; returns (task, robot) in insertion order.
std::vector<Insertion> regret_insertion(const OneToOneProblem& problem, Sequences& sequences,
                                        std::vector<int> pending) {
  const int robots = static_cast<int>(problem.robots.size());
  std::vector<std::int64_t> base(static_cast<std::size_t>(robots));
  for (int r = 0; r < robots; ++r)
    base[static_cast<std::size_t>(r)] =
        sequence_flowtime(problem, r, sequences[static_cast<std::size_t>(r)]);
  std::vector<Insertion> done;
  while (!pending.empty()) {
    std::size_t pick = pending.size();
    std::int64_t pick_regret = -1;
    int pick_robot = -1;
    std::size_t pick_pos = 0;
    for (std::size_t n = 0; n < pending.size(); ++n) {
      std::int64_t best = kNoCost, second = kNoCost;
      int best_robot = -1;
      std::size_t best_pos = 0;
      for (int r = 0; r < robots; ++r) {
        const auto& seq = sequences[static_cast<std::size_t>(r)];
        if (static_cast<int>(seq.size()) >= problem.robots[static_cast<std::size_t>(r)].capacity)
          continue;
        for (std::size_t p = 0; p <= seq.size(); ++p) {
          const std::int64_t cost =
              flowtime_with(problem, r, seq, pending[n], p) - base[static_cast<std::size_t>(r)];
          if (cost < best) {
            second = best;
            best = cost;
            best_robot = r;
            best_pos = p;
          } else if (cost < second) {
            second = cost;
          }
        }
      }
      if (best_robot < 0) continue;  // no room anywhere
      // A task with a single position left has an unbounded regret: it goes first.
      const std::int64_t regret = second == kNoCost ? kNoCost : second - best;
      if (regret > pick_regret) {
        pick = n;
        pick_regret = regret;
        pick_robot = best_robot;
        pick_pos = best_pos;
      }
    }
    if (pick == pending.size()) break;  // nothing fits any more
    auto& seq = sequences[static_cast<std::size_t>(pick_robot)];
    seq.insert(seq.begin() + static_cast<std::ptrdiff_t>(pick_pos), pending[pick]);
    base[static_cast<std::size_t>(pick_robot)] = sequence_flowtime(problem, pick_robot, seq);
    done.push_back({pending[pick], pick_robot});
    pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(pick));
  }
  return done;
}

}  // namespace

std::int64_t sequence_flowtime(const OneToOneProblem& problem, int robot,
                               const std::vector<int>& sequence) {
  return flowtime_with(problem, robot, sequence, -1, 0);
}

std::int64_t flowtime(const OneToOneProblem& problem, const Sequences& sequences) {
  std::int64_t sum = 0;
  for (std::size_t r = 0; r < sequences.size(); ++r)
    sum += sequence_flowtime(problem, static_cast<int>(r), sequences[r]);
  return sum;
}

Sequences hungarian_rounds(const OneToOneProblem& problem) {
  const DistanceTable& dist = *problem.dist;
  const std::size_t robots = problem.robots.size();
  Sequences sequences(robots);
  std::vector<std::int64_t> finish(robots);
  std::vector<Cell> last(robots);
  for (std::size_t r = 0; r < robots; ++r) {
    finish[r] = problem.robots[r].ready_tick;
    last[r] = problem.robots[r].cell;
  }
  std::vector<int> remaining(problem.tasks.size());
  std::iota(remaining.begin(), remaining.end(), 0);
  // Pairs with an unreachable pickup cost this much and are never taken; a finite penalty keeps
  // every round's assignment complete.
  const double unreachable = 1e12;
  std::int64_t origin = std::numeric_limits<std::int64_t>::max();
  for (const auto& r : problem.robots) origin = std::min(origin, r.ready_tick);
  while (!remaining.empty()) {
    std::vector<int> rows;
    for (std::size_t r = 0; r < robots; ++r)
      if (static_cast<int>(sequences[r].size()) < problem.robots[r].capacity)
        rows.push_back(static_cast<int>(r));
    if (rows.empty()) break;
    Eigen::MatrixXd cost(static_cast<Eigen::Index>(rows.size()),
                         static_cast<Eigen::Index>(remaining.size()));
    for (std::size_t j = 0; j < remaining.size(); ++j) {
      const OneToOneTask& task = problem.tasks[static_cast<std::size_t>(remaining[j])];
      const int leg = dist(task.start, task.destination);
      for (std::size_t i = 0; i < rows.size(); ++i) {
        const std::size_t r = static_cast<std::size_t>(rows[i]);
        const int to_start = dist(last[r], task.start);
        cost(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
            to_start == DistanceTable::kUnreachable || leg == DistanceTable::kUnreachable
                ? unreachable
                : static_cast<double>(finish[r] - origin + to_start + leg);
      }
    }
    const auto assignment = solve_linear_assignment(cost);
    if (!assignment) break;  // cannot happen: every entry is finite
    std::vector<char> taken(remaining.size(), 0);
    bool progress = false;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const int j = assignment->column_of_row[i];
      if (j < 0 || cost(static_cast<Eigen::Index>(i), j) >= unreachable) continue;
      const std::size_t r = static_cast<std::size_t>(rows[i]);
      const OneToOneTask& task =
          problem.tasks[static_cast<std::size_t>(remaining[static_cast<std::size_t>(j)])];
      finish[r] += dist(last[r], task.start) + dist(task.start, task.destination);
      last[r] = task.destination;
      sequences[r].push_back(remaining[static_cast<std::size_t>(j)]);
      taken[static_cast<std::size_t>(j)] = 1;
      progress = true;
    }
    if (!progress) break;
    std::vector<int> left;
    for (std::size_t j = 0; j < remaining.size(); ++j)
      if (!taken[j]) left.push_back(remaining[j]);
    remaining = std::move(left);
  }
  return sequences;
}

std::vector<int> regret_insert(const OneToOneProblem& problem, Sequences& sequences,
                               std::vector<int> tasks) {
  std::vector<int> order;
  for (const Insertion& ins : regret_insertion(problem, sequences, std::move(tasks)))
    order.push_back(ins.task);
  return order;
}

LnsResult improve_lns_pbs(const OneToOneProblem& problem, Sequences initial, int remove,
                          const Budget& budget, Rng& rng) {
  BudgetTracker tracker(budget);
  const DistanceTable& dist = *problem.dist;
  LnsResult out;
  out.sequences = std::move(initial);
  Sequences& cur = out.sequences;
  const std::size_t robots = cur.size();
  std::vector<std::int64_t> robot_flow(robots);
  for (std::size_t r = 0; r < robots; ++r)
    robot_flow[r] = sequence_flowtime(problem, static_cast<int>(r), cur[r]);
  out.flowtime = std::accumulate(robot_flow.begin(), robot_flow.end(), std::int64_t{0});

  std::vector<int> placed;
  for (const auto& seq : cur) placed.insert(placed.end(), seq.begin(), seq.end());
  std::sort(placed.begin(), placed.end());
  const std::size_t n_remove =
      std::min(placed.size(), static_cast<std::size_t>(std::max(remove, 0)));
  if (n_remove == 0) {
    out.seconds = tracker.seconds();
    return out;
  }

  const std::size_t tasks = problem.tasks.size();
  std::vector<std::int64_t> pickup(tasks), delivery(tasks);
  std::vector<int> robot_of(tasks, -1);
  std::vector<std::pair<std::int64_t, int>> related;
  std::vector<int> removed;
  std::vector<int> touched;
  std::vector<std::vector<int>> saved;
  while (!tracker.exhausted()) {
    tracker.spend();
    // Estimated pickup and delivery ticks along the current sequences.
    for (std::size_t r = 0; r < robots; ++r) {
      std::int64_t t = problem.robots[r].ready_tick;
      Cell cell = problem.robots[r].cell;
      for (const int k : cur[r]) {
        const OneToOneTask& task = problem.tasks[static_cast<std::size_t>(k)];
        t += dist(cell, task.start);
        pickup[static_cast<std::size_t>(k)] = t;
        t += dist(task.start, task.destination);
        delivery[static_cast<std::size_t>(k)] = t;
        robot_of[static_cast<std::size_t>(k)] = static_cast<int>(r);
        cell = task.destination;
      }
    }
    // Shaw removal: the seed and its n_remove - 1 most related tasks (ties: lower index).
    const int seed = placed[static_cast<std::size_t>(
        uniform_int(rng, 0, static_cast<std::int64_t>(placed.size()) - 1))];
    const OneToOneTask& s = problem.tasks[static_cast<std::size_t>(seed)];
    related.clear();
    for (const int k : placed) {
      if (k == seed) continue;
      const OneToOneTask& t = problem.tasks[static_cast<std::size_t>(k)];
      const std::int64_t relatedness = 9 * std::int64_t{dist(t.destination, s.destination)} +
                                       dist(t.start, s.start) +
                                       3 * (std::abs(pickup[static_cast<std::size_t>(k)] -
                                                     pickup[static_cast<std::size_t>(seed)]) +
                                            std::abs(delivery[static_cast<std::size_t>(k)] -
                                                     delivery[static_cast<std::size_t>(seed)]));
      related.push_back({relatedness, k});
    }
    const auto mid = related.begin() + static_cast<std::ptrdiff_t>(n_remove - 1);
    std::partial_sort(related.begin(), mid, related.end());
    removed.assign(1, seed);
    for (auto it = related.begin(); it != mid; ++it) removed.push_back(it->second);

    // Remove, remembering the old sequences of every robot that changes.
    touched.clear();
    saved.clear();
    auto touch = [&](int r) {
      if (std::find(touched.begin(), touched.end(), r) != touched.end()) return;
      touched.push_back(r);
      saved.push_back(cur[static_cast<std::size_t>(r)]);
    };
    for (const int k : removed) {
      const int r = robot_of[static_cast<std::size_t>(k)];
      touch(r);
      auto& seq = cur[static_cast<std::size_t>(r)];
      seq.erase(std::find(seq.begin(), seq.end(), k));
    }
    // Re-insert; the flowtime changes only on the robots that lost or gained a task.
    const auto inserted = regret_insertion(problem, cur, removed);
    std::int64_t candidate = out.flowtime;
    std::vector<int> changed = touched;
    for (const Insertion& ins : inserted)
      if (std::find(changed.begin(), changed.end(), ins.robot) == changed.end())
        changed.push_back(ins.robot);
    std::vector<std::int64_t> new_flow(changed.size());
    for (std::size_t c = 0; c < changed.size(); ++c) {
      const std::size_t r = static_cast<std::size_t>(changed[c]);
      new_flow[c] = sequence_flowtime(problem, changed[c], cur[r]);
      candidate += new_flow[c] - robot_flow[r];
    }
    if (inserted.size() == removed.size() && candidate < out.flowtime) {
      out.flowtime = candidate;
      for (std::size_t c = 0; c < changed.size(); ++c)
        robot_flow[static_cast<std::size_t>(changed[c])] = new_flow[c];
    } else {
      // Undo: robots that lost tasks get their saved sequences; robots that only gained one drop
      // what was inserted.
      for (std::size_t c = 0; c < touched.size(); ++c)
        cur[static_cast<std::size_t>(touched[c])] = saved[c];
      for (const Insertion& ins : inserted) {
        if (std::find(touched.begin(), touched.end(), ins.robot) != touched.end()) continue;
        auto& seq = cur[static_cast<std::size_t>(ins.robot)];
        seq.erase(std::find(seq.begin(), seq.end(), ins.task));
      }
    }
  }
  out.iterations = tracker.used();
  out.seconds = tracker.seconds();
  return out;
}

Allocation allocate_lns_pbs(const AllocationProblem& problem, const LnsPbsParams& params,
                            const Budget& budget, Rng& rng, KeptPairs* kept) {
  const Stopwatch clock;
  OneToOneProblem one = convert_one_to_one(problem, params.conversion, kept);
  // The configured beta applies where it is below the problem's.
  const int cut = std::max(0, problem.beta - params.beta);
  for (auto& r : one.robots) r.capacity = std::max(0, r.capacity - cut);
  LnsResult result = improve_lns_pbs(one, hungarian_rounds(one), params.remove, budget, rng);
  Allocation out = to_allocation(one, result.sequences);
  out.iterations = result.iterations;
  out.seconds = clock.seconds();
  return out;
}

}  // namespace m2m
