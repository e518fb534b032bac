#pragma once
// Statistics over seeds for `m2m tables` and `m2m compare` (issue 14).
//
// Seeds are independent replications, so a method's mean throughput gets a 95% confidence
// interval from Student's t distribution with n - 1 degrees of freedom: mean +- t_{0.975, n-1} *
// s / sqrt(n), s the sample standard deviation. Two methods run on the same seeds see the same
// inventory, task stream and robot starts, so they are compared by the paired differences
// d_i = x_i - y_i over the common seeds: the t interval of mean(d), the paired t-test (two-sided
// p of t = mean(d) / (s_d / sqrt(n)) on n - 1 degrees of freedom), and the Wilcoxon signed-rank
// test as a check that needs no normality. Its p-value is EXACT: zero differences are dropped
// (Wilcoxon's convention), tied |d| get their average rank, and W+ (the sum of the ranks of the
// positive differences) is compared with its exact distribution under H0 given these ranks (all
// 2^n sign patterns equally likely), two-sided p = min(1, 2 min(P(W+ <= w), P(W+ >= w))).
// Note: with n <= 5 non-zero differences the exact Wilcoxon p is at least 2/32 = 0.0625, so it
// can never reach 0.05; that is why `m2m compare` marks significance by the paired t-test.
//
// The t distribution's CDF is computed from the regularized incomplete beta function (continued
// fraction, modified Lentz; accurate to ~1e-12 here), its quantile by bisection on the CDF.
#include <vector>

namespace m2m {

double mean(const std::vector<double>& x);
// Sample standard deviation (n - 1 in the denominator); 0 for n < 2.
double sample_std(const std::vector<double>& x);

// Regularized incomplete beta I_x(a, b), a, b > 0, x in [0, 1].
double incomplete_beta(double a, double b, double x);
// P(T <= t) for Student's t with df > 0 degrees of freedom.
double student_t_cdf(double t, double df);
// The p-quantile of Student's t with df degrees of freedom, 0 < p < 1.
double student_t_quantile(double p, double df);

// Half-width of the two-sided 95% t interval of the mean; NaN for n < 2 (undefined).
double ci95_half_width(const std::vector<double>& x);
// The same from a sample standard deviation and the sample size.
double ci95_half_width(double sample_std, int n);

struct PairedTest {
  int n = 0;               // pairs
  double mean_diff = 0.0;  // mean of d
  double ci95_half = 0.0;  // half-width of the 95% t interval of mean(d) (NaN for n < 2)
  double t = 0.0;          // the paired t statistic (+-inf when every d is equal and non-zero)
  double p_t = 1.0;        // two-sided p of the paired t-test (NaN for n < 2)
  int wilcoxon_n = 0;      // non-zero differences
  double wilcoxon_w_plus = 0.0;
  double p_wilcoxon = 1.0;  // exact two-sided p of the signed-rank test (1 when every d is 0)
};

// The paired statistics of d = x - y (x and y of equal length, paired by index).
PairedTest paired_test(const std::vector<double>& x, const std::vector<double>& y);

// The exact two-sided p-value of the Wilcoxon signed-rank test of the differences d (see the
// header comment); w_plus (optional) receives W+ and n_nonzero the number of non-zero d.
double wilcoxon_signed_rank_p(const std::vector<double>& d, double* w_plus = nullptr,
                              int* n_nonzero = nullptr);

}  // namespace m2m
