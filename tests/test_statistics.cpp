// Statistics over seeds (issue 14): Student's t distribution, 95% intervals, the paired t-test and
// the exact Wilcoxon signed-rank test, against values computed by hand from closed forms
// (df = 1: the Cauchy distribution, F(t) = 1/2 + atan(t)/pi; df = 2: F(t) = 1/2 + t/(2 sqrt(2 +
// t^2))) and by enumerating the 2^n sign patterns.
#include <catch2/catch.hpp>
#include <cmath>

#include "statistics.hpp"

using namespace m2m;

TEST_CASE("The incomplete beta function and Student's t CDF match closed forms", "[statistics]") {
  CHECK(incomplete_beta(1, 1, 0.3) == Approx(0.3).epsilon(1e-12));
  CHECK(incomplete_beta(2.5, 1, 0.4) == Approx(std::pow(0.4, 2.5)).epsilon(1e-12));
  CHECK(incomplete_beta(3, 3, 0.5) == Approx(0.5).epsilon(1e-12));
  CHECK(student_t_cdf(1.0, 1) == Approx(0.75).epsilon(1e-12));
  CHECK(student_t_cdf(-1.0, 1) == Approx(0.25).epsilon(1e-12));
  CHECK(student_t_cdf(1.0, 2) == Approx(0.7886751345948129).epsilon(1e-12));
  CHECK(student_t_cdf(0.0, 7) == Approx(0.5).epsilon(1e-12));
}

TEST_CASE("Student's t quantiles", "[statistics]") {
  CHECK(student_t_quantile(0.75, 1) == Approx(1.0).epsilon(1e-10));  // tan(pi / 4)
  CHECK(student_t_quantile(0.975, 1) == Approx(12.706204736174698).epsilon(1e-10));
  CHECK(student_t_quantile(0.975, 2) == Approx(4.302652729749464).epsilon(1e-10));  // closed form
  CHECK(student_t_quantile(0.975, 4) == Approx(2.7764451051977934).epsilon(1e-10));
  CHECK(student_t_quantile(0.975, 9) == Approx(2.2621571627982053).epsilon(1e-10));
  CHECK(student_t_quantile(0.025, 9) == Approx(-2.2621571627982053).epsilon(1e-10));
}

TEST_CASE("The 95% interval of a mean uses t with n - 1 degrees of freedom", "[statistics]") {
  // {1..5}: s = sqrt(2.5), half-width t_{0.975,4} * s / sqrt(5).
  CHECK(ci95_half_width({1, 2, 3, 4, 5}) == Approx(1.9632431614775572).epsilon(1e-10));
  CHECK(ci95_half_width({1, 3}) == Approx(12.706204736174698).epsilon(1e-10));  // s = sqrt 2
  CHECK(ci95_half_width(0.5, 2) == Approx(12.706204736174698 * 0.5 / std::sqrt(2.0)));
  CHECK(std::isnan(ci95_half_width({4})));
  CHECK(ci95_half_width({2, 2, 2}) == 0.0);
}

TEST_CASE("The paired t-test on hand-computed differences", "[statistics]") {
  // d = {1, 2, 3}: t = 2 / (1 / sqrt 3), df 2: p = 1 - t / sqrt(2 + t^2) = 1 - sqrt(6/7).
  const PairedTest a = paired_test({2, 4, 6}, {1, 2, 3});
  CHECK(a.n == 3);
  CHECK(a.mean_diff == Approx(2.0));
  CHECK(a.t == Approx(2.0 * std::sqrt(3.0)));
  CHECK(a.p_t == Approx(0.07417990022744858).epsilon(1e-10));
  CHECK(a.ci95_half == Approx(4.302652729749464 / std::sqrt(3.0)).epsilon(1e-10));
  // d = {1, 3}: t = 2 on df 1: p = 1 - (2/pi) atan 2.
  const PairedTest b = paired_test({11, 13}, {10, 10});
  CHECK(b.p_t == Approx(0.2951672353008665).epsilon(1e-10));
  // Every difference equal: the t statistic is infinite, p = 0; all zero: p = 1.
  const PairedTest c = paired_test({2, 3, 4}, {1, 2, 3});
  CHECK(std::isinf(c.t));
  CHECK(c.p_t == 0.0);
  const PairedTest z = paired_test({1, 2}, {1, 2});
  CHECK(z.p_t == 1.0);
  CHECK(z.p_wilcoxon == 1.0);
  CHECK(z.wilcoxon_n == 0);
  CHECK(std::isnan(paired_test({1}, {0}).p_t));
}

TEST_CASE("The exact Wilcoxon signed-rank p enumerates the sign patterns", "[statistics]") {
  double w = 0;
  int n = 0;
  // All five positive: W+ = 15, P(W+ >= 15) = 1/32, two-sided 2/32.
  CHECK(wilcoxon_signed_rank_p({1, 2, 3, 4, 5}, &w, &n) == Approx(0.0625));
  CHECK(w == 15.0);
  CHECK(n == 5);
  // Rank 2 negative: W+ = 13; sums >= 13 of subsets of {1..5}: complements summing to <= 2,
  // {}, {1}, {2}: 3/32, two-sided 6/32.
  CHECK(wilcoxon_signed_rank_p({1, -2, 3, 4, 5}, &w) == Approx(0.1875));
  CHECK(w == 13.0);
  // Ties share their average rank: {1, 1, 2, 3} all positive -> ranks 1.5, 1.5, 3, 4, W+ = 10 is
  // the maximum, P = 1/16, two-sided 1/8.
  CHECK(wilcoxon_signed_rank_p({1, 1, 2, 3}, &w) == Approx(0.125));
  CHECK(w == 10.0);
  // {1, 1, -2}: ranks 1.5, 1.5, 3, W+ = 3; the 8 patterns give 0, 1.5, 1.5, 3, 3, 4.5, 4.5, 6:
  // P(W+ <= 3) = 5/8, so p = min(1, 10/8) = 1.
  CHECK(wilcoxon_signed_rank_p({1, 1, -2}, &w) == Approx(1.0));
  CHECK(w == 3.0);
  // Zeros are dropped: {0, 1, 2} is n = 2, W+ = 3, P = 1/4, p = 1/2.
  CHECK(wilcoxon_signed_rank_p({0, 1, -0.0, 2}, &w, &n) == Approx(0.5));
  CHECK(n == 2);
  // The sign does not matter.
  CHECK(wilcoxon_signed_rank_p({-1, -2, -3, -4, -5}) == Approx(0.0625));
}
