#pragma once
// Priority Inheritance with Backtracking (PIBT; Okumura, Machida, Défago, Tamura, "Priority
// inheritance with backtracking for iterative multi-agent path finding", AIJ 310, 2022), one
// timestep at a time.
//
// A step: robots are taken in decreasing priority. A robot tries its candidate cells (its 4
// neighbours and its own cell) nearest-to-goal first, by the exact distance of DistanceTable, ties
// broken by a seeded random key. A candidate already reserved for the next tick is skipped, and so
// is the cell of a robot that moves into the robot's own cell (no swaps). When the candidate holds
// a robot that has not planned yet, that robot inherits the priority: it plans recursively and
// must leave the cell without taking the caller's; if it cannot, the caller backtracks to its next
// candidate. A robot with no candidate left stays. Every step is collision-free (no two robots on
// one cell, no two robots swapping); unlike PBS it never fails.
//
// Priorities (AIJ 2022 §4): a robot's priority grows by one each step it is not at its goal and
// falls back to its random tie-breaker in [0, 1) when it stands on its goal or its goal changed
// (it reached the previous one). The highest-priority robot keeps the highest priority until it
// arrives, which is what makes PIBT reach every goal on graphs where every pair of adjacent cells
// lies on a cycle (AIJ 2022 Thm. 2).
//
// Dead ends. The warehouse aisles are one cell wide and closed at one end, which breaks that
// condition: a robot parked at the end of an aisle on the goal of a robot behind it can neither
// go deeper nor pass, and plain PIBT waits forever. With `swap` on, a step also runs the swap
// operation of LaCAM* (Okumura, "Engineering LaCAM*", AAMAS 2024, §3.3): when robot i's best cell
// holds robot j, pushing j ahead along the corridor ends in a dead end before any junction, and
// going back along the corridor reaches a junction, then i walks away from its goal and pulls j
// along behind it, until at the junction the two can pass. The same test also lets i clear a way
// for a neighbour k that i blocks in such a corridor. Cells of degree one whose robot is parked on
// its goal count as walls in both walks.
//
// State between steps: the priorities and the random stream. A Pibt object follows one fleet
// (robot i of a step is robot i of the next); `reset` starts over, and a step with a different
// robot count resets by itself.
#include <array>
#include <cstdint>
#include <vector>

#include "grid/distance_table.hpp"
#include "grid/grid.hpp"
#include "util/rng.hpp"

namespace m2m {

struct PibtOptions {
  bool swap = true;  // LaCAM*'s swap operation for one-wide dead ends
};

class Pibt {
 public:
  Pibt(const Grid& grid, const DistanceTable& dist, PibtOptions options, std::uint64_t seed);

  // The cells of every robot one tick later. `current` are distinct passable cells, `goals`
  // passable cells (one per robot).
  std::vector<Cell> step(const std::vector<Cell>& current, const std::vector<Cell>& goals);

  // Forgets the priorities and restarts the random stream for a fleet of `robots`.
  void reset(std::size_t robots);
  // The priority each robot planned with in the last step.
  const std::vector<double>& priorities() const { return priority_; }

 private:
  static constexpr int kNone = -1;

  void update_priorities(const std::vector<Cell>& current, const std::vector<Cell>& goals);
  bool plan_robot(int i);
  int dist_to_goal(int robot, Cell c) const;
  bool parked_in_dead_end(Cell c) const;
  // The one way on from `at` that is neither `back` nor a parked dead end: kNoCell when there are
  // none, `at` itself when there are two or more (a junction).
  Cell corridor_next(Cell at, Cell back) const;
  // The robot to pull along when robot i must back out to let it pass (best: i's first choice).
  int swap_partner(int i, Cell best) const;
  bool swap_required(int pusher, int puller, Cell pusher_cell, Cell puller_cell) const;
  bool swap_possible(Cell pusher_cell, Cell puller_cell) const;

  const Grid& grid_;
  const DistanceTable& dist_;
  PibtOptions options_;
  std::uint64_t seed_;
  Rng rng_;

  std::vector<double> tie_;       // per robot, in [0, 1)
  std::vector<double> priority_;  // per robot
  std::vector<Cell> last_goal_;   // goals of the previous step

  // Scratch of one step.
  const std::vector<Cell>* from_ = nullptr;
  const std::vector<Cell>* goals_ = nullptr;
  std::vector<Cell> to_;            // per robot, kNoCell until planned
  std::vector<int> occupied_now_;   // per cell
  std::vector<int> occupied_next_;  // per cell
};

}  // namespace m2m
