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

// Joins result parts (shards) into one document: runs in the order of the first part's config
// sweep, duplicates (same key) once; the parts must share one config.
nlohmann::json merge_results(const std::vector<nlohmann::json>& parts,
                             const std::vector<std::string>& names);

}  // namespace m2m
