#include "mapf/ecbs.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <set>
#include <tuple>
#include <utility>

#include "mapf/corridor_reasoning.hpp"
#include "mapf/dead_end_aisles.hpp"
#include "mapf/dependency_graph.hpp"
#include "mapf/ecbs_constraint.hpp"
#include "mapf/focal_space_time_search.hpp"
#include "mapf/plan_validation.hpp"
#include "mapf/rectangle_reasoning.hpp"
#include "mapf/reservation_table.hpp"

namespace m2m {

namespace {

using Constraint = EcbsConstraint;

struct Conflict {
  enum class Kind { kVertex, kEdge, kTarget };
  Kind kind = Kind::kVertex;
  int a = -1, b = -1;   // kTarget: a rests at its goal, b enters it
  Cell u = -1, v = -1;  // kVertex/kTarget: the cell is u; kEdge: a moves u -> v, b moves v -> u
  int t = 0;            // kEdge: the move is t -> t+1
};

// A robot's path replanned in a node, with the robot's lower bound under the node's constraints.
struct Replanned {
  int agent = -1;
  Path path;
  int lb = 0;
};

// A constraint-tree node stores only what it changed: one new constraint and the paths it made
// replan (one robot's, or for kFinishBy every robot that used the goal too late; the root
// stores every path, in EcbsSearch::root_).
struct CtNode {
  int parent = -1;
  Constraint constraint;  // agent < 0 at the root
  std::vector<Replanned> replanned;
  long long cost = 0;
  // sum_lb: the sum of the robots' lower bounds; lb: the node's lower bound, at least sum_lb and
  // the parent's lb (every plan of the node is one of the parent's), raised by the high-level
  // heuristic (EcbsOptions::heuristic) once h_done.
  long long sum_lb = 0, lb = 0;
  bool h_done = false;
  int conflicts = 0;  // conflicting robot pairs
};

// Adds the work counts of an earlier search of the same round to `result` (windowed fallback).
void add_search_counts(PlanResult& result, const PlanResult& earlier) {
  result.nodes += earlier.nodes;
  result.low_level_calls += earlier.low_level_calls;
  result.seconds += earlier.seconds;
}

// The root's paths: one low-level path per robot against the earlier robots' paths, without
// constraints, so the same in full-horizon and windowed mode (the windowed fallback reuses them).
struct RootPaths {
  std::vector<Path> paths;
  std::vector<int> lbs;
  bool complete = false;  // every robot has a path
};

Cell at_time(const Path& p, int t) {
  return p[static_cast<std::size_t>(std::min<int>(t, static_cast<int>(p.size()) - 1))];
}

class EcbsSearch {
 public:
  EcbsSearch(const PlanningProblem& problem, const Budget& budget, const EcbsOptions& options,
             const RootPaths* reuse = nullptr)
      : reuse_(reuse),
        problem_(problem),
        budget_(budget),
        w_(options.w),
        flex_(options.flex),
        target_(options.target_reasoning),
        // Full horizon only: the corridor argument needs collision-freedom at every time
        // (mapf/corridor_reasoning.hpp).
        corridor_(options.corridor_reasoning && options.window <= 0),
        // Full horizon only: "y must have entered before x" holds for plans that are
        // collision-free at every time.
        aisle_(options.aisle_reasoning && options.window <= 0),
        // Full horizon only: the crossing argument needs collision-freedom inside the rectangle.
        rectangle_(options.rectangle_reasoning && options.window <= 0),
        // Full horizon only, like corridor reasoning: the two-robot searches solve the
        // full-horizon pair problem, which bounds no windowed plan's cost.
        heuristic_(options.window <= 0 ? options.heuristic : HighLevelHeuristic::kNone),
        n_(static_cast<int>(problem.starts.size())),
        window_(options.window > 0 ? options.window : std::numeric_limits<int>::max()),
        low_(*problem.grid, *problem.dist, options.low_level_order),
        corridors_(*problem.grid, *problem.dist),
        rectangles_(*problem.grid, *problem.dist),
        aisles_(aisle_ ? std::optional<DeadEndAisles>(std::in_place, *problem.grid) : std::nullopt),
        pair_graph_(*problem.grid, *problem.dist,
                    DependencyGraphOptions{heuristic_, options.heuristic_pair_nodes}),
        soft_(problem.grid->size()),
        fixed_(problem.grid->size()),
        tracker_(budget),
        stamp_(2, std::vector<std::int64_t>(static_cast<std::size_t>(problem.grid->size()), -1)),
        occupant_(2, std::vector<int>(static_cast<std::size_t>(problem.grid->size()), -1)) {}

