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

// Joins result parts into one document: shards of one sweep, or sweeps of equal settings
// (differing_setting) whose extent differs. Runs follow the merged sweep order, duplicates (same
// key) once, the first part's copy.
nlohmann::json merge_results(const std::vector<nlohmann::json>& parts,
                             const std::vector<std::string>& names);

}  // namespace m2m
