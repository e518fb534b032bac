#include "alloc/linear_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace m2m {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The solver proper, on a row-major nr x nc matrix with nr <= nc.
class ShortestAugmentingPath {
 public:
  ShortestAugmentingPath(const double* cost, int nr, int nc)
      : cost_(cost),
        nr_(nr),
        nc_(nc),
        u_(idx(nr), 0.0),
        v_(idx(nc), 0.0),
        shortest_(idx(nc)),
        path_(idx(nc), -1),
        row_of_col_(idx(nc), -1),
        remaining_(idx(nc)) {}

  // Fills `column_of_row` (size nr); false when some row cannot avoid the forbidden pairs.
  // `finite`: no entry is +infinity, so JV's initialisation may run on a square matrix.
  bool solve(std::vector<int>& column_of_row, bool finite) {
    column_of_row.assign(idx(nr_), -1);
    std::vector<int> free_rows;
    if (nr_ == nc_ && finite) {
      free_rows = initialise(column_of_row);
    } else {
      for (int i = 0; i < nr_; ++i) free_rows.push_back(i);
    }
    for (const int row : free_rows) {
      double min_val = 0.0;
      const int sink = augmenting_path(row, min_val);
      if (sink < 0) return false;
      // Dual update (Crouse 2016, Algorithm 1): every reduced cost stays >= 0, assigned pairs
      // stay tight.
      u_[idx(row)] += min_val;
      for (const int i : scanned_rows_)
        if (i != row) u_[idx(i)] += min_val - shortest_[idx(column_of_row[idx(i)])];
      for (const int j : scanned_cols_) v_[idx(j)] -= min_val - shortest_[idx(j)];
      // Augment along the path back to `row`.
      int j = sink;
      while (true) {
        const int i = path_[idx(j)];
        row_of_col_[idx(j)] = i;
        std::swap(column_of_row[idx(i)], j);
        if (i == row) break;
      }
    }
    return true;
  }

 private:
  static std::size_t idx(int i) { return static_cast<std::size_t>(i); }
  const double* row_ptr(int i) const { return cost_ + idx(i) * idx(nc_); }

  // Jonker & Volgenant's initialisation of a square, finite matrix: column reduction and
  // reduction transfer (their augmenting row reduction is left out: on dense random matrices it
  // cost more than the augmentations it saved). It leaves feasible duals, tight on the pairs it
  // assigned, and returns the rows still free (about n/e on random matrices). A rectangular
  // problem keeps u = v = 0 instead: its optimality needs every unassigned column's dual at the
  // common maximum, which column reduction does not keep.
  std::vector<int> initialise(std::vector<int>& x) {
    const int n = nr_;
    std::vector<int>& y = row_of_col_;
    std::vector<int> matches(idx(n), 0), argmin(idx(n), 0);
    // Column reduction, v_j = min_i c_ij, scanned row by row (the storage order).
    std::copy(row_ptr(0), row_ptr(0) + n, v_.begin());
    for (int i = 1; i < n; ++i) {
      const double* c = row_ptr(i);
      for (int j = 0; j < n; ++j)
        if (c[j] < v_[idx(j)]) {
          v_[idx(j)] = c[j];
          argmin[idx(j)] = i;
        }
    }
    for (int j = n - 1; j >= 0; --j) {
      const int i = argmin[idx(j)];
      if (++matches[idx(i)] == 1) {
        x[idx(i)] = j;
        y[idx(j)] = i;
      } else if (v_[idx(j)] < v_[idx(x[idx(i)])]) {
        y[idx(x[idx(i)])] = -1;
        x[idx(i)] = j;
        y[idx(j)] = i;
      }
    }
    // Reduction transfer: a row matched by one column only passes its slack to that column.
    std::vector<int> free_rows;
    for (int i = 0; i < n; ++i) {
      if (matches[idx(i)] == 0) {
        free_rows.push_back(i);
      } else if (matches[idx(i)] == 1) {
        const double* c = row_ptr(i);
        const int j1 = x[idx(i)];
        double slack = kInf;
        for (int j = 0; j < n; ++j)
          if (j != j1) slack = std::min(slack, c[j] - v_[idx(j)]);
        if (slack < kInf) v_[idx(j1)] -= slack;
      }
    }
    for (int i = 0; i < n; ++i)
      if (x[idx(i)] >= 0) u_[idx(i)] = row_ptr(i)[x[idx(i)]] - v_[idx(x[idx(i)])];
    return free_rows;
  }