  PlanResult run() {
    for (std::size_t k = 0; k < problem_.fixed.size(); ++k)
      fixed_.add(static_cast<int>(k), &problem_.fixed[k]);
    if (window_ < std::numeric_limits<int>::max()) result_.valid_for = window_;
    if (!plan_root()) return finish();
    while (!open_.empty() && !tracker_.exhausted()) {
      const int id = std::get<3>(*focal_.begin());
      erase_open(id);
      tracker_.spend();
      ++result_.nodes;
      materialize(id);
      const auto [pairs, conflict] = analyse();
      if (pairs == 0) {
        result_.success = true;
        result_.lower_bound = std::min(min_lb_, nodes_[static_cast<std::size_t>(id)].lb);
        for (int i = 0; i < n_; ++i) result_.paths.push_back(*paths_[static_cast<std::size_t>(i)]);
        break;
      }
      expand(id, conflict);
      update_focal();
    }
    return finish();
  }

  const RootPaths& root() const { return root_; }

 private:
  PlanResult finish() {
    result_.seconds = tracker_.seconds();
    result_.low_level_calls = low_level_calls_ + pair_graph_.low_level_calls();
    return result_;
  }

  bool plan_root() {
    if (reuse_ && reuse_->complete) {
      root_ = *reuse_;
    } else {
      root_.paths.resize(static_cast<std::size_t>(n_));
      root_.lbs.resize(static_cast<std::size_t>(n_));
      soft_.clear();
      AgentConstraints none;
      none.fixed = &fixed_;
      for (int i = 0; i < n_; ++i) {
        const auto u = static_cast<std::size_t>(i);
        ++low_level_calls_;
        FocalPath p = low_.find_path(problem_.starts[u], problem_.goals[u], none, soft_, w_,
                                     &tracker_clock_, budget_.time_limit_s);
        if (p.path.empty()) return false;
        root_.paths[u] = std::move(p.path);
        root_.lbs[u] = p.lower_bound;
        soft_.add(i, &root_.paths[u]);
      }
      root_.complete = true;
    }
    CtNode root;
    for (int i = 0; i < n_; ++i) {
      root.cost += path_cost(root_.paths[static_cast<std::size_t>(i)]);
      root.sum_lb += root_.lbs[static_cast<std::size_t>(i)];
    }
    root.lb = root.sum_lb;
    nodes_.push_back(std::move(root));
    materialize(0);
    nodes_[0].conflicts = analyse().first;
    min_lb_ = nodes_[0].lb;
    insert_open(0);
    update_focal();  // the root's h
    return true;
  }

  // paths_ / lbs_ := the node's paths and robot lower bounds (walking up to the root).
  void materialize(int id) {
    paths_.assign(static_cast<std::size_t>(n_), nullptr);
    lbs_.assign(static_cast<std::size_t>(n_), 0);
    for (int x = id; x > 0; x = nodes_[static_cast<std::size_t>(x)].parent)
      for (const Replanned& r : nodes_[static_cast<std::size_t>(x)].replanned) {
        const auto a = static_cast<std::size_t>(r.agent);
        if (paths_[a]) continue;
        paths_[a] = &r.path;
        lbs_[a] = r.lb;
      }
    for (std::size_t i = 0; i < paths_.size(); ++i)
      if (!paths_[i]) {
        paths_[i] = &root_.paths[i];
        lbs_[i] = root_.lbs[i];
      }
  }

