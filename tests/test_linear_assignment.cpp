// Linear assignment: brute force as the oracle on small random instances, exact optima on
// hand-checked matrices.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "alloc/linear_assignment.hpp"
#include "util/rng.hpp"

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Minimum over every injective map of the smaller side into the larger; +inf when each one uses a
// forbidden pair.
double brute_force(const Eigen::MatrixXd& c) {
  const bool by_rows = c.rows() <= c.cols();
  const int small = static_cast<int>(by_rows ? c.rows() : c.cols());
  const int large = static_cast<int>(by_rows ? c.cols() : c.rows());
  std::vector<int> perm(static_cast<std::size_t>(large));
  std::iota(perm.begin(), perm.end(), 0);
  double best = kInf;
  // Every permutation of the larger side; its first `small` entries are the injective map.
  do {
    double sum = 0.0;
    for (int k = 0; k < small; ++k) sum += by_rows ? c(k, perm[k]) : c(perm[k], k);
    best = std::min(best, sum);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

// The result is a matching of min(rows, cols) pairs without forbidden entries whose cost is the
// reported one.
void check_matching(const Eigen::MatrixXd& c, const m2m::LinearAssignment& a) {
  REQUIRE(a.column_of_row.size() == static_cast<std::size_t>(c.rows()));
  std::vector<int> used(static_cast<std::size_t>(c.cols()), 0);
  int assigned = 0;
  double sum = 0.0;
  for (int i = 0; i < c.rows(); ++i) {
    const int j = a.column_of_row[static_cast<std::size_t>(i)];
    if (j < 0) continue;
    REQUIRE(j < c.cols());
    REQUIRE(used[static_cast<std::size_t>(j)]++ == 0);
    REQUIRE(std::isfinite(c(i, j)));
    sum += c(i, j);
    ++assigned;
  }
  REQUIRE(assigned == std::min(c.rows(), c.cols()));
  CHECK(sum == Approx(a.cost).margin(1e-9));
}

}  // namespace

TEST_CASE("linear assignment equals brute force on random instances up to 7x7", "[lap]") {
  m2m::Rng rng(20261213);
  int infeasible = 0, rectangular = 0;
  for (int instance = 0; instance < 500; ++instance) {
    const int rows = static_cast<int>(m2m::uniform_int(rng, 1, 7));
    const int cols = instance % 3 == 0 ? rows : static_cast<int>(m2m::uniform_int(rng, 1, 7));
    const double forbidden = instance % 5 == 0 ? 0.0 : 0.6 * m2m::uniform_real(rng);
    const bool integral = instance % 2 == 0;  // integers give many ties
    Eigen::MatrixXd c(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) {
        if (m2m::uniform_real(rng) < forbidden) {
          c(i, j) = kInf;
        } else {
          c(i, j) = integral ? static_cast<double>(m2m::uniform_int(rng, -3, 9))
                             : 100.0 * m2m::uniform_real(rng) - 20.0;
        }
      }
    INFO("instance " << instance << "\n" << c);
    const double expected = brute_force(c);
    const auto result = m2m::solve_linear_assignment(c);
    rectangular += rows != cols;
    if (expected == kInf) {
      ++infeasible;
      CHECK_FALSE(result.has_value());
      continue;
    }
    REQUIRE(result.has_value());
    check_matching(c, *result);
    CHECK(result->cost == Approx(expected).margin(1e-9));
  }
  CHECK(infeasible >= 20);  // the generator does reach the infeasible case
  CHECK(rectangular >= 200);
}

TEST_CASE("linear assignment equals brute force on square finite instances (JV start)", "[lap]") {
  // Square matrices without forbidden pairs take the column-reduction start; small integer
  // ranges make many ties there.
  m2m::Rng rng(7);
  for (int instance = 0; instance < 300; ++instance) {
    const int n = static_cast<int>(m2m::uniform_int(rng, 1, 7));
    const int range = instance % 2 == 0 ? 3 : 1000;
    Eigen::MatrixXd c(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) c(i, j) = static_cast<double>(m2m::uniform_int(rng, 0, range));
    INFO("instance " << instance << "\n" << c);
    const auto result = m2m::solve_linear_assignment(c);
    REQUIRE(result.has_value());
    check_matching(c, *result);
    CHECK(result->cost == brute_force(c));
  }
}

TEST_CASE("linear assignment: hand-checked optima", "[lap]") {
  SECTION("3x3 (SciPy's documentation example)") {
    Eigen::MatrixXd c(3, 3);
    c << 4, 1, 3, 2, 0, 5, 3, 2, 2;
    const auto a = m2m::solve_linear_assignment(c);
    REQUIRE(a);
    CHECK(a->column_of_row == std::vector<int>{1, 0, 2});
    CHECK(a->cost == 5.0);
  }
  SECTION("2x3: rows take columns 1 and 0") {
    Eigen::MatrixXd c(2, 3);
    c << 1, 2, 3, 2, 4, 6;  // (1,0): 2 + 2 = 4 beats (0,1): 1 + 4 = 5
    const auto a = m2m::solve_linear_assignment(c);
    REQUIRE(a);
    CHECK(a->column_of_row == std::vector<int>{1, 0});
    CHECK(a->cost == 4.0);
  }
  SECTION("3x2: the middle row is left out") {
    Eigen::MatrixXd c(3, 2);
    c << 1, 7, 5, 5, 8, 2;  // rows 0 and 2 take columns 0 and 1 for 3
    const auto a = m2m::solve_linear_assignment(c);
    REQUIRE(a);
    CHECK(a->column_of_row == std::vector<int>{0, -1, 1});
    CHECK(a->cost == 3.0);
  }
  SECTION("a forbidden pair forces the dearer diagonal") {
    Eigen::MatrixXd c(2, 2);
    c << 1, kInf, 1, 5;
    const auto a = m2m::solve_linear_assignment(c);
    REQUIRE(a);
    CHECK(a->column_of_row == std::vector<int>{0, 1});
    CHECK(a->cost == 6.0);
  }
  SECTION("negative costs") {
    Eigen::MatrixXd c(2, 2);
    c << -1, -2, -3, -10;
    const auto a = m2m::solve_linear_assignment(c);
    REQUIRE(a);
    CHECK(a->column_of_row == std::vector<int>{0, 1});
    CHECK(a->cost == -11.0);
  }
  SECTION("no complete assignment") {
    Eigen::MatrixXd square(2, 2);
    square << kInf, 1, kInf, 2;  // nobody may take column 0
    CHECK_FALSE(m2m::solve_linear_assignment(square).has_value());
    Eigen::MatrixXd tall(3, 2);
    tall << 1, kInf, 2, kInf, 3, kInf;  // column 1 is forbidden to every row
    CHECK_FALSE(m2m::solve_linear_assignment(tall).has_value());
    Eigen::MatrixXd wide(2, 3);
    wide << 1, kInf, kInf, 2, kInf, kInf;  // both rows want column 0 only
    CHECK_FALSE(m2m::solve_linear_assignment(wide).has_value());
  }
  SECTION("empty and invalid input") {
    const auto empty = m2m::solve_linear_assignment(Eigen::MatrixXd(0, 4));
    REQUIRE(empty);
    CHECK(empty->column_of_row.empty());
    Eigen::MatrixXd bad(1, 2);
    bad << 1, std::nan("");
    CHECK_THROWS_AS(m2m::solve_linear_assignment(bad), std::invalid_argument);
  }
}
