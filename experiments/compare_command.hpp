#pragma once
// `m2m compare RESULTS.json --baseline METHOD [--metric throughput_per_min]` (issue 14): for
// every condition (map, density, agents, planner) that holds the baseline, and every other method
// run in it, the paired difference method - baseline of the metric over the seeds both ran
// (same seed = same inventory, task stream and robot starts), with its 95% t interval, the
// paired t-test and the exact Wilcoxon signed-rank test (experiments/statistics.hpp). A row is
// marked significant ("*") when the paired t-test gives p < 0.05; with 5 seeds the exact
// Wilcoxon p cannot go below 0.0625, so it is reported beside it but does not decide.
//
// The metric is a numeric field of a run, or a path into one with dots ("utilization.idle",
// "alloc_time_s.mean"); runs without it (older files) are left out.
// Bad input (InputError, exit 2): the baseline has no run in the file; a method shares no seed
// with the baseline in a condition; no run has the metric.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "statistics.hpp"

namespace m2m {

struct ComparisonRow {
  std::string map;
  double density = 0.0;
  int agents = 0;
  std::string planner;
  std::string method;
  double baseline_mean = 0.0;  // over the common seeds
  double method_mean = 0.0;
  PairedTest test;  // of method - baseline
};

// The comparisons in the file's order of conditions and methods. `file` names the results file
// in error messages.
std::vector<ComparisonRow> compare_methods(const nlohmann::json& results,
                                           const std::string& baseline, const std::string& metric,
                                           const std::string& file);

// The rows as a Markdown table with a one-line legend.
std::string format_comparison(const std::vector<ComparisonRow>& rows, const std::string& baseline,
                              const std::string& metric);

}  // namespace m2m