  // The number of conflicting robot pairs of paths_ and the conflict to split, by one sweep over
  // time (after the longest path everything rests, so nothing new can conflict): the earliest
  // target conflict if there is one, else the earliest conflict. Target conflicts first halved
  // the nodes on the 27x50 restricted map and solved an instance plain earliest-first did not
  // in 60 s (results/planners/one_shot_ecbs_pp.md): a robot resting in a 1-wide aisle blocks
  // every robot that must pass, and one length constraint removes all those conflicts at once.
  // In windowed mode the sweep ends at the window.
  std::pair<int, Conflict> analyse() {
    int longest = 0;
    for (const Path* p : paths_) longest = std::max(longest, static_cast<int>(p->size()) - 1);
    longest = std::min(longest, window_);
    std::vector<std::uint64_t>& pairs = pairs_;
    pairs.clear();
    Conflict first;
    bool found = false, found_target = false;
    const auto record = [&](int x, int y) {
      pairs.push_back(static_cast<std::uint64_t>(std::min(x, y)) << 32 |
                      static_cast<std::uint32_t>(std::max(x, y)));
    };
    for (int t = 0; t <= longest; ++t) {
      auto& stamp = stamp_[static_cast<std::size_t>(t & 1)];
      auto& occupant = occupant_[static_cast<std::size_t>(t & 1)];
      const auto& prev_stamp = stamp_[static_cast<std::size_t>((t + 1) & 1)];
      const auto& prev_occupant = occupant_[static_cast<std::size_t>((t + 1) & 1)];
      const std::int64_t now = stamp_base_ + t;
      for (int i = 0; i < n_; ++i) {
        const Path& p = *paths_[static_cast<std::size_t>(i)];
        const Cell c = at_time(p, t);
        const auto ci = static_cast<std::size_t>(c);
        if (stamp[ci] == now) {
          const int j = occupant[ci];
          record(j, i);
          if (!found_target) {
            const int rest_j = static_cast<int>(paths_[static_cast<std::size_t>(j)]->size()) - 1;
            const int rest_i = static_cast<int>(p.size()) - 1;
            if (target_ && (t >= rest_j || t >= rest_i)) {
              found = found_target = true;
              first = t >= rest_j ? Conflict{Conflict::Kind::kTarget, j, i, c, -1, t}
                                  : Conflict{Conflict::Kind::kTarget, i, j, c, -1, t};
            } else if (!found) {
              found = true;
              first = {Conflict::Kind::kVertex, j, i, c, -1, t};
            }
          }
          continue;
        }
        stamp[ci] = now;
        occupant[ci] = i;
        if (t == 0) continue;
        const Cell from = at_time(p, t - 1);
        if (from == c || prev_stamp[ci] != now - 1) continue;
        const int k = prev_occupant[ci];  // at c before; a swap if it is at `from` now
        if (at_time(*paths_[static_cast<std::size_t>(k)], t) != from) continue;
        record(k, i);
        if (!found) {
          found = true;
          first = {Conflict::Kind::kEdge, i, k, from, c, t - 1};
        }
      }
    }
    stamp_base_ += longest + 2;
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    return {static_cast<int>(pairs.size()), first};
  }

  // The two constraints that split `c`. A vertex or swap conflict of two robots crossing a
  // corridor in opposite directions splits on who crosses first (corridor reasoning, Li et al.
  // AIJ 2021 §5; mapf/corridor_reasoning.hpp), when that is on and applies; a vertex conflict of
  // two robots crossing a rectangle at right angles on barrier constraints (rectangle reasoning,
  // mapf/rectangle_reasoning.hpp), when that is on and applies. A target conflict
  // splits on robot a's finish time alone (target reasoning, Li et al. AIJ 2021): a finishes after
  // t, or by t and then no robot may use its goal from t on. The two children share no solution,
  // and the second forbids the goal to every robot at once (a "b not at g from t" child would leave
  // a's finish time open, so the same plans were searched under both children, and each further
  // robot crossing g split again).
  std::pair<Constraint, Constraint> split(const Conflict& c) {
    using K = Constraint::Kind;
    if (aisle_)
      if (auto cut = aisle_split(c.a, c.b)) return *cut;
    if (corridor_ && c.kind != Conflict::Kind::kTarget) {
      const auto cut = corridors_.split(c.a, *paths_[static_cast<std::size_t>(c.a)], c.b,
                                        *paths_[static_cast<std::size_t>(c.b)], c.u, c.v, c.t);
      if (cut) {
        const auto& [x, y] = *cut;
        return {{K::kRange, x.agent, -1, x.cell, x.lo, x.hi},
                {K::kRange, y.agent, -1, y.cell, y.lo, y.hi}};
      }
    }
    if (rectangle_ && c.kind == Conflict::Kind::kVertex) {
      const auto ua = static_cast<std::size_t>(c.a), ub = static_cast<std::size_t>(c.b);
      const auto cut = rectangles_.split(c.a, problem_.starts[ua], *paths_[ua], c.b,
                                         problem_.starts[ub], *paths_[ub], c.u, c.t);
      if (cut) {
        const auto& [x, y] = *cut;
        return {{K::kBarrier, x.agent, x.first, x.last, x.t},
                {K::kBarrier, y.agent, y.first, y.last, y.t}};
      }
    }
    switch (c.kind) {
      case Conflict::Kind::kVertex:
        return {{K::kVertex, c.a, -1, c.u, c.t}, {K::kVertex, c.b, -1, c.u, c.t}};
      case Conflict::Kind::kEdge:
        return {{K::kEdge, c.a, c.u, c.v, c.t}, {K::kEdge, c.b, c.v, c.u, c.t}};
      case Conflict::Kind::kTarget:
        break;
    }
    return {{K::kFinishAfter, c.a, -1, c.u, c.t}, {K::kFinishBy, c.a, -1, c.u, c.t}};
  }

