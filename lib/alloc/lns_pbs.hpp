#pragma once
// The LNS-PBS baseline's task assignment (Q. Xu, J. Li, S. Koenig, H. Ma, "Multi-Goal Multi-Agent
// Pickup and Delivery", IROS 2022), as the paper ran it (DESIGN.md §2; paper §V): on the one-to-one
// tasks of one_to_one.hpp,
//  1. initial solution by repeated Hungarian rounds: each round gives every robot with room at
//     most one more task, at cost = finish time of its current sequence + distance from its last
//     cell to the pickup + the pickup->delivery leg; rounds repeat until every task is placed or
//     every robot is full (beta tasks, the committed one included);
//  2. LNS until the budget ends: Shaw removal of `remove` tasks (a uniformly drawn seed task and
//     its most related ones; relatedness as the authors' code computes it, 9 * d(deliveries) +
//     d(pickups) + 3 * (|pickup time difference| + |delivery time difference|), d the exact
//     distance, times estimated along the current sequences), regret-2 re-insertion at any
//     position of any sequence with room, accepting only a strict improvement of the flowtime.
// Flowtime = sum over placed tasks of (estimated delivery tick - release tick), times cumulative
// along each sequence from the robot's state (ready_tick at its cell). The committed tasks are not
// part of the search (they are never removed) and enter only through the robots' states.
//
// Facts checked against the authors' code (Ethan-Schneider/LNS, src/LNS.cpp): the seed is drawn
// uniformly over all tasks and the `remove` least-related tasks (the seed included) go; regret is
// second-best minus best insertion cost in flowtime, the largest goes first, at its best
// position. Departures: the authors' code ignores release ticks in the flowtime and beta in the
// re-insertion; here both are kept, as DESIGN.md states the method (with beta respected the
// release ticks only add a constant, since every removed task finds room again).
#include <cstdint>
#include <vector>

#include "alloc/one_to_one.hpp"
#include "util/budget.hpp"
#include "util/rng.hpp"

namespace m2m {

struct LnsPbsParams {
  int beta = 3;    // maximum sequence length, the committed task included
  int remove = 2;  // tasks removed per LNS iteration (Shaw)
  Budget budget{100, 1.0};
  ConversionRule conversion = ConversionRule::Exclusive;  // others: ablations (one_to_one.hpp)
};

// Flowtime of one robot's sequence, and of all sequences.
std::int64_t sequence_flowtime(const OneToOneProblem& problem, int robot,
                               const std::vector<int>& sequence);
std::int64_t flowtime(const OneToOneProblem& problem, const Sequences& sequences);

// Step 1: the repeated Hungarian rounds.
Sequences hungarian_rounds(const OneToOneProblem& problem);

// Regret-2 insertion of `tasks` (indices into problem.tasks) into `sequences`, respecting the
// robots' capacities. Returns the tasks in the order they were inserted (a task without any
// position left is not inserted).
std::vector<int> regret_insert(const OneToOneProblem& problem, Sequences& sequences,
                               std::vector<int> tasks);

struct LnsResult {
  Sequences sequences;
  std::int64_t flowtime = 0;
  std::int64_t iterations = 0;
  double seconds = 0.0;
};

// Step 2 from `initial`; returns the best solution found (never worse than `initial`).
LnsResult improve_lns_pbs(const OneToOneProblem& problem, Sequences initial, int remove,
                          const Budget& budget, Rng& rng);

// The whole method on an allocation problem: conversion, step 1, step 2.
Allocation allocate_lns_pbs(const AllocationProblem& problem, const LnsPbsParams& params,
                            const Budget& budget, Rng& rng, KeptPairs* kept = nullptr);

}  // namespace m2m
