// `m2m tables`: the rows of a results file and the paper's layout of Tables II and III (issue 6).
#include <catch2/catch.hpp>
#include <string>

#include "tables.hpp"

using namespace m2m;
using nlohmann::json;

namespace {

json row(const std::string& map, double density, const std::string& method, int runs,
         double mean, double median, double std_dev, double alloc_s) {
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
  const json results = results_of(
      json::array({row("restricted", 0.3, "lns-pbs", 2, 146.0, 146.5, 0.25, 0.001),
                   row("restricted", 0.3, "m2m", 2, 143.5, 143.25, 0.5, 0.002),
                   row("open", 0.3, "m2m", 1, 140.0, 140.0, 0.0, 0.005)}),
      {{"restricted", {{"0.3", {{"m2m", 127.53}}}}}});
  // The allocation column weighs each group by its runs: (2 * 2 ms + 1 * 5 ms) / 3 = 3 ms.
  CHECK(format_paper_layout(results) ==
        "| method | restricted mean | median | std | paper mean | open mean | median | std |"
        " alloc ms mean |\n"
        "|---|---|---|---|---|---|---|---|---|\n"
        "| lns-pbs | 146.00 | 146.50 | 0.25 | - | - | - | - | 1.000 |\n"
        "| m2m | 143.50 | 143.25 | 0.50 | 127.53 | 140.00 | 140.00 | 0.00 | 3.000 |\n");
}

TEST_CASE("The paper layout names the densities when only they vary", "[tables]") {
  const json results =
      results_of(json::array({row("restricted", 0.3, "m2m", 1, 143.0, 143.0, 0.0, 0.001),
                              row("restricted", 0.6, "m2m", 1, 142.0, 142.0, 0.0, 0.001),
                              row("restricted", 0.9, "m2m", 1, 141.0, 141.0, 0.0, 0.001)}));
  CHECK(format_paper_layout(results) ==
        "| method | 30% mean | median | std | 60% mean | median | std | 90% mean | median | std |"
        " alloc ms mean |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n"
        "| m2m | 143.00 | 143.00 | 0.00 | 142.00 | 142.00 | 0.00 | 141.00 | 141.00 | 0.00 |"
        " 1.000 |\n");
}

TEST_CASE("A single group is named by its map and density", "[tables]") {
  const json results =
      results_of(json::array({row("open_top", 0.6, "central", 3, 96.0, 95.5, 1.25, 0.0001)}));
  CHECK(format_paper_layout(results) ==
        "| method | open_top 60% mean | median | std | alloc ms mean |\n"
        "|---|---|---|---|---|\n"
        "| central | 96.00 | 95.50 | 1.25 | 0.100 |\n");
}

TEST_CASE("Markdown tables give the paper layout, then every row; CSV every row", "[tables]") {
  const json results = results_of(
      json::array({row("restricted", 0.3, "m2m", 2, 143.5, 143.25, 0.5, 0.002)}),
      {{"restricted", {{"0.3", {{"m2m", 127.53}}}}}});
  const std::string rows =
      "| map | density | agents | method | runs | throughput/min mean | median | std | "
      "alloc ms mean | alloc ms std | paper |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n"
      "| restricted | 0.3 | 40 | m2m | 2 | 143.50 | 143.25 | 0.50 | 2.000 | 0.000 | 127.53 |\n";
  CHECK(format_tables(results, "md") == format_paper_layout(results) + "\n" + rows);
  CHECK(format_tables(results, "csv") ==
        "map,density,agents,method,runs,throughput_mean,throughput_median,throughput_std,"
        "alloc_ms_mean,alloc_ms_std,paper_throughput\n"
        "restricted,0.3,40,m2m,2,143.50,143.25,0.50,2.000,0.000,127.53\n");
}