  // The aisle split of robots a and b (EcbsOptions::aisle_reasoning; mapf/dead_end_aisles.hpp
  // says why no solution is lost): x enters after t | x enters by t and y by t - 1.
  std::optional<std::pair<Constraint, Constraint>> aisle_split(int a, int b) const {
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    const auto cut = aisles_->order_split(a, problem_.starts[ua], problem_.goals[ua], *paths_[ua],
                                          b, problem_.starts[ub], problem_.goals[ub], *paths_[ub]);
    if (!cut) return std::nullopt;
    using K = Constraint::Kind;
    return std::pair{Constraint{K::kEnterAfter, cut->x, -1, cut->junction, cut->t},
                     Constraint{K::kEnterBy, cut->x, -1, cut->junction, cut->t, 0, cut->y}};
  }

  // The robots whose path in paths_ violates `c`, the new constraint of a child.
  std::vector<int> violators(const Constraint& c) const {
    return ecbs_violators(c, paths_, window_);
  }

  // Robot a's constraints in a child of node `id` that adds `extra`.
  AgentConstraints constraints_of(int a, int id, const Constraint& extra) const {
    AgentConstraints mine;
    mine.finish_after = -1;
    mine.fixed = &fixed_;
    add_constraint(mine, a, extra);
    for (int x = id; x > 0; x = nodes_[static_cast<std::size_t>(x)].parent)
      add_constraint(mine, a, nodes_[static_cast<std::size_t>(x)].constraint);
    return mine;
  }

  void expand(int id, const Conflict& conflict) {
    const auto [first, second] = split(conflict);
    // paths_ / lbs_ hold node `id`; copied, since analysing a child overwrites them.
    const std::vector<const Path*> paths = paths_;
    const std::vector<int> lbs = lbs_;
    std::vector<CtNode> children;
    for (const Constraint& constraint : {first, second}) {
      paths_ = paths;
      const CtNode& parent = nodes_[static_cast<std::size_t>(id)];
      CtNode child;
      child.parent = id;
      child.constraint = constraint;
      child.cost = parent.cost;
      child.sum_lb = parent.sum_lb;
      child.lb = parent.lb;
      const std::vector<int> agents = violators(constraint);
      child.replanned.reserve(agents.size());  // paths_ points into it
      bool feasible = true;
      for (const int a : agents) {
        const auto ua = static_cast<std::size_t>(a);
        soft_.clear();
        for (int j = 0; j < n_; ++j)
          if (j != a) soft_.add(j, paths_[static_cast<std::size_t>(j)]);
        ++low_level_calls_;
        FocalPath p = low_.find_path(
            problem_.starts[ua], problem_.goals[ua], constraints_of(a, id, constraint), soft_, w_,
            &tracker_clock_, budget_.time_limit_s, flex_bound(child, path_cost(*paths[ua])),
            window_);  // in windowed mode, conflicts after the window do not count
        if (p.path.empty()) {
          feasible = false;
          break;
        }
        const int lb = std::max(p.lower_bound, lbs[ua]);  // more constraints: no lower optimum
        child.cost += path_cost(p.path) - path_cost(*paths[ua]);
        child.sum_lb += lb - lbs[ua];
        child.lb = std::max(parent.lb, child.sum_lb);
        child.replanned.push_back({a, std::move(p.path), lb});
        paths_[ua] = &child.replanned.back().path;
      }
      if (!feasible) continue;
      child.conflicts = analyse().first;
      // Bypass (Boyarski et al. 2015, as EECBS uses it): child paths within the focal bound
      // with fewer conflicts replace the node's paths, without a split. The paths also satisfy
      // the node's own constraints, so the bypass node keeps them (kNone) and the robots' bounds.
      // As in EECBS, each adopted path must also cost at most w x its robot's bound: without that
      // rule one robot took the whole node's slack (kiva / 100: SOC 9% above EECBS's; with it
      // 1% below, docs/PLANNERS_ECBS_PP.md).
      const bool within =
          std::all_of(child.replanned.begin(), child.replanned.end(), [&](const Replanned& r) {
            return static_cast<double>(path_cost(r.path)) <=
                   w_ * static_cast<double>(lbs[static_cast<std::size_t>(r.agent)]) + 1e-9;
          });
      if (within && child.cost <= bound() && child.conflicts < parent.conflicts) {
        child.constraint.kind = Constraint::Kind::kNone;
        for (Replanned& r : child.replanned) r.lb = lbs[static_cast<std::size_t>(r.agent)];
        child.sum_lb = parent.sum_lb;
        child.lb = parent.lb;
        children.assign(1, std::move(child));
        break;
      }
      children.push_back(std::move(child));
    }
    for (CtNode& child : children) {
      nodes_.push_back(std::move(child));
      insert_open(static_cast<int>(nodes_.size()) - 1);
    }
  }

