// `m2m tables`: the rows of a results file and the paper's layout of Tables II and III (issue 6).
#include <catch2/catch.hpp>
#include <string>

#include "tables.hpp"

using namespace m2m;
using nlohmann::json;

namespace {

json row(const std::string& map, double density, const std::string& method, int runs, double mean,
         double median, double std_dev, double alloc_s) {
  return {{"map", map},
          {"density", density},
          {"agents", 40},
          {"method", method},
          {"runs", runs},
          {"throughput_per_min", {{"mean", mean}, {"median", median}, {"std", std_dev}}},
          {"alloc_time_s", {{"mean", alloc_s}, {"std", 0.0}}}};
}

json results_of(json tables, json paper = json::object()) {
  return {{"config", {{"paper", paper}}}, {"tables", tables}};
}

}  // namespace

TEST_CASE("The paper layout puts methods in rows and one column group per map", "[tables]") {
  // Table II's shape: the maps vary; lns-pbs has no run on `open`, so its cells there are "-".
  const json results =
      results_of(json::array({row("restricted", 0.3, "lns-pbs", 2, 146.0, 146.5, 0.25, 0.001),
                              row("restricted", 0.3, "m2m", 2, 143.5, 143.25, 0.5, 0.002),
                              row("open", 0.3, "m2m", 1, 140.0, 140.0, 0.0, 0.005)}),
                 {{"restricted", {{"0.3", {{"m2m", 127.53}}}}}});
  // The allocation column weighs each group by its runs: (2 * 2 ms + 1 * 5 ms) / 3 = 3 ms.
  // 95% CI half-widths: t_{0.975,1} * std / sqrt 2 = 12.7062 * 0.25 / 1.4142 = 2.25 (lns-pbs) and
  // 4.49 (m2m); one run has no interval.
  CHECK(format_paper_layout(results) ==
        "| method | restricted mean ± 95% CI | median | std | paper mean | open mean ± 95% CI |"
        " median | std | alloc ms mean |\n"
        "|---|---|---|---|---|---|---|---|---|\n"
        "| lns-pbs | 146.00 ± 2.25 | 146.50 | 0.25 | - | - | - | - | 1.000 |\n"
        "| m2m | 143.50 ± 4.49 | 143.25 | 0.50 | 127.53 | 140.00 | 140.00 | 0.00 | 3.000 |\n");
}

TEST_CASE("The paper layout names the densities when only they vary", "[tables]") {
  const json results =
      results_of(json::array({row("restricted", 0.3, "m2m", 1, 143.0, 143.0, 0.0, 0.001),
                              row("restricted", 0.6, "m2m", 1, 142.0, 142.0, 0.0, 0.001),
                              row("restricted", 0.9, "m2m", 1, 141.0, 141.0, 0.0, 0.001)}));
  CHECK(format_paper_layout(results) ==
        "| method | 30% mean ± 95% CI | median | std | 60% mean ± 95% CI | median | std |"
        " 90% mean ± 95% CI | median | std | alloc ms mean |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n"
        "| m2m | 143.00 | 143.00 | 0.00 | 142.00 | 142.00 | 0.00 | 141.00 | 141.00 | 0.00 |"
        " 1.000 |\n");
}

TEST_CASE("A single group is named by its map and density", "[tables]") {
  const json results =
      results_of(json::array({row("open_top", 0.6, "central", 3, 96.0, 95.5, 1.25, 0.0001)}));
  CHECK(format_paper_layout(results) ==
        "| method | open_top 60% mean ± 95% CI | median | std | alloc ms mean |\n"
        "|---|---|---|---|---|\n"
        "| central | 96.00 ± 3.11 | 95.50 | 1.25 | 0.100 |\n");  // t_{0.975,2} * 1.25 / sqrt 3
}

TEST_CASE("Markdown tables give the paper layout, then every row; CSV every row", "[tables]") {
  const json results =
      results_of(json::array({row("restricted", 0.3, "m2m", 2, 143.5, 143.25, 0.5, 0.002)}),
                 {{"restricted", {{"0.3", {{"m2m", 127.53}}}}}});
  const std::string rows =
      "| map | density | agents | method | runs | throughput/min mean | median | std | "
      "alloc ms mean | alloc ms std | paper | ± 95% CI |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|\n"
      "| restricted | 0.3 | 40 | m2m | 2 | 143.50 | 143.25 | 0.50 | 2.000 | 0.000 | 127.53 | 4.49 "
      "|\n";
  CHECK(format_tables(results, "md") == format_paper_layout(results) + "\n" + rows);
  CHECK(format_tables(results, "csv") ==
        "map,density,agents,method,runs,throughput_mean,throughput_median,throughput_std,"
        "alloc_ms_mean,alloc_ms_std,paper_throughput,throughput_ci95,explained_runs,"
        "util_moving_loaded,util_moving_empty,util_waiting_busy,util_idle,release_to_pickup_ticks,"
        "pickup_to_drop_ticks,committed_not_nearest_share,reassignments_per_task\n"
        "restricted,0.3,40,m2m,2,143.50,143.25,0.50,2.000,0.000,127.53,4.49,,,,,,,,,\n");
}

TEST_CASE("Rows with explanatory metrics get a table of them and CSV columns", "[tables]") {
  json t = row("restricted", 0.9, "m2m", 1, 143.0, 143.0, 0.0, 0.001);
  t["explained_runs"] = 1;
  t["utilization"] = {
      {"moving_loaded", 0.5}, {"moving_empty", 0.25}, {"waiting_busy", 0.125}, {"idle", 0.125}};
  t["release_to_pickup_ticks"] = {{"mean", 40.25}};
  t["pickup_to_drop_ticks"] = {{"mean", 20.5}};
  t["committed_not_nearest_share"] = 0.3;
  t["reassignments_per_task"] = 1.5;
  const json results = results_of(json::array({t}));
  CHECK(
      format_explanatory_metrics(results) ==
      "\n| map | density | agents | method | runs | moving loaded | moving empty | waiting busy | "
      "idle | release to pickup (ticks) | pickup to drop (ticks) | not nearest free | "
      "reassignments per task |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
      "| restricted | 0.9 | 40 | m2m | 1 | 0.500 | 0.250 | 0.125 | 0.125 | 40.2 | 20.5 | 0.300 | "
      "1.500 |\n");
  const std::string csv = format_tables(results, "csv");
  CHECK(csv.substr(csv.find('\n') + 1) ==
        "restricted,0.9,40,m2m,1,143.00,143.00,0.00,1.000,0.000,,1,0.500,0.250,0.125,0.125,40.2,"
        "20.5,0.300,1.500\n");
  CHECK(format_explanatory_metrics(
            results_of(json::array({row("open", 0.3, "m2m", 1, 1, 1, 0, 0)}))) == "");
}
