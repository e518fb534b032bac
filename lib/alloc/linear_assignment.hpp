#pragma once
// Rectangular linear assignment with forbidden pairs: the Hungarian step of LNS-PBS's initial
// solution and of CENTRAL (DESIGN.md §2; paper §V, "Experimental Conditions").
//
// Shortest augmenting paths with dual variables after Jonker & Volgenant (1987), in Crouse's
// rectangular form (IEEE TAES 2016) as SciPy 1.10's linear_sum_assignment runs it: one Dijkstra
// search on reduced costs per row of the smaller side, O(n^2 m) in the worst case. Square finite
// matrices first get JV's column reduction and reduction transfer, which assign about 63% of the
// rows at O(n^2) cost and leave duals that shorten the remaining searches.
//
// A forbidden pair is +infinity. Every row of the smaller side must be assigned; when no such
// assignment avoids the forbidden pairs the result is std::nullopt, never a partial answer.
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace m2m {

struct LinearAssignment {
  // Per row its column; with more rows than columns the rows left out hold -1.
  std::vector<int> column_of_row;
  double cost = 0.0;  // sum of the chosen entries
};

// Minimum-cost assignment of min(rows, cols) pairs, one per row and per column. Entries must be
// finite or +infinity (forbidden); NaN and -infinity are rejected with std::invalid_argument.
std::optional<LinearAssignment> solve_linear_assignment(const Eigen::MatrixXd& cost);

}  // namespace m2m