  void add_constraint(AgentConstraints& out, int a, const Constraint& c) const {
    add_ecbs_constraint(out, a, c, *problem_.grid, window_);
  }

  // Flex distribution (Chan et al., AAAI 2022): the low-level bound of a robot replanned in
  // `child` (whose path in the parent costs `own`) is w x the child's lower bound minus what the
  // other robots' paths cost, so the path may take the slack they leave, and the child still
  // costs at most w x its lower bound. The bound taken is the sum of the robots' bounds, not the
  // node's lb with the high-level heuristic's h: h's slack let robots take longer paths with w = 1
  // and blew a tiny 3-robot search up from 1,826 nodes to more than 20,000 (tests/test_ecbs.cpp).
  // 0 (no raise) when flex is off.
  int flex_bound(const CtNode& child, long long own) const {
    if (!flex_) return 0;
    const long long node_bound =
        static_cast<long long>(std::floor(w_ * static_cast<double>(child.sum_lb) + 1e-9));
    const long long others = child.cost - own;
    return static_cast<int>(
        std::clamp<long long>(node_bound - others, 0, std::numeric_limits<int>::max()));
  }

  long long bound() const {
    return static_cast<long long>(std::floor(w_ * static_cast<double>(min_lb_) + 1e-9));
  }

  // FOCAL: the open nodes with max(cost, lb) <= w x min LB. Without a heuristic cost >= lb
  // (each path costs at least its robot's bound); with one, lb can exceed the cost of paths that
  // still conflict, and a node whose lb is above the bound holds no plan within it.
  static long long focal_cost(const CtNode& x) { return std::max(x.cost, x.lb); }

  void insert_open(int id) {
    const CtNode& x = nodes_[static_cast<std::size_t>(id)];
    open_.emplace(x.lb, id);
    if (focal_cost(x) <= bound()) focal_.emplace(x.conflicts, x.lb, x.cost, id);
  }
  void erase_open(int id) {
    const CtNode& x = nodes_[static_cast<std::size_t>(id)];
    open_.erase({x.lb, id});
    focal_.erase({x.conflicts, x.lb, x.cost, id});
  }

  // After min LB rises, FOCAL gains the open nodes whose cost is within the new bound.
  void update_focal() {
    settle_front();
    if (open_.empty()) return;
    const long long old_bound = bound();
    min_lb_ = std::max(min_lb_, open_.begin()->first);
    const long long new_bound = bound();
    if (new_bound == old_bound) return;
    for (const auto& [lb, id] : open_) {
      if (lb > new_bound) break;  // focal_cost >= lb
      const CtNode& x = nodes_[static_cast<std::size_t>(id)];
      const long long c = focal_cost(x);
      if (c > old_bound && c <= new_bound) focal_.emplace(x.conflicts, x.lb, x.cost, id);
    }
  }

  // The high-level heuristic (mapf/dependency_graph.hpp), evaluated lazily: only min LB decides
  // the focal bound and the certificate, so only the node at the front of OPEN gets its h (EECBS
  // evaluates it on the nodes it takes from CLEANUP, its min-LB list, for the same reason). A node
  // whose lb rises goes back into OPEN; one with a pair of robots that has no joint plan under its
  // constraints holds no plan and is dropped.
  void settle_front() {
    if (heuristic_ == HighLevelHeuristic::kNone) return;
    while (!open_.empty() && !tracker_.exhausted()) {
      const int id = open_.begin()->second;
      CtNode& x = nodes_[static_cast<std::size_t>(id)];
      if (x.h_done) return;
      x.h_done = true;
      const std::optional<long long> h = evaluate_h(id);
      if (!h) {
        erase_open(id);
        continue;
      }
      const long long lb = std::max(x.lb, x.sum_lb + *h);
      if (lb == x.lb) return;
      erase_open(id);
      x.lb = lb;
      insert_open(id);
    }
  }

