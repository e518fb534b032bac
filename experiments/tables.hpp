#pragma once
// The results tables as text (`m2m tables`): one row per (map, density, agents, method) with
// throughput per minute (mean, median, std) and allocation time per call, laid out as the
// paper's Tables II and III, with the paper's number beside ours where the config names it.
#include <nlohmann/json.hpp>
#include <string>

namespace m2m {

// format: "md" (Markdown) or "csv".
std::string format_tables(const nlohmann::json& results, const std::string& format);

}  // namespace m2m
