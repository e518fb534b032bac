#include "mapf/pibt.hpp"

#include <algorithm>
#include <array>
#include <numeric>

namespace m2m {

Pibt::Pibt(const Grid& grid, const DistanceTable& dist, PibtOptions options, std::uint64_t seed)
    : grid_(grid),
      dist_(dist),
      options_(options),
      seed_(seed),
      rng_(seed),
      occupied_now_(static_cast<std::size_t>(grid.size()), kNone),
      occupied_next_(static_cast<std::size_t>(grid.size()), kNone) {}

void Pibt::reset(std::size_t robots) {
  rng_.seed(seed_);
  tie_.resize(robots);
  for (double& t : tie_) t = uniform_real(rng_);
  priority_ = tie_;
  last_goal_.assign(robots, kNoCell);
}

void Pibt::update_priorities(const std::vector<Cell>& current, const std::vector<Cell>& goals) {
  if (tie_.size() != current.size()) reset(current.size());
  for (std::size_t i = 0; i < current.size(); ++i) {
    // A new goal means the robot reached (or was given up on) the old one: it starts over.
    if (current[i] == goals[i] || goals[i] != last_goal_[i]) {
      priority_[i] = tie_[i];
    } else {
      priority_[i] += 1.0;
    }
  }
  last_goal_ = goals;
}

int Pibt::dist_to_goal(int robot, Cell c) const {
  return dist_(c, (*goals_)[static_cast<std::size_t>(robot)]);
}

bool Pibt::parked_in_dead_end(Cell c) const {
  std::array<Cell, 4> nb;
  if (grid_.neighbors(c, nb) != 1) return false;
  const int r = occupied_now_[static_cast<std::size_t>(c)];
  return r != kNone && (*goals_)[static_cast<std::size_t>(r)] == c;
}

Cell Pibt::corridor_next(Cell at, Cell back) const {
  std::array<Cell, 4> nb;
  const int k = grid_.neighbors(at, nb);
  Cell next = kNoCell;
  int ways = 0;
  for (int n = 0; n < k; ++n) {
    if (nb[n] == back || parked_in_dead_end(nb[n])) continue;
    ++ways;
    next = nb[n];
  }
  return ways >= 2 ? at : next;
}

// Would pushing `puller` ahead of `pusher` (pusher at pusher_cell, puller at the next cell
// towards the pusher's goal) run into a dead end before a junction where the two could pass, and
// does the puller want to go back the other way? LaCAM* (AAMAS 2024) §3.3.
bool Pibt::swap_required(int pusher, int puller, Cell pusher_cell, Cell puller_cell) const {
  Cell back = pusher_cell, at = puller_cell;
  // Every round moves one cell nearer the pusher's goal, so the walk ends.
  while (dist_to_goal(pusher, at) < dist_to_goal(pusher, back)) {
    const Cell next = corridor_next(at, back);
    if (next == at) return false;  // a junction: the pusher can pass there
    if (next == kNoCell) break;    // the dead end
    back = at;
    at = next;
  }
  return dist_to_goal(puller, back) < dist_to_goal(puller, at) &&
         (dist_to_goal(pusher, back) == 0 || dist_to_goal(pusher, at) < dist_to_goal(pusher, back));
}

// Can the puller, walking back along the corridor from puller_cell away from pusher_cell, reach a
// junction (where the two pass) rather than another dead end?
bool Pibt::swap_possible(Cell pusher_cell, Cell puller_cell) const {
  Cell back = pusher_cell, at = puller_cell;
  // A corridor of degree-two cells can only lead back to where it started.
  for (int guard = 0; guard < grid_.size() && at != pusher_cell; ++guard) {
    const Cell next = corridor_next(at, back);
    if (next == at) return true;
    if (next == kNoCell) return false;
    back = at;
    at = next;
  }
  return false;
}

int Pibt::swap_partner(int i, Cell best) const {
  const Cell here = (*from_)[static_cast<std::size_t>(i)];
  if (best == here) return kNone;
  // Case (a): the robot on the best cell must be led out backwards.
  const int j = occupied_now_[static_cast<std::size_t>(best)];
  if (j != kNone && to_[static_cast<std::size_t>(j)] == kNoCell &&
      swap_required(i, j, here, best) && swap_possible(best, here))
    return j;
  // Case (c): a neighbour that this robot blocks in a corridor is let out the same way.
  std::array<Cell, 4> nb;
  const int k = grid_.neighbors(here, nb);
  for (int c = 0; c < k; ++c) {
    const int n = occupied_now_[static_cast<std::size_t>(nb[static_cast<std::size_t>(c)])];
    if (n != kNone && (*from_)[static_cast<std::size_t>(n)] != best &&
        swap_required(n, i, here, best) && swap_possible(best, here))
      return n;
  }
  return kNone;
}

bool Pibt::plan_robot(int i) {
  const auto ui = static_cast<std::size_t>(i);
  const Cell here = (*from_)[ui];
  // Candidates: the neighbours and the cell itself, nearest to the goal first, ties at random.
  std::array<Cell, 4> nb;
  const int k = grid_.neighbors(here, nb);
  const int count = k + 1;
  std::array<Cell, 5> cand;
  std::array<double, 5> key;
  for (int c = 0; c < count; ++c) {
    const auto uc = static_cast<std::size_t>(c);
    cand[uc] = c < k ? nb[uc] : here;
    key[uc] = dist_to_goal(i, cand[uc]) + uniform_real(rng_);
  }
  // Insertion sort of at most five.
  for (int c = 1; c < count; ++c)
    for (auto d = static_cast<std::size_t>(c); d > 0 && key[d] < key[d - 1]; --d) {
      std::swap(key[d], key[d - 1]);
      std::swap(cand[d], cand[d - 1]);
    }
  const int partner = options_.swap ? swap_partner(i, cand[0]) : kNone;
  if (partner != kNone) std::reverse(cand.begin(), cand.begin() + count);

  for (int c = 0; c < count; ++c) {
    const Cell u = cand[static_cast<std::size_t>(c)];
    const auto uu = static_cast<std::size_t>(u);
    if (occupied_next_[uu] != kNone) continue;  // vertex conflict
    const int j = occupied_now_[uu];
    if (j != kNone && to_[static_cast<std::size_t>(j)] == here) continue;  // edge conflict
    occupied_next_[uu] = i;
    to_[ui] = u;
    // Priority inheritance: the robot on u moves first, or this candidate is given up.
    if (j != kNone && j != i && to_[static_cast<std::size_t>(j)] == kNoCell && !plan_robot(j))
      continue;
    // The swap: the partner follows into the cell this robot leaves.
    if (c == 0 && partner != kNone && to_[static_cast<std::size_t>(partner)] == kNoCell &&
        occupied_next_[static_cast<std::size_t>(here)] == kNone) {
      occupied_next_[static_cast<std::size_t>(here)] = partner;
      to_[static_cast<std::size_t>(partner)] = here;
    }
    return true;
  }
  occupied_next_[static_cast<std::size_t>(here)] = i;
  to_[ui] = here;
  return false;
}

std::vector<Cell> Pibt::step(const std::vector<Cell>& current, const std::vector<Cell>& goals) {
  update_priorities(current, goals);
  from_ = &current;
  goals_ = &goals;
  const std::size_t n = current.size();
  to_.assign(n, kNoCell);
  for (std::size_t i = 0; i < n; ++i)
    occupied_now_[static_cast<std::size_t>(current[i])] = static_cast<int>(i);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return priority_[static_cast<std::size_t>(a)] > priority_[static_cast<std::size_t>(b)];
  });
  for (const int i : order)
    if (to_[static_cast<std::size_t>(i)] == kNoCell) plan_robot(i);
  // Leave the per-cell arrays clean for the next step (touching only the cells used).
  for (std::size_t i = 0; i < n; ++i) {
    occupied_now_[static_cast<std::size_t>(current[i])] = kNone;
    occupied_next_[static_cast<std::size_t>(to_[i])] = kNone;
  }
  from_ = goals_ = nullptr;
  return to_;
}

}  // namespace m2m