  // h of node `id` over its conflicting robot pairs (only those: EECBS's choice; other pairs may
  // be dependent too, but finding them would cost a two-robot search per pair of robots).
  std::optional<long long> evaluate_h(int id) {
    materialize(id);
    analyse();
    std::vector<HeuristicAgent> agents;
    std::vector<int> index(static_cast<std::size_t>(n_), -1);
    std::vector<std::pair<int, int>> pairs;
    const Constraint none{Constraint::Kind::kNone};
    const auto vertex = [&](int a) {
      auto& k = index[static_cast<std::size_t>(a)];
      if (k < 0) {
        k = static_cast<int>(agents.size());
        const auto ua = static_cast<std::size_t>(a);
        agents.push_back(
            {a, problem_.starts[ua], problem_.goals[ua], lbs_[ua], constraints_of(a, id, none)});
      }
      return k;
    };
    for (const std::uint64_t p : pairs_)
      pairs.emplace_back(vertex(static_cast<int>(p >> 32)),
                         vertex(static_cast<int>(p & 0xffffffffu)));
    return pair_graph_.evaluate(agents, pairs, &tracker_clock_, budget_.time_limit_s);
  }

  const RootPaths* reuse_;  // the root of an earlier search of the same problem, or null
  const PlanningProblem& problem_;
  Budget budget_;
  double w_;
  bool flex_, target_, corridor_, aisle_, rectangle_;
  HighLevelHeuristic heuristic_;
  int n_, window_;
  FocalSpaceTimeSearch low_;
  CorridorReasoning corridors_;
  RectangleReasoning rectangles_;
  std::optional<DeadEndAisles> aisles_;  // when aisle_
  DependencyGraph pair_graph_;
  ReservationTable soft_;
  ReservationTable fixed_;  // problem_.fixed: hard for every robot (PlanningProblem::fixed)
  BudgetTracker tracker_;
  Stopwatch tracker_clock_;
  std::deque<CtNode> nodes_;  // a deque: paths_ points into nodes, which must not move
  RootPaths root_;
  std::vector<const Path*> paths_;
  std::vector<int> lbs_;
  std::vector<std::uint64_t> pairs_;  // the conflicting pairs analyse() found, (min << 32 | max)
  std::set<std::pair<long long, int>> open_;                    // (lb, node)
  std::set<std::tuple<int, long long, long long, int>> focal_;  // (conflicts, lb, cost, node)
  long long min_lb_ = 0;
  std::vector<std::vector<std::int64_t>> stamp_;  // [t % 2][cell]: time stamp of the entry
  std::vector<std::vector<int>> occupant_;        // [t % 2][cell]: robot there
  std::int64_t stamp_base_ = 0;
  std::int64_t low_level_calls_ = 0;
  PlanResult result_;
};

}  // namespace

PlanResult solve_ecbs(const PlanningProblem& problem, const Budget& budget,
                      const EcbsOptions& options) {
  if (options.window > 0 || options.fallback_window <= 0) {
    EcbsSearch search(problem, budget, options);
    return search.run();
  }
  Budget full = budget;
  if (options.fallback_after > 0)
    full.iterations = std::min(full.iterations, options.fallback_after);
  const Stopwatch clock;
  EcbsSearch search(problem, full, options);
  PlanResult result = search.run();
  if (result.success) return result;
  // The fallback gets what is left of the call's budget: the nodes and the time the full-horizon
  // attempt spent are gone, so one call stays within its limits (it took up to twice its time).
  const Budget rest{budget.iterations - result.nodes, budget.time_limit_s - clock.seconds()};
  if (rest.iterations <= 0 || rest.time_limit_s <= 0) return result;
  EcbsOptions windowed = options;
  windowed.window = options.fallback_window;
  windowed.fallback_window = 0;
  windowed.flex = true;  // docs/PLANNERS.md, "ECBS in lifelong runs"
  // The windowed root is the full-horizon root (no constraints yet): reused, not searched again.
  EcbsSearch windowed_search(problem, rest, windowed, &search.root());
  PlanResult fallback = windowed_search.run();
  add_search_counts(fallback, result);
  return fallback;
}

}  // namespace m2m