  // Dijkstra on reduced costs from `row` until it reaches an unassigned column: returns that
  // column (the path is in path_), or -1 when only forbidden pairs are left.
  int augmenting_path(int row, double& min_val) {
    int num_remaining = nc_;
    for (int it = 0; it < nc_; ++it) remaining_[idx(it)] = nc_ - it - 1;
    scanned_rows_.clear();
    scanned_cols_.clear();
    std::fill(shortest_.begin(), shortest_.end(), kInf);
    double* const shortest = shortest_.data();
    const double* const v = v_.data();
    const int* const row_of_col = row_of_col_.data();
    int* const remaining = remaining_.data();
    int* const path = path_.data();

    int i = row;
    min_val = 0.0;
    while (true) {
      scanned_rows_.push_back(i);
      const double* c = row_ptr(i);
      const double base = min_val - u_[idx(i)];
      int index = -1;
      double lowest = kInf;
      for (int it = 0; it < num_remaining; ++it) {
        const int j = remaining[it];
        const double r = base + c[j] - v[j];
        if (r < shortest[j]) {
          path[j] = i;
          shortest[j] = r;
        }
        // Among equal distances prefer an unassigned column: it ends the search now.
        if (shortest[j] < lowest || (shortest[j] == lowest && row_of_col[j] == -1)) {
          lowest = shortest[j];
          index = it;
        }
      }
      min_val = lowest;
      if (min_val == kInf) return -1;
      const int j = remaining[index];
      scanned_cols_.push_back(j);
      remaining[index] = remaining[--num_remaining];
      if (row_of_col[j] == -1) return j;
      i = row_of_col[j];
    }
  }

  const double* cost_;
  int nr_, nc_;
  std::vector<double> u_, v_, shortest_;
  std::vector<int> path_, row_of_col_, remaining_;
  std::vector<int> scanned_rows_, scanned_cols_;
};

}  // namespace

std::optional<LinearAssignment> solve_linear_assignment(const Eigen::MatrixXd& cost) {
  const int rows = static_cast<int>(cost.rows());
  const int cols = static_cast<int>(cost.cols());
  bool finite = true;
  for (Eigen::Index k = 0; k < cost.size(); ++k) {
    const double x = cost.data()[k];
    if (std::isnan(x) || x == -kInf)
      throw std::invalid_argument("linear assignment: cost entries must be finite or +infinity");
    finite = finite && x != kInf;
  }
  LinearAssignment out;
  out.column_of_row.assign(static_cast<std::size_t>(rows), -1);
  if (rows == 0 || cols == 0) return out;

  std::vector<int> assigned;
  if (rows >= cols) {
    // Eigen is column-major, so its columns are contiguous: solve the transposed problem (one
    // solver row per Eigen column) in place, without a copy.
    ShortestAugmentingPath solver(cost.data(), cols, rows);
    if (!solver.solve(assigned, finite)) return std::nullopt;
    for (int j = 0; j < cols; ++j) out.column_of_row[static_cast<std::size_t>(assigned[j])] = j;
  } else {
    std::vector<double> row_major(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
    for (int j = 0; j < cols; ++j)
      for (int i = 0; i < rows; ++i)
        row_major[static_cast<std::size_t>(i) * static_cast<std::size_t>(cols) +
                  static_cast<std::size_t>(j)] = cost(i, j);
    ShortestAugmentingPath solver(row_major.data(), rows, cols);
    if (!solver.solve(assigned, finite)) return std::nullopt;
    out.column_of_row = assigned;
  }
  for (int i = 0; i < rows; ++i)
    if (out.column_of_row[static_cast<std::size_t>(i)] >= 0)
      out.cost += cost(i, out.column_of_row[static_cast<std::size_t>(i)]);
  return out;
}

}  // namespace m2m
