#pragma once
// `m2m check`: compares a results file with a baseline. It fails when a table's mean throughput
// falls by more than `tolerance` (relative), a table of the baseline is missing, a run collided,
// or a run failed; the report says what changed.
#include <nlohmann/json.hpp>
#include <string>

namespace m2m {

struct CheckReport {
  bool passed = true;
  std::string text;
};

CheckReport check_against_baseline(const nlohmann::json& results, const nlohmann::json& baseline,
                                   double tolerance);

// `m2m check --same-seeds`: a rerun of some of a committed file's runs (a few seeds, maps or
// methods of the same sweep) against that file, run by run. Each rerun must be in the baseline
// (same map, density, robots, method, seed) and its throughput within the half-width of the
// baseline cell's 95% CI of the mean: a change that moves one seed by more than the committed
// table's own uncertainty means the table no longer describes the code. The two configs must
// agree in every setting but their extent (InputError naming the setting otherwise).
CheckReport check_same_seeds(const nlohmann::json& results, const nlohmann::json& baseline,
                             const std::string& baseline_name);

// Joins result parts into one document: shards of one sweep, or sweeps of equal settings
// (differing_setting) whose extent differs. Runs follow the merged sweep order, duplicates (same
// key) once, the first part's copy.
nlohmann::json merge_results(const std::vector<nlohmann::json>& parts,
                             const std::vector<std::string>& names);

}  // namespace m2m
