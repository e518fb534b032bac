#pragma once
// The results tables as text (`m2m tables`): the aggregated rows of a results file, one per
// (map, density, agents, method), with throughput per minute (mean, median, std) and allocation
// time per call, and the paper's number beside ours where the config names it.
#include <nlohmann/json.hpp>
#include <string>

namespace m2m {

// format "md": the paper's layout (see format_paper_layout), then every row; "csv": every row.
std::string format_tables(const nlohmann::json& results, const std::string& format);

// The layout of the paper's Tables II and III as Markdown: one row per method, one column group
// (mean, median, std, and the paper's mean where the config names it) per (map, density, agents)
// in sweep order, named by the dimensions that vary (Table II: the maps; Table III: the
// densities), and the mean allocation time per call over all of a method's runs.
std::string format_paper_layout(const nlohmann::json& results);

}  // namespace m2m
