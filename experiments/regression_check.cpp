#include "regression_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <vector>

#include "results.hpp"
#include "statistics.hpp"
#include "util/input_error.hpp"

namespace m2m {

namespace {

std::string table_key(const nlohmann::json& t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", t["density"].get<double>());
  return t["map"].get<std::string>() + " rho=" + buf +
         " M=" + std::to_string(t["agents"].get<int>()) + " " + t["method"].get<std::string>();
}

// A report line by line: each checked item passes or fails; the closing line counts them, in
// the form CI runners read.
struct Tally {
  CheckReport report;
  int passed = 0, failed = 0;

  void add(bool ok, const std::string& line) {
    report.text += line;
    report.passed &= ok;
    ++(ok ? passed : failed);
  }
  CheckReport finish() {
    report.text +=
        "check: " + std::to_string(passed) + " passed, " + std::to_string(failed) + " failed\n";
    return report;
  }
};

// Failed and collided runs fail any check.
void check_run_health(const nlohmann::json& results, Tally& tally) {
  for (const auto& r : results["runs"]) {
    if (r.value("status", "ok") != "ok")
      tally.add(false, "FAIL run " + run_key(r) + " failed: " + r.value("error", "") + "\n");
    if (r.value("collisions", 0) != 0) tally.add(false, "FAIL run " + run_key(r) + " collided\n");
  }
}

}  // namespace

CheckReport check_against_baseline(const nlohmann::json& results, const nlohmann::json& baseline,
                                   double tolerance) {
  Tally tally;
  char line[512];
  check_run_health(results, tally);
  std::map<std::string, nlohmann::json> now;
  for (const auto& t : results["tables"]) now[table_key(t)] = t;
  for (const auto& b : baseline["tables"]) {
    const std::string key = table_key(b);
    const auto it = now.find(key);
    if (it == now.end()) {
      tally.add(false, "FAIL " + key + ": missing from the results\n");
      continue;
    }
    const double base = b["throughput_per_min"]["mean"].get<double>();
    const double cur = it->second["throughput_per_min"]["mean"].get<double>();
    const double change = base > 0 ? (cur - base) / base : 0.0;
    const bool ok = change >= -tolerance;
    std::snprintf(line, sizeof line,
                  "%s %s: throughput %.3f -> %.3f tasks/min (%+.1f%%, tolerance -%.1f%%)\n",
                  ok ? "ok  " : "FAIL", key.c_str(), base, cur, 100 * change, 100 * tolerance);
    tally.add(ok, line);
  }
  return tally.finish();
}

CheckReport check_same_seeds(const nlohmann::json& results, const nlohmann::json& baseline,
                             const std::string& baseline_name) {
  const std::string differs = differing_setting(baseline.value("config", nlohmann::json::object()),
                                                results.value("config", nlohmann::json::object()));
  if (!differs.empty())
    throw_input_error(baseline_name, 0,
                      "the results were made with a different '" + differs +
                          "': --same-seeds compares a rerun of part of this sweep");
  std::map<std::string, const nlohmann::json*> base_runs;
  for (const auto& r : baseline["runs"]) base_runs[run_key(r)] = &r;
  std::map<std::string, const nlohmann::json*> cells;
  for (const auto& t : baseline["tables"]) cells[table_key(t)] = &t;

  Tally tally;
  check_run_health(results, tally);
  char line[512];
  for (const auto& r : results["runs"]) {
    const std::string key = run_key(r);
    const auto it = base_runs.find(key);
    if (it == base_runs.end()) {
      tally.add(false, "FAIL " + key + ": not in " + baseline_name + "\n");
      continue;
    }
    const nlohmann::json& cell = *cells.at(table_key(*it->second));
    const nlohmann::json& tp = cell["throughput_per_min"];
    // A cell of one run has no interval: the rerun must then equal it.
    const int n = cell["runs"].get<int>();
    const double half = n < 2 ? 0.0 : ci95_half_width(tp["std"].get<double>(), n);
    const double base = it->second->at("throughput_per_min").get<double>();
    const double cur = r.at("throughput_per_min").get<double>();
    const bool ok = std::abs(cur - base) <= half;
    std::snprintf(line, sizeof line,
                  "%s %s: %.3f tasks/min, committed %.3f (%+.3f; the cell's 95%% CI +-%.3f)\n",
                  ok ? "ok  " : "FAIL", key.c_str(), cur, base, cur - base, half);
    tally.add(ok, line);
  }
  if (results["runs"].empty()) {  // nothing was checked: not a pass (and no item to count)
    tally.report.passed = false;
    tally.report.text += "FAIL the results hold no runs\n";
  }
  return tally.finish();
}

nlohmann::json merge_results(const std::vector<nlohmann::json>& parts,
                             const std::vector<std::string>& names) {
  if (parts.empty()) throw InputError("merge: no input files");
  // Parts of one sweep (shards), or sweeps of equal settings that differ in their extent (a
  // sweep run seed by seed, or condition by condition): the merged config lists the union of the
  // seeds, ascending, and of each sweep list and method variant, in first-seen order.
  nlohmann::json config = parts.front()["config"];
  std::set<std::uint64_t> seeds;
  nlohmann::json runs = nlohmann::json::array();
  std::set<std::string> seen;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const nlohmann::json& part = parts[i]["config"];
    const std::string differs = differing_setting(config, part);
    if (!differs.empty())
      throw_input_error(names[i], 0,
                        "its config differs from that of " + names.front() + " in '" + differs +
                            "': only parts of one sweep, or sweeps that differ only in their "
                            "extent (seeds, sweep lists, method variants), can be merged");
    // value() returns copies: named, so that the loops do not iterate destroyed temporaries.
    const nlohmann::json part_seeds = part.value("seeds", nlohmann::json::array());
    const nlohmann::json part_sweep = part.value("sweep", nlohmann::json::object());
    const nlohmann::json part_methods = part.value("methods", nlohmann::json::object());
    for (const auto& s : part_seeds) seeds.insert(s.get<std::uint64_t>());
    for (const auto& [axis, values] : part_sweep.items())
      for (const auto& v : values) {
        nlohmann::json& list = config["sweep"][axis];
        if (std::find(list.begin(), list.end(), v) == list.end()) list.push_back(v);
      }
    for (const auto& [method, params] : part_methods.items())
      if (!config["methods"].contains(method)) config["methods"][method] = params;
    for (const auto& r : parts[i]["runs"])
      if (seen.insert(run_key(r)).second) runs.push_back(r);
  }
  config["seeds"] = nlohmann::json(std::vector<std::uint64_t>(seeds.begin(), seeds.end()));
  // Sweep order as expand_runs makes it: map, density, agents (or the task set, then its file
  // in name order), method, seed. An axis a config does not sweep ranks every run alike.
  auto index_in = [](const nlohmann::json& list, const nlohmann::json& v) {
    for (std::size_t i = 0; i < list.size(); ++i)
      if (list[i] == v) return static_cast<int>(i);
    return static_cast<int>(list.size());
  };
  const nlohmann::json sweep = config["sweep"];
  const nlohmann::json none = nlohmann::json::array();
  auto axis = [&](const char* name) -> const nlohmann::json& {
    return sweep.contains(name) ? sweep[name] : none;
  };
  std::stable_sort(runs.begin(), runs.end(), [&](const nlohmann::json& a, const nlohmann::json& b) {
    auto rank = [&](const nlohmann::json& r) {
      return std::make_tuple(index_in(axis("map"), r["map"]),
                             index_in(axis("density"), r.value("density", nlohmann::json())),
                             index_in(axis("agents"), r.value("agents", nlohmann::json())),
                             index_in(axis("task_file"), r.value("task_set", nlohmann::json())),
                             r.value("task_file", std::string()),
                             index_in(axis("method"), r["method"]),
                             index_in(config["seeds"], r["seed"]));
    };
    return rank(a) < rank(b);
  });
  // The runs were made by the parts' binaries, not by this one: keep their commits, joined by
  // '+' (first-seen order) when the parts differ.
  nlohmann::json merged = results_document(config, runs);
  std::vector<std::string> commits;
  for (const auto& part : parts) {
    if (!part.contains("generator")) continue;
    const std::string git = part["generator"].value("git", "");
    if (!git.empty() && std::find(commits.begin(), commits.end(), git) == commits.end())
      commits.push_back(git);
  }
  if (!commits.empty()) {
    std::string joined = commits.front();
    for (std::size_t i = 1; i < commits.size(); ++i) joined += "+" + commits[i];
    merged["generator"]["git"] = joined;
    if (parts.front().contains("generator") && parts.front()["generator"].contains("version"))
      merged["generator"]["version"] = parts.front()["generator"]["version"];
  }
  return merged;
}

}  // namespace m2m
