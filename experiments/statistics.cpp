#include "statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace m2m {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The continued fraction of I_x(a, b) (modified Lentz), valid for x < (a + 1) / (a + b + 2).
double beta_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  constexpr double eps = 1e-15;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  if (std::fabs(d) < tiny) d = tiny;
  d = 1.0 / d;
  double h = d;
  for (int m = 1; m <= 10'000; ++m) {
    const double m2 = 2.0 * m;
    double num = m * (b - m) * x / ((a + m2 - 1.0) * (a + m2));
    for (int step = 0; step < 2; ++step) {
      d = 1.0 + num * d;
      if (std::fabs(d) < tiny) d = tiny;
      c = 1.0 + num / c;
      if (std::fabs(c) < tiny) c = tiny;
      d = 1.0 / d;
      const double delta = d * c;
      h *= delta;
      if (step == 1 && std::fabs(delta - 1.0) < eps) return h;
      num = -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
    }
  }
  return h;
}

}  // namespace

double mean(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double sample_std(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double m = mean(x);
  double ss = 0.0;
  for (double v : x) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(x.size() - 1));
}

double incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) +
                                a * std::log(x) + b * std::log1p(-x));
  // The fraction converges fast on this side; the other side by symmetry I_x(a,b) = 1 - I_1-x(b,a).
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_fraction(a, b, x) / a;
  return 1.0 - front * beta_fraction(b, a, 1.0 - x) / b;
}

double student_t_cdf(double t, double df) {
  if (std::isinf(t)) return t > 0 ? 1.0 : 0.0;
  const double tail = 0.5 * incomplete_beta(0.5 * df, 0.5, df / (df + t * t));  // P(T > |t|)
  return t >= 0 ? 1.0 - tail : tail;
}

double student_t_quantile(double p, double df) {
  if (!(p > 0.0 && p < 1.0)) throw std::invalid_argument("student_t_quantile: p not in (0, 1)");
  if (p < 0.5) return -student_t_quantile(1.0 - p, df);
  double lo = 0.0, hi = 1.0;
  while (student_t_cdf(hi, df) < p) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double ci95_half_width(double sample_std, int n) {
  if (n < 2) return kNaN;
  return student_t_quantile(0.975, n - 1.0) * sample_std / std::sqrt(static_cast<double>(n));
}

double ci95_half_width(const std::vector<double>& x) {
  return ci95_half_width(sample_std(x), static_cast<int>(x.size()));
}

double wilcoxon_signed_rank_p(const std::vector<double>& d, double* w_plus, int* n_nonzero) {
  std::vector<double> nz;
  for (double v : d)
    if (v != 0.0) nz.push_back(v);
  const std::size_t n = nz.size();
  if (n_nonzero) *n_nonzero = static_cast<int>(n);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return std::fabs(nz[a]) < std::fabs(nz[b]); });
  // Doubled ranks (2 * average rank) are integers, so the distribution is a table over them.
  std::vector<int> rank2(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j < n && std::fabs(nz[order[j]]) == std::fabs(nz[order[i]])) ++j;
    for (std::size_t k = i; k < j; ++k) rank2[order[k]] = static_cast<int>(i + 1 + j);  // i+1..j
    i = j;
  }
  int w2 = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (nz[i] > 0) w2 += rank2[i];
  if (w_plus) *w_plus = 0.5 * w2;
  if (n == 0) return 1.0;
  // count[s]: sign patterns whose doubled W+ is s; each pattern has probability 2^-n.
  const int total = std::accumulate(rank2.begin(), rank2.end(), 0);
  std::vector<double> count(static_cast<std::size_t>(total) + 1, 0.0);
  count[0] = 1.0;
  int reach = 0;
  for (const int r : rank2) {
    for (int s = reach; s >= 0; --s) count[static_cast<std::size_t>(s + r)] += count[s];
    reach += r;
  }
  double below = 0.0, above = 0.0;
  for (int s = 0; s <= total; ++s) {
    if (s <= w2) below += count[static_cast<std::size_t>(s)];
    if (s >= w2) above += count[static_cast<std::size_t>(s)];
  }
  const double all = std::ldexp(1.0, static_cast<int>(n));
  return std::min(1.0, 2.0 * std::min(below, above) / all);
}

PairedTest paired_test(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throw std::invalid_argument("paired_test: unequal lengths");
  std::vector<double> d;
  for (std::size_t i = 0; i < x.size(); ++i) d.push_back(x[i] - y[i]);
  PairedTest r;
  r.n = static_cast<int>(d.size());
  r.mean_diff = mean(d);
  r.ci95_half = ci95_half_width(d);
  if (r.n < 2) {
    r.t = r.p_t = kNaN;
  } else {
    const double se = sample_std(d) / std::sqrt(static_cast<double>(r.n));
    if (se == 0.0) {
      r.t = r.mean_diff == 0.0
                ? 0.0
                : std::copysign(std::numeric_limits<double>::infinity(), r.mean_diff);
      r.p_t = r.mean_diff == 0.0 ? 1.0 : 0.0;
    } else {
      r.t = r.mean_diff / se;
      const double df = r.n - 1.0;
      r.p_t = incomplete_beta(0.5 * df, 0.5, df / (df + r.t * r.t));  // P(|T| >= |t|)
    }
  }
  r.p_wilcoxon = wilcoxon_signed_rank_p(d, &r.wilcoxon_w_plus, &r.wilcoxon_n);
  return r;
}

}  // namespace m2m
